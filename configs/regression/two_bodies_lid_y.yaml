name: two_bodies_lid_y
environment: {rho: 1025, g: 9.81, depth: infinite}
bodies:
  - name: a
    mesh: {generator: cylinder, radius: 1.0, draft: 1.0, panels: 200, centre_x: -2.0}
    mass: {mass: 3220, cog: [-2, 0, -0.5], radii_of_gyration: [0.6, 0.6, 0.7]}
    symmetry: [y]
    lid: true
  - name: b
    mesh: {generator: cylinder, radius: 0.8, draft: 1.2, panels: 200, centre_x: 2.0}
    fixed: true
    symmetry: [y]
    lid: true
frequencies: {omega: [0, 1.0, 2.5, 4.9, infinite]}
headings: [0, 60]
green: deep_water
drift: [near_field]
outputs: {directory: out/regression/two_bodies_lid_y, formats: [csv]}

name: two_bodies_full
environment: {rho: 1025, g: 9.81, depth: infinite}
bodies:
  - name: hemi
    mesh: {generator: hemisphere, radius: 1.0, panels: 200}
    mass: {mass: 2146.755, cog: [0, 0, -0.375], radii_of_gyration: [0.5093, 0.5093, 0.6325]}
  - name: cyl
    mesh: {generator: cylinder, radius: 0.8, draft: 1.0, panels: 200, centre_x: 3.0, centre_y: 1.5}
    fixed: true
frequencies: {omega: [0, 1.2, 3.0, infinite]}
headings: [0, 90]
green: deep_water
drift: [near_field, middle_field]
outputs: {directory: out/regression/two_bodies_full, formats: [csv]}

name: quarter_lid_xy
environment: {rho: 1000, g: 9.81, depth: infinite}
bodies:
  - name: hemi
    mesh: {generator: hemisphere, radius: 1.0, panels: 400}
    symmetry: [x, y]
    lid: true
    mass: {mass: 2094.395, cog: [0, 0, -0.375], radii_of_gyration: [0.5093, 0.5093, 0.6325]}
frequencies: {omega: [0, 2.0, 5.0, infinite]}
headings: [0, 45]
green: deep_water
drift: [near_field, middle_field]
outputs: {directory: out/regression/quarter_lid_xy, formats: [csv]}

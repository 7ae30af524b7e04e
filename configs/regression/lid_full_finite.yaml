name: lid_full_finite
environment: {rho: 1025, g: 9.81, depth: 3.0}
bodies:
  - name: cyl
    mesh: {generator: cylinder, radius: 1.0, draft: 1.0, panels: 300}
    mass: {mass: 3220, cog: [0, 0, -0.5], radii_of_gyration: [0.6, 0.6, 0.7]}
    lid: true
frequencies: {omega: [1.0, 3.0, 4.9, infinite]}
headings: [0, 30]
green: finite_depth
drift: [near_field, middle_field]
outputs: {directory: out/regression/lid_full_finite, formats: [csv]}

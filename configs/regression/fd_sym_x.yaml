name: fd_sym_x
environment: {rho: 1025, g: 9.81, depth: 3.0}
bodies:
  - name: cyl
    mesh: {generator: cylinder, radius: 1.0, draft: 1.0, panels: 300}
    mass: {mass: 3220, cog: [0, 0, -0.5], radii_of_gyration: [0.6, 0.6, 0.7]}
    symmetry: [x]
frequencies: {omega: [0.8, 2.0, infinite]}
headings: [0, 30]
green: finite_depth
drift: [near_field]
outputs: {directory: out/regression/fd_sym_x, formats: [csv]}

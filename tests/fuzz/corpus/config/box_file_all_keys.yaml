name: box
environment: {rho: 1025, g: 9.81, depth: 20}
bodies:
  - name: box
    mesh: {file: box.gdf, format: gdf}
    mass: {mass: 1025, cog: [0, 0, -0.1], inertia: [[100, 0, 0], [0, 200, 0], [0, 0, 250]]}
    reference_point: [0, 0, 0]
    external_stiffness: [[0,0,0,0,0,0],[0,0,0,0,0,0],[0,0,1e3,0,0,0],[0,0,0,0,0,0],[0,0,0,0,0,0],[0,0,0,0,0,0]]
    symmetry: {x_plane: true, y_plane: true}
    lid: true
frequencies: {period: [0, 5, 10, infinite]}
headings: {from: 0, to: 180, count: 5}
green: {plugin: finite_depth}
drift: far_field
solver: {method: gmres, tolerance: 1e-8, max_iterations: 50}
parallel: {threads: 2, frequencies: true}
outputs: {directory: out/box, formats: [csv, {plugin: wamit, first_column: omega}], kochin_directions: 8}
plugins: {paths: [.]}

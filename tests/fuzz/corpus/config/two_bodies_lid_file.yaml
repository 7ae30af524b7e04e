bodies:
  - mesh: {file: box.gdf}
    fixed: true
    lid: {file: box.gdf, format: gdf}
  - name: b2
    mesh: {generator: cylinder, radius: 1, draft: 1, panels: 100}
    mass: {mass: 3000, cog: [0, 0, -0.5], radii_of_gyration: [0.5, 0.5, 0.5]}
    symmetry: [x]
frequencies: {omega: [0, 0.5, infinite]}
headings: 90

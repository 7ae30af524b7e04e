bodies:
  - mesh: {file: box.gdf}
    fixed: true
headings: [0, 90

heading: [0]
bodies:
  - mesh: {file: nowhere.gdf}

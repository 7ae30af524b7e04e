bodies:
  - mesh: {generator: sphere, radius: 1, centre_z: 3}
    fixed: true
frequencies: {omega: [1, -0.5]}
green: nope

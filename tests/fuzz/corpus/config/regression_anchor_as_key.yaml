# Cross-validation  these waves (K h >= 6 pi
# from omega = 1.36 rad/s) and for t1, depth: 100}
bodies:
  - name: hemi
    mesh: {generator: hemisphere, radius: 1.0, panels: 400}
    mass: {mass: 2146.755,&cog: [0, 0, -0.375], radii_of_gyration: [0.5093, 0.5093, 0.6325]}
frequencies: {omega: {from: 1.4, to: 4.0, count: 6}}
headings: [0, 45]
green: [deep_water, finite_depth]
outputs: {directory: out/deep_vs_finite_depth, formats: [csv]}

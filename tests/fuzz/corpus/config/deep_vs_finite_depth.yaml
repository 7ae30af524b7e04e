# Cross-validation of the two Green functions in one run: a floating
# hemisphere (radius 1 m) in 100 m of water, deep for these waves (K h >= 6 pi
# from omega = 1.36 rad/s) and for the body (h = 100 x its size). deep_water
# stands for finite depth there (sea-bed effects below 1e-4), finite_depth
# solves the exact problem; green_comparison.csv (and the printed summary)
# shows them agreeing to ~1e-4 of each quantity's peak.
name: deep_vs_finite_depth
environment: {rho: 1025, g: 9.81, depth: 100}
bodies:
  - name: hemi
    mesh: {generator: hemisphere, radius: 1.0, panels: 400}
    mass: {mass: 2146.755, cog: [0, 0, -0.375], radii_of_gyration: [0.5093, 0.5093, 0.6325]}
frequencies: {omega: {from: 1.4, to: 4.0, count: 6}}
headings: [0, 45]
green: [deep_water, finite_depth]
outputs: {directory: out/deep_vs_finite_depth, formats: [csv]}

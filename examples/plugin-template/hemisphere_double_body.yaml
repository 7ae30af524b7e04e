# Floating hemisphere of radius 1 m at zero frequency with the double_body
# Green function of this folder (README.md): surge added mass rho pi a^3 / 3
# = 1047.2 kg, the half-sphere's share of its double body; heave
# 0.8310 rho (2/3) pi a^3 = 1740.4 kg (Hulme 1982, ka = 0); no damping.
#   hydra run hemisphere_double_body.yaml     (after cmake -S . -B build && cmake --build build)
name: hemisphere_double_body
environment: {rho: 1000, g: 9.81, depth: infinite}
bodies:
  - name: hemi
    mesh: {generator: hemisphere, radius: 1.0, panels: 1024}
    symmetry: [x, y]
    mass: {mass: 2094.395, cog: [0, 0, -0.375], radii_of_gyration: [0.5093, 0.5093, 0.6325]}
frequencies: {omega: [0]}  # double_body is the omega -> 0 limit: it refuses other frequencies
green: double_body
# Where hydra finds the plugin: this folder's build directory, relative to
# this file (or `hydra --plugin-path DIR`, or HYDRA_PLUGIN_PATH=DIR).
plugins: {paths: [build]}
outputs: {directory: out/hemisphere_double_body, formats: [csv]}

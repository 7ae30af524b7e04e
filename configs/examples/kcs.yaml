# The KRISO Container Ship (KCS) at full scale, zero speed, deep water: the
# HydRA paper's case, its mean drift in all six dofs by three methods
# (docs/validation.md, "KCS"). The hull is the CAD surface as a benchmark
# website gives it (tests/data/reference/kcs/README.md: an STL in its own
# frame, x forward from the aft perpendicular, z DOWN, keel at z = 0), made
# into a panel mesh here: repaired, turned z up, put at its draft, clipped at
# the waterline and remeshed (docs/meshing.md).
name: kcs
environment: {rho: 1025, g: 9.81, depth: infinite}
bodies:
  - name: kcs
    mesh:
      file: ../../tests/data/reference/kcs/KCS.stl
      # The export's defects (double walls where its mirrored halves meet at
      # the stern shaft boss, a stray triangle at the stem), mended and reported.
      repair: true
      transform:
        - rotate: {axis: x, degrees: 180}  # z up, y to port: (x, y, z) -> (x, -y, -z)
        - translate: [-115, 0, 0]          # origin at midship, Lpp / 2 = 115 m from the AP
      draft: 10.8                          # T: the keel at z = -10.8 m
      # The half y >= 0 (symmetry below) remeshed to 1250 panels: 2500 on the
      # whole hull, finer toward the waterline, the bow and the stern.
      remesh: {tool: gmsh, panels: 1250, feature_angle: 90, quads: false}
    # Two half-size problems per frequency, the results of the full solve.
    symmetry: [y]
    # The irregular frequencies of the hull's interior (the first near 1.1
    # rad/s for B = 32.2 m, L = 230 m) are inside the range: removed by the lid.
    lid: true
    # The T2015 loading scaled to full scale (README): mass rho x 52,030 m^3,
    # CoG at the LCB (-1.48 % Lpp) and KG 14.32 m (z = 14.32 - 10.8),
    # radii of gyration 0.40 B and 0.25 Lpp.
    mass: {mass: 53330750, cog: [-3.404, 0, 3.52], radii_of_gyration: [12.88, 57.5, 57.5]}
# lambda / Lpp from 3 (omega 0.30 rad/s) to 0.2 (1.16 rad/s).
frequencies: {omega: {from: 0.3, to: 1.16, count: 24}}
# 0 following seas, 180 head seas; the paper's 240 deg is HydRA's (and
# WAMIT's) beta = 240: waves travelling toward 240 deg, from the port bow
# (docs/validation.md, "KCS").
headings: [0, 30, 60, 90, 120, 150, 180, 210, 240, 270, 300, 330]
green: deep_water
# far_field from the sources' Kochin function: on this sharp-ended hull
# Green's identity (the default) converges at first order in the panel size
# (docs/validation.md, "kcs"). middle_field on its default circle, for all
# six dofs (shape: ellipse is faster round a ship but gives surge, sway, yaw only).
drift: [near_field, {plugin: far_field, kochin: sources}, middle_field]
outputs: {directory: out/kcs, formats: [csv, json, html]}

# IEA-15-240-RWT UMaine VolturnUS-S semi-submersible against WAMIT 7.311
# low order, first order: tests/data/reference/iea15_umaine_semi (IEA Wind
# Task 37; README there). Inputs as in wamit_inputs_1stOrder/ (.pot, .frc,
# .cfg): the same half-hull GDF (ISY = 1) whose 228 panels on z = 0 are the
# interior lid of IRR = 1 (lid: true takes them), depth 200 m,
# g = 9.80665, rho = 1025, omega = 0.05 .. 5.0 rad/s (IPERIN = 2; the .1/.3 files' 100
# periods 125.66 .. 1.2566 s) plus infinite
# frequency (WAMIT's zero-frequency row is not comparable in finite depth,
# see hams_oc4_semi.yaml), 37 headings -180 .. 180 deg. That run has no mass
# (IMASS = 0, XCG = 0): WAMIT wrote added mass, damping, excitation and the
# hydrostatics without a gravity term, no RAOs; here the body is fixed, which
# gives the same quantities (RAOs zero). Forces about the origin.
# Mean drift of this hull: iea15_umaine_semi_drift.yaml.
name: iea15_umaine_semi
environment: {rho: 1025, g: 9.80665, depth: 200}
bodies:
  - name: volturnus
    mesh: {file: ../../tests/data/reference/iea15_umaine_semi/wamit_inputs_1stOrder/IEA-15-240-RWT.gdf}
    lid: true
    fixed: true
    reference_point: [0, 0, 0]
frequencies:
  omega: [infinite, 0.05, 0.10, 0.15, 0.20, 0.25, 0.30, 0.35, 0.40, 0.45, 0.50, 0.55, 0.60, 0.65, 0.70, 0.75,
          0.80, 0.85, 0.90, 0.95, 1.00, 1.05, 1.10, 1.15, 1.20, 1.25, 1.30, 1.35, 1.40, 1.45, 1.50, 1.55, 1.60,
          1.65, 1.70, 1.75, 1.80, 1.85, 1.90, 1.95, 2.00, 2.05, 2.10, 2.15, 2.20, 2.25, 2.30, 2.35, 2.40, 2.45,
          2.50, 2.55, 2.60, 2.65, 2.70, 2.75, 2.80, 2.85, 2.90, 2.95, 3.00, 3.05, 3.10, 3.15, 3.20, 3.25, 3.30,
          3.35, 3.40, 3.45, 3.50, 3.55, 3.60, 3.65, 3.70, 3.75, 3.80, 3.85, 3.90, 3.95, 4.00, 4.05, 4.10, 4.15,
          4.20, 4.25, 4.30, 4.35, 4.40, 4.45, 4.50, 4.55, 4.60, 4.65, 4.70, 4.75, 4.80, 4.85, 4.90, 4.95, 5.00]
headings: {from: -180, to: 180, count: 37}
green: finite_depth
outputs: {directory: out/validation/iea15_umaine_semi, formats: [csv, wamit]}

# IEA-15-240-RWT UMaine VolturnUS-S: mean drift against the pressure-integration
# drift listed by WAMIT 6.1S in IEA-15-240-RWT-UMaineSemi_2ndOrder.out.wamit
# (tests/data/reference/iea15_umaine_semi, README there). That run solved the
# higher-order B-spline geometry (IGDEF = 1); a low-order code takes the
# first-order low-order GDF of the same hull (with its lid panels, IRR = 1).
# Inputs from wamit_inputs_2ndOrder/ (.pot, .frc): depth 200 m, omega = 0.25
# .. 2.5 rad/s, heading 0 only, and the .frc's mass matrix (m = 2.01e7 kg,
# CoG z = -2.32 m; inertia 4.26e10, 4.26e10, 2.37e10 kg m^2 about the origin,
# moved here to the CoG), external damping and stiffness (moorings), all about
# the origin. The mean drift depends on these motions.
name: iea15_umaine_semi_drift
environment: {rho: 1025, g: 9.80665, depth: 200}
bodies:
  - name: volturnus
    mesh: {file: ../../tests/data/reference/iea15_umaine_semi/wamit_inputs_1stOrder/IEA-15-240-RWT.gdf}
    lid: true
    reference_point: [0, 0, 0]
    mass:
      mass: 2.01e7
      cog: [0, 0, -2.32]
      inertia: [[4.249181e10, 0, 0], [0, 4.249181e10, 0], [0, 0, 2.37e10]]
    external_damping:
      - [1.6299e5, 0, 0, 0, 0, 0]
      - [0, 1.6299e5, 0, 0, 0, 0]
      - [0, 0, 1.4632e6, 0, 0, 0]
      - [0, 0, 0, 1.2627e9, 0, 0]
      - [0, 0, 0, 0, 1.2627e9, 0]
      - [0, 0, 0, 0, 0, 0]
    external_stiffness:
      - [7.192e4, 0, -3.587e-1, 0, 1.145e6, 0]
      - [0, 7.192e4, 0, -1.145e6, 0, 2.165e1]
      - [-3.587e-1, 0, 6.076e4, 0, -3.198, 0]
      - [0, -1.145e6, 0, 2.587e8, 0, 3.995e2]
      - [1.145e6, 0, -3.198, 0, 2.587e8, 0]
      - [0, 2.165e1, 0, -1.908e1, 0, 2.524e8]
frequencies:
  omega: {from: 0.25, to: 2.5, count: 46}
headings: [0]
green: finite_depth
# WAMIT's drift here is by pressure integration (near_field). far_field is for
# deep water; middle_field's control surface checks heave, roll and pitch (its
# horizontal terms need a waterline that a ray from the centre crosses twice,
# which four columns are not).
drift: [near_field, middle_field]
outputs: {directory: out/validation/iea15_umaine_semi_drift, formats: [csv, wamit]}

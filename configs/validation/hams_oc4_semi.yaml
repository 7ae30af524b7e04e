# OC4 DeepCwind semi-submersible against HAMS (first order):
# tests/data/reference/hams_oc4_semi (HAMS CertTest/DeepCwind; README there).
# Inputs as in Input/: the HAMS hull mesh HullMesh.pnl (half, y <= 0 given,
# Y-Symmetry = 1) and its interior lid WaterplaneMesh.pnl
# (If_remove_irr_freq = 1), depth 200 m, reference point (0, 0, 0), ULEN 1,
# headings 0 .. 180 step 45. ControlFile.in gives the frequencies as
# finite-depth wavenumbers k = 0.5, 1.0, 1.5 rad/m (Input_frequency_type = 2),
# here omega = sqrt(g k tanh(k h)) with g = 9.80665, plus infinite frequency
# (zero frequency has no finite heave added mass in finite depth: the flux of
# the heaving body escapes through the depth h and the energy grows as log r;
# HAMS prints a value by its own convention, not compared). Hydrostatic.in: mass 1.40179e7 kg with its CoG at the origin and
# the inertia of the mass matrix there (WAMIT_MeshTran), the external
# restoring of Robertson et al. 2014 (moorings). HAMS takes the hydrostatic
# restoring of that report instead of computing it from the mesh; HydRA
# computes it (docs/validation.md: the faceted mesh's waterplane is 1.7%
# smaller; the RAOs at these high frequencies hardly depend on it).
name: hams_oc4_semi
environment: {rho: 1025, g: 9.80665, depth: 200}
bodies:
  - name: oc4
    mesh: {file: ../../tests/data/reference/hams_oc4_semi/Input/HullMesh.pnl}
    lid: {file: ../../tests/data/reference/hams_oc4_semi/Input/WaterplaneMesh.pnl}
    reference_point: [0, 0, 0]
    mass:
      mass: 1.40179e7
      cog: [0, 0, 0]
      inertia: [[8.53882e9, 1.00550e-2, 1.26377e2], [1.00550e-2, 8.53882e9, 1.35573e-2], [1.26377e2, 1.35573e-2, 1.07485e10]]
    external_stiffness:
      - [7.08e4, 0, 0, 0, -1.08e5, 0]
      - [0, 7.08e4, 0, 1.08e5, 0, 0]
      - [0, 0, 1.91e4, 0, 0, 0]
      - [0, 1.07e5, 0, 8.73e7, 0, 0]
      - [-1.07e5, 0, 0, 0, 8.73e7, 0]
      - [0, 0, 0, 0, 0, 1.17e8]
frequencies:
  omega: [2.2143452756966333, 3.1315571206669692, 3.8353585230066822, infinite]
headings: [0, 45, 90, 135, 180]
green: finite_depth
outputs: {directory: out/validation/hams_oc4_semi, formats: [csv, wamit]}

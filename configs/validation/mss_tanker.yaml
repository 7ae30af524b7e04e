# 246 m tanker (Lpp 246 m, B 46 m, T 10 m) against WAMIT 6.314 low order:
# tests/data/reference/mss_tanker (MSS, T. I. Fossen; README there).
# Inputs as in tanker.pot / tanker.frc / tanker.out: the same half-hull GDF
# (ISY = 1), deep water, g = 9.80665, rho = 1025, irregular-frequency removal
# (WAMIT IRR = 3: here the automatic lid), 58 periods plus zero and infinite
# frequency, 19 headings. WAMIT refers forces and motions to the body origin
# (on the waterline, midships): reference_point [0, 0, 0]. The .frc
# (IALTFRC = 2) gives the mass matrix about that origin, mass 94 620 210 kg,
# CoG (3.93, 0, 2.5) m; the inertia below is its rotational block moved to
# the CoG (M44 - m (yg^2 + zg^2), ...), products of inertia zero.
# External damping B11 = 4.1e5 N s/m and B44 = 1.56e9 N m s (roll, about
# the origin) as in the .frc. docs/validation.md compares the results.
name: mss_tanker
environment: {rho: 1025, g: 9.80665, depth: infinite}
bodies:
  - name: tanker
    mesh: {file: ../../tests/data/reference/mss_tanker/tanker.gdf}
    lid: true
    reference_point: [0, 0, 0]
    mass:
      mass: 94620210
      cog: [3.93, 0, 2.5]
      inertia: [[2.681824396838e10, 0, 0], [0, 3.85027300083e11, 0], [0, 0, 4.15966670526e11]]
    external_damping:
      - [4.1e5, 0, 0, 0, 0, 0]
      - [0, 0, 0, 0, 0, 0]
      - [0, 0, 0, 0, 0, 0]
      - [0, 0, 0, 1.56e9, 0, 0]
      - [0, 0, 0, 0, 0, 0]
      - [0, 0, 0, 0, 0, 0]
# WAMIT's PER list: infinite period (zero frequency), 0 (infinite frequency), then the
# 58 wave periods WAMIT ran (tanker.pot lists two more than its NPER = 60 reads).
frequencies:
  period: [infinite, 0, 1.05, 1.10, 1.17, 1.24, 1.32, 1.40, 1.50, 1.60, 1.72, 1.85, 1.99, 2.14, 2.32, 2.51,
           2.72, 2.95, 3.21, 3.49, 3.81, 4.16, 4.54, 4.96, 5.43, 5.95, 6.53, 7.16, 7.86, 8.63, 9.49, 10.44,
           11.48, 12.64, 13.91, 15.32, 16.88, 18.60, 20.51, 22.61, 24.94, 27.51, 30.35, 33.49, 36.95, 40.79,
           45.03, 49.71, 54.88, 60.60, 66.92, 73.91, 81.63, 90.16, 99.59, 110.01, 121.53, 134.26, 148.33,
           163.88]
headings: [0, 10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110, 120, 130, 140, 150, 160, 170, 180]
green: deep_water
# WAMIT's mean drift here is by pressure integration (tanker.out); far_field
# (momentum) is the independent check of surge, sway and yaw.
drift: [near_field, far_field]
outputs: {directory: out/validation/mss_tanker, formats: [csv, wamit]}

# 200 m FPSO (Lpp 200 m, B 44 m, T 12 m) against WAMIT 6.314 HIGHER order:
# tests/data/reference/mss_fpso (MSS, T. I. Fossen; README there). WAMIT solved
# the exact geometry (B-splines of an analytic hull, IGDEF = -11); HydRA
# solves fpso_low.gdf, WAMIT's own low-order panel export of that geometry
# (ILOWGDF = 5), so the comparison includes the panel discretisation.
# Inputs as in fpso.pot / fpso.frc / fpso.out: deep water, g = 9.81, ISY = 1,
# NO irregular-frequency removal (IRR = 0: both codes spike at the hull's
# irregular frequencies, periods below ~6 s), 58 periods plus zero and
# infinite frequency, 19 headings, forces and motions about the body origin.
# The .frc (IALTFRC = 1) makes the body freely floating: mass rho V and CoG
# (xb, yb, VCG) with WAMIT's V = 97 960.9 m^3 and xb = 0.788631 m
# (fpso.out), VCG = -1.0 m, radii of gyration 16.3, 54, 54 m about the body
# axes through the origin (WAMIT manual 4.3); the inertia below is moved to
# the CoG (m (kxx^2 - yg^2 - zg^2), ...). rho only sets dimensional output.
name: mss_fpso
environment: {rho: 1025, g: 9.81, depth: infinite}
bodies:
  - name: fpso
    mesh: {file: ../../tests/data/reference/mss_fpso/fpso_low.gdf}
    reference_point: [0, 0, 0]
    mass:
      mass: 100409922.5
      cog: [0.788631, 0, -1.0]
      inertia: [[2.6577502386525e10, 0, 0], [0, 2.92632475255354e11, 0], [0, 0, 2.92732885177854e11]]
frequencies:
  period: [infinite, 0, 1.05, 1.10, 1.17, 1.24, 1.32, 1.40, 1.50, 1.60, 1.72, 1.85, 1.99, 2.14, 2.32, 2.51,
           2.72, 2.95, 3.21, 3.49, 3.81, 4.16, 4.54, 4.96, 5.43, 5.95, 6.53, 7.16, 7.86, 8.63, 9.49, 10.44,
           11.48, 12.64, 13.91, 15.32, 16.88, 18.60, 20.51, 22.61, 24.94, 27.51, 30.35, 33.49, 36.95, 40.79,
           45.03, 49.71, 54.88, 60.60, 66.92, 73.91, 81.63, 90.16, 99.59, 110.01, 121.53, 134.26, 148.33,
           163.88]
headings: [0, 10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110, 120, 130, 140, 150, 160, 170, 180]
green: deep_water
# fpso.9 (and fpso.out) hold WAMIT's mean drift by pressure integration.
drift: [near_field, far_field]
outputs: {directory: out/validation/mss_fpso, formats: [csv, wamit]}

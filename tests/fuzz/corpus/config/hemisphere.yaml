# Floating hemisphere of radius 1 m in deep water: the case of Hulme (1982).
# Mass = rho (2/3) pi a^3, CoG at the centre of buoyancy (z = -3a/8),
# radii of gyration of a solid hemisphere about its CoG.
name: hemisphere
environment: {rho: 1000, g: 9.81, depth: infinite}
bodies:
  - name: hemi
    mesh: {generator: hemisphere, radius: 1.0, panels: 1024}
    # Symmetric about x = 0 and y = 0: four quarter-size problems per frequency,
    # the same results as the full solve to round-off (docs/conventions.md).
    symmetry: [x, y]
    mass: {mass: 2094.395, cog: [0, 0, -0.375], radii_of_gyration: [0.5093, 0.5093, 0.6325]}
# Up to ka = 2.35: the first irregular frequency of the hemisphere (ka ~ 2.56,
# omega ~ 5.0 rad/s) spoils every result there without a lid (`lid: true`
# removes it, velocities and drift included, docs/config.md).
frequencies: {omega: {from: 0.3, to: 4.8, count: 40}}
headings: [0, 90]
green: deep_water
# Mean drift by the three independent methods; the run prints their comparison
# (drift_comparison.csv); on this mesh surge agrees within 6% of the peak
# (4% far vs middle), the largest differences at the pitch resonance near
# 3.4 rad/s; heave, roll, pitch within 1% (docs/drift.md).
drift: [near_field, far_field, middle_field]
# report.html: the run at a glance, to open in a browser (docs/results.md).
outputs: {directory: out/hemisphere, formats: [csv, json, html]}

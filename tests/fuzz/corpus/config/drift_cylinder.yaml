# Mean wave drift on a fixed truncated vertical cylinder (radius 1 m,
# draft 1 m) in deep water by three independent methods from one
# first-order solution; drift_comparison.csv and the printed summary show
# how far apart they are (docs/results.md).
name: drift_cylinder
environment: {rho: 1025, g: 9.81, depth: infinite}
bodies:
  - name: cylinder
    mesh: {generator: cylinder, radius: 1.0, draft: 1.0, panels: 800}
    fixed: true
frequencies: {omega: {from: 1.5, to: 4.0, count: 6}}
headings: [0]
green: deep_water
drift: [near_field, far_field, middle_field]
outputs: {directory: out/drift_cylinder, formats: [csv], kochin_directions: 36}

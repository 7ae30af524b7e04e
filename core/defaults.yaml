# The plugins hydra takes where a config, or `hydra compare`, names none
# (docs/config.md, "Defaults"): core names no plugin, this file does. The
# build copies it next to the hydra executable (build/bin/defaults.yaml) and
# it installs as share/hydra/defaults.yaml; HYDRA_DEFAULTS names another.
# Edit it to change a site's defaults without rebuilding; `hydra check`
# refuses a config whose default plugin is not installed.

# Without `green`: the Green function of the depth.
green:
  infinite_depth: deep_water
  finite_depth: finite_depth

# Without `outputs.formats`: the formats written.
outputs:
  formats: [csv, json]

# `hydra compare RESULT REFERENCE...`: the readable result format both sides
# are read in (`hydra describe wamit`), and the names its reader gives the
# settings compare sets: water density, gravity (--g), length scale, what the
# first column holds (--result-first-column, --reference-first-column) and
# the depth of the reference's wavenumbers (--depth).
compare:
  format: wamit
  parameters: {rho: rho, g: g, length_scale: ULEN, first_column: first_column, depth: depth}

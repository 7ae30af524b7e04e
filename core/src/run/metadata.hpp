#pragma once
// The run's metadata (RunMetadata: what report.html and metadata.json show
// of it) and the comparison lines it prints at the end.

#include <ctime>

#include "hydra/results.hpp"
#include "run/prepare.hpp"

namespace hydra {

// Fills what the run knows at its start into `m` (the caller's part, the
// config as given and the --set options, is kept): version, start time,
// host, threads, each plugin the run uses (once per role, in the order the
// run uses them) and the bodies' panel counts.
void start_metadata(RunMetadata& m, const PreparedRun& run, const PluginRegistry& registry, std::time_t started);

// The printed summaries of green_comparison.csv (each quantity's worst dof
// per pair of Green functions) and drift_comparison.csv.
void log_green_comparison(const RunResults& results);
void log_drift_comparison(const RunResults& results);

}  // namespace hydra

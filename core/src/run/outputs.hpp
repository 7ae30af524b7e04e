#pragma once
// The run's files: every writer of the PreparedRun writes into
// OUTDIR/.hydra-writing, and each file is renamed into OUTDIR once all are
// written: an interruption leaves the previous complete files, never a
// half-written one.

#include "hydra/results.hpp"
#include "run/prepare.hpp"

namespace hydra {

void write_outputs(const RunResults& results, const PreparedRun& run);

}  // namespace hydra

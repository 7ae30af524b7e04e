#pragma once
// One run, start to end, along the data flow (docs/architecture.md):
//   prepare_run (prepare.hpp: every input checked, every plugin made)
//   -> per Green function: FirstOrderSolver, the sweep of its frequencies
//      (sweep.hpp), each post-processed (postprocess.hpp) and checkpointed
//   -> the records in the config's order -> outputs (outputs.hpp), with the
//      run's metadata (metadata.hpp).

#include "config/config.hpp"
#include "hydra/results.hpp"
#include "plugin/registry.hpp"
#include "run/prepare.hpp"
#include "run/sweep.hpp"

namespace hydra {

struct RunOptions {
  // Take the finished frequencies of OUTDIR/checkpoint (an interrupted run
  // of the same inputs) and solve only the others (hydra run --resume).
  bool resume = false;
};

// Runs `config` and writes every output format into config.outputs.directory.
// `metadata` brings what only the caller knows (the config text as given and
// the --set overrides); the rest of RunResults::metadata is filled here.
// Every input error is found by prepare_run, before any work. Each frequency
// is saved to OUTDIR/checkpoint as it finishes (checkpoint.hpp); a frequency
// that fails at run time (a singular system, NaN) is logged and left out,
// the others go on, and so does a run stopped by SIGINT/SIGTERM
// (interrupt.hpp) once its frequencies in progress finish: the outputs are
// written for the finished frequencies either way, metadata.failures and
// metadata.interrupted_by say what is missing, and the checkpoint is kept
// for --resume. It is deleted once a complete run's outputs are written.
// Without options.resume, a checkpoint left in OUTDIR is an InputError.
RunResults run_pipeline(const RunConfig& config, const PluginRegistry& registry, RunMetadata metadata = {},
                        const RunOptions& options = {});

}  // namespace hydra

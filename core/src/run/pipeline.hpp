#pragma once
// One run, start to end: meshes -> hydrostatics -> (first-order solve) -> writers.

#include <functional>
#include <string>
#include <vector>

#include "config/config.hpp"
#include "hydra/mesh/mesh.hpp"
#include "plugin/registry.hpp"
#include "hydra/results.hpp"

namespace hydra {

// Reads or generates the body's mesh, checks it (InputError on failure),
// reflects a half/quarter mesh into the full body. Warnings go to the log.
// Panels lying on z = 0 (an interior lid, as in WAMIT IRR = 1 GDFs) are
// split off: into `*file_lid` (reflected like the hull) if the body has
// `lid: true` without a lid file, an InputError naming their line otherwise.
Mesh load_body_mesh(const BodyConfig& body, const PluginRegistry& registry, Mesh* file_lid = nullptr);

// What run_pipeline checks before any work, without solving (`hydra check`):
// the Green functions against the depth and frequencies, each body's mesh and
// lid, the sea bed. InputError on the first failure; returns the meshes.
std::vector<Mesh> check_run(const RunConfig& config, const PluginRegistry& registry);

// How many frequencies a sweep solves at once, each on one thread (1: one at
// a time on all `threads`), for `mode` (config `parallel.frequencies`):
// automatic chooses several when the largest linear system has at most
// kConcurrentMaxUnknowns unknowns, where they were measured faster (above,
// a threaded LU is as good and the memory doubles); never more than
// `threads`, than `frequencies`, or than fit in kConcurrentMemoryFraction of
// `available_bytes` at `bytes_per_frequency` each (docs/performance.md,
// "Frequencies in parallel").
inline constexpr int kConcurrentMaxUnknowns = 1500;
inline constexpr double kConcurrentMemoryFraction = 0.5;
int concurrent_frequencies(ConcurrentFrequencies mode, int threads, std::size_t frequencies, int unknowns,
                           double bytes_per_frequency, double available_bytes);

struct RunOptions {
  // Take the finished frequencies of OUTDIR/checkpoint (an interrupted run
  // of the same inputs) and solve only the others (hydra run --resume).
  bool resume = false;
};

// Runs `config` and writes every output format into config.outputs.directory.
// `metadata` brings what only the caller knows (the config text as given and
// the --set overrides); the rest of RunResults::metadata is filled here.
// Each frequency is saved to OUTDIR/checkpoint as it finishes (checkpoint.hpp);
// a frequency that fails at run time (a singular system, NaN) is logged and
// left out, the others go on, and so does a run stopped by SIGINT/SIGTERM
// (interrupt.hpp) once its frequencies in progress finish: the outputs are
// written for the finished frequencies either way, metadata.failures and
// metadata.interrupted_by say what is missing, and the checkpoint is kept
// for --resume. It is deleted once a complete run's outputs are written.
// Without options.resume, a checkpoint left in OUTDIR is an InputError.
RunResults run_pipeline(const RunConfig& config, const PluginRegistry& registry, RunMetadata metadata = {},
                        const RunOptions& options = {});

}  // namespace hydra

#include "run/pipeline.hpp"

#include <chrono>
#include <ctime>
#include <memory>
#include <numbers>
#include <optional>

#include <spdlog/spdlog.h>

#include "run/checkpoint.hpp"
#include "run/metadata.hpp"
#include "run/outputs.hpp"
#include "run/postprocess.hpp"
#include "util/interrupt.hpp"

namespace hydra {

namespace {

// The frequencies of `green` the checkpoint does not hold.
std::vector<PendingFrequency> pending_frequencies(const std::vector<double>& omegas, const std::string& green,
                                                  const Checkpoint& checkpoint, bool need_pressures) {
  std::vector<PendingFrequency> out;
  for (std::size_t i = 0; i < omegas.size(); ++i)
    if (!checkpoint.find(green, omegas[i], need_pressures)) out.push_back({omegas[i], i, omegas.size()});
  return out;
}

// Adds the records of `green` to the results in the config's frequency
// order: a pending frequency's from the sweep (solved[k] is pending[k]'s),
// the others' from the checkpoint; a frequency that failed or was not
// started is missing.
void collect_records(const std::vector<double>& omegas, const std::string& green,
                     const std::vector<PendingFrequency>& pending, Checkpoint& checkpoint, bool need_pressures,
                     SweepRecords& solved, RunResults& results) {
  std::size_t next = 0;
  for (std::size_t i = 0; i < omegas.size(); ++i) {
    const bool was_pending = next < pending.size() && pending[next].index == i;
    std::optional<FrequencyRecord> r = was_pending ? std::move(solved[next++]) : checkpoint.take(green, omegas[i]);
    if (!r) continue;
    results.metadata.timings.push_back(r->timing);
    results.frequencies.push_back(std::move(r->frequency));
    results.drift.insert(results.drift.end(), r->drift.begin(), r->drift.end());
    if (need_pressures && r->pressures) results.panel_fields.frequencies.push_back(std::move(*r->pressures));
  }
}

// Which symmetry planes the solver uses, and those of single bodies it cannot
// (a plane is used only when every body has it).
void log_symmetry(const std::vector<SolverBody>& bodies, const Symmetry& used) {
  if (reflection_mask(used) != 0)
    spdlog::info("symmetry about {}: {} problems of a {} of the size per problem", symmetry_name(used),
                 used.x_plane && used.y_plane ? 4 : 2, used.x_plane && used.y_plane ? "quarter" : "half");
  for (const auto& b : bodies) {
    const Symmetry s = b.mesh.symmetry();
    if ((s.x_plane && !used.x_plane) || (s.y_plane && !used.y_plane))
      spdlog::info(
          "body '{}' is symmetric about {}, but not every body is: the full problem is solved for "
          "that plane",
          b.name, symmetry_name(s));
  }
}

// Solves every frequency of every Green function the checkpoint does not
// hold (all of them unless `resume`), saving each as it finishes, and adds
// the records to `results`; returns the checkpoint, for the caller to
// delete once the outputs of a complete run are written.
std::unique_ptr<Checkpoint> solve_frequencies(const PreparedRun& run, bool resume, RunResults& results) {
  const RunConfig& config = run.config;
  std::vector<SolverBody> bodies;
  for (std::size_t b = 0; b < run.bodies.size(); ++b) {
    bodies.push_back(run.bodies[b].solver_body());
    if (config.bodies[b].lid)
      spdlog::info("body '{}': lid of {} panels (irregular-frequency removal)", bodies.back().name,
                   bodies.back().lid.size());
  }
  auto checkpoint = std::make_unique<Checkpoint>(config.outputs.directory, run_fingerprint(run), resume);
  std::vector<double> headings;
  for (double deg : config.headings_deg) headings.push_back(deg * std::numbers::pi / 180.0);
  SolverOptions options;
  options.linear = config.linear_solver;
  options.velocities = run.velocities;
  std::vector<std::vector<PendingFrequency>> pending;
  std::size_t total = 0;
  for (const auto& green : run.greens) {
    pending.push_back(pending_frequencies(config.omegas, green.name, *checkpoint, run.panel_fields));
    total += pending.back().size();
  }
  const std::size_t all = config.omegas.size() * run.greens.size();
  if (resume && checkpoint->size() > 0)
    spdlog::info("{} of {} frequencies from the checkpoint, {} to solve", all - total, all, total);
  const int threads = run_threads(config.parallel);
  const ThreadCounts all_threads(threads, threads);  // OpenMP's for the Rankine parts; OpenBLAS's set per sweep
  const BodyTables tables(run.bodies);
  Progress progress(total);
  for (std::size_t g = 0; g < run.greens.size(); ++g) {
    const std::string& green = run.greens[g].name;
    SweepRecords solved(pending[g].size());  // none solved if interrupted before this Green function
    if (!pending[g].empty() && !interrupt_signal()) {
      const FirstOrderSolver solver(bodies, config.environment, run.greens[g].object, options);
      spdlog::info("{}: {} panels, frequency-independent influence in {:.2f} s", green, solver.geometry().panel_count(),
                   solver.rankine_assembly_seconds());
      results.metadata.rankine_assembly.emplace_back(green, solver.rankine_assembly_seconds());
      log_symmetry(bodies, solver.symmetry());
      const Postprocessing post{
          green, config.headings_deg, tables, run.drifts, config.outputs.kochin_directions, run.panel_fields};
      solved = sweep(Sweep{solver, headings, post, *checkpoint}, pending[g], config.parallel, config.omegas.size(),
                     threads, run.size, progress);
    }
    collect_records(config.omegas, green, pending[g], *checkpoint, run.panel_fields, solved, results);
  }
  results.metadata.failures = progress.failures();
  results.metadata.interrupted_by = interrupt_signal();
  return checkpoint;
}

}  // namespace

RunResults run_pipeline(const RunConfig& config, const PluginRegistry& registry, RunMetadata metadata,
                        const RunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const std::time_t started = std::time(nullptr);
  const PreparedRun run = prepare_run(config, registry);  // every input error before any work
  RunResults results;
  results.metadata = std::move(metadata);
  start_metadata(results.metadata, run, registry, started);
  results.name = config.name;
  results.environment = config.environment;
  for (const auto& b : run.bodies) {
    results.bodies.push_back(BodyResults{b.name, b.fixed, b.hydrostatics});
    if (run.panel_fields) results.panel_fields.bodies.push_back(BodyPanels{b.name, b.hull.panels()});
  }
  if (!run.bodies.empty()) results.length_scale = run.bodies[0].hull.length_scale();  // WAMIT's ULEN: the first body's
  std::unique_ptr<Checkpoint> checkpoint;
  if (!config.hydrostatics_only()) {
    results.headings_deg = config.headings_deg;
    checkpoint = solve_frequencies(run, options.resume, results);
  }
  log_green_comparison(results);
  log_drift_comparison(results);
  RunMetadata& m = results.metadata;
  m.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_outputs(results, run);
  if (checkpoint && m.failures.empty() && m.interrupted_by == 0) checkpoint->remove();
  return results;
}

}  // namespace hydra

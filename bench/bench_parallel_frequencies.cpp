// Frequencies in parallel against one at a time (docs/performance.md,
// "Frequencies in parallel"): the same sweep of the floating hemisphere run
// through run_pipeline with parallel.frequencies false (one frequency at a
// time on THREADS threads) and true (THREADS frequencies at once, one thread
// each), alternately in one process so that a load from other jobs hits both
// alike; best of REPEAT. Then a one-thread serial run, which the concurrent
// sweep must reproduce bit for bit, and the largest differences between the
// modes. Per frequency = (run - Rankine part) / FREQUENCIES; the Rankine part
// (on all threads in both modes) is timed on its own. GREEN finite_depth runs
// in 3 m of water (as bench_finite_depth).
// DRIFT: none, near (near_field: velocities, the second LU and the panel
// flow) or all (near_field, far_field, middle_field).
//   bench_parallel_frequencies PANELS [FREQUENCIES] [none|near|all] [REPEAT] [none|y|xy] [THREADS] [GREEN]
#include <malloc.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <omp.h>
#include <spdlog/spdlog.h>

#include "bem/solver.hpp"
#include "config/config.hpp"
#include "plugin/registry.hpp"
#include "run/pipeline.hpp"

namespace fs = std::filesystem;

namespace {

hydra::PluginChoice choice(const hydra::PluginRegistry& registry, const std::string& name, hydra::PluginKind kind) {
  return {name, hydra::ParamSet::defaults(registry.get(name, kind).descriptor.params), {}};
}

hydra::RunConfig hemisphere_sweep(const hydra::PluginRegistry& registry, long long panels, int frequencies,
                                  const std::string& drift, const std::string& symmetry, const std::string& green,
                                  const fs::path& out) {
  hydra::RunConfig c;
  c.name = "bench";
  c.environment.rho = 1000;
  c.environment.g = 9.81;
  if (green == "finite_depth") c.environment.depth = 3.0;
  hydra::BodyConfig b;
  b.name = "hemi";
  b.mesh.generator = "hemisphere";
  const auto& gen = registry.generator("hemisphere");
  b.mesh.plugin = gen.descriptor.name;
  b.mesh.generator_params = hydra::ParamSet::defaults(std::get<hydra::GeneratorSpec>(gen.descriptor.spec).params);
  b.mesh.generator_params.set("panels", panels);
  b.symmetry = {symmetry == "xy", symmetry != "none"};
  // The example's mass: rho (2/3) pi a^3, CoG at z = -3a/8 (configs/examples/hemisphere.yaml).
  b.mass =
      hydra::MassProperties{2094.395, hydra::Vec3(0, 0, -0.375),
                            2094.395 * hydra::Vec3(0.5093 * 0.5093, 0.5093 * 0.5093, 0.6325 * 0.6325).asDiagonal()};
  c.bodies.push_back(b);
  for (int i = 0; i < frequencies; ++i) c.omegas.push_back(0.5 + 2.5 * i / std::max(frequencies - 1, 1));
  c.headings_deg = {0, 90};
  c.greens.push_back(choice(registry, green, hydra::PluginKind::green));
  if (drift != "none") c.drifts.push_back(choice(registry, "near_field", hydra::PluginKind::drift));
  if (drift == "all")
    for (const char* m : {"far_field", "middle_field"})
      c.drifts.push_back(choice(registry, m, hydra::PluginKind::drift));
  c.outputs.directory = out;  // no formats: nothing is written
  return c;
}

// Peak resident memory since the last reset (VmHWM; writing 5 to clear_refs
// resets it to the current). main() has every large block mapped on its own,
// so that freed matrices leave the resident set and each run's peak is its own.
void reset_peak_memory() { std::ofstream("/proc/self/clear_refs") << "5"; }
double peak_memory_mb() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return 0.0;
}

struct Timed {
  hydra::RunResults results;
  double seconds = 0.0, peak_mb = 0.0;
};

Timed run(hydra::RunConfig config, const hydra::PluginRegistry& registry, bool concurrent, int threads) {
  config.parallel.threads = threads;
  config.parallel.frequencies = concurrent ? hydra::ConcurrentFrequencies::yes : hydra::ConcurrentFrequencies::no;
  reset_peak_memory();
  const auto t0 = std::chrono::steady_clock::now();
  Timed t{hydra::run_pipeline(config, registry)};
  t.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  t.peak_mb = peak_memory_mb();
  return t;
}

// Largest |a - b| over a quantity, relative to its largest |a|.
template <class Get>
double relative_difference(const hydra::RunResults& a, const hydra::RunResults& b, Get get) {
  double diff = 0.0, scale = 0.0;
  for (std::size_t f = 0; f < a.frequencies.size(); ++f) {
    diff = std::max(diff, (get(a.frequencies[f]) - get(b.frequencies[f])).cwiseAbs().maxCoeff());
    scale = std::max(scale, get(a.frequencies[f]).cwiseAbs().maxCoeff());
  }
  return scale > 0 ? diff / scale : diff;
}

double drift_difference(const hydra::RunResults& a, const hydra::RunResults& b) {
  double diff = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < a.drift.size(); ++i) {
    diff = std::max(diff, std::abs(a.drift[i].value - b.drift[i].value));
    scale = std::max(scale, std::abs(a.drift[i].value));
  }
  return scale > 0 ? diff / scale : diff;
}

// "identical" or the largest relative difference of each quantity.
std::string compare(const hydra::RunResults& a, const hydra::RunResults& b) {
  const double am = relative_difference(a, b, [](const auto& f) -> Eigen::MatrixXd { return f.added_mass; });
  const double bd = relative_difference(a, b, [](const auto& f) -> Eigen::MatrixXd { return f.damping; });
  const double x = relative_difference(a, b, [](const auto& f) -> Eigen::MatrixXcd { return f.excitation; });
  const double rao = relative_difference(a, b, [](const auto& f) -> Eigen::MatrixXcd { return f.rao; });
  const double d = drift_difference(a, b);
  if (am == 0 && bd == 0 && x == 0 && rao == 0 && d == 0 && a.drift.size() == b.drift.size()) return "identical";
  char s[200];
  std::snprintf(s, sizeof s, "differ: added mass %.1e, damping %.1e, excitation %.1e, RAO %.1e, drift %.1e", am, bd, x,
                rao, d);
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: bench_parallel_frequencies PANELS [FREQUENCIES] [none|near|all] [REPEAT] [none|y|xy] "
                 "[THREADS] [GREEN]\n");
    return 2;
  }
  const long long panels = std::atoll(argv[1]);
  const int frequencies = argc > 2 ? std::atoi(argv[2]) : 8;
  const std::string drift = argc > 3 ? argv[3] : "none";
  if (drift != "none" && drift != "near" && drift != "all") {
    std::fprintf(stderr, "bench_parallel_frequencies: DRIFT is none, near or all, not '%s'\n", drift.c_str());
    return 2;
  }
  const int repeat = argc > 4 ? std::atoi(argv[4]) : 2;
  const std::string symmetry = argc > 5 ? argv[5] : "none";
  const int threads = argc > 6 ? std::atoi(argv[6]) : omp_get_max_threads();
  const std::string green_name = argc > 7 ? argv[7] : "deep_water";
  spdlog::set_level(spdlog::level::err);
  mallopt(M_MMAP_THRESHOLD,
          1 << 20);  // fixed: glibc would raise it after the first frees  // the 1.5% mass warning of coarse meshes

  hydra::PluginRegistry registry;
  registry.add_search_path(HYDRA_PLUGIN_DIR);
  registry.load_all();
  const fs::path out = fs::temp_directory_path() / ("hydra_bench_parallel_" + std::to_string(getpid()));
  const hydra::RunConfig config = hemisphere_sweep(registry, panels, frequencies, drift, symmetry, green_name, out);

  // The Rankine part, as the pipeline assembles it (all threads, both
  // modes); its solver is gone before the runs, so that peak memory is theirs.
  omp_set_num_threads(threads);
  const hydra::Mesh mesh = hydra::load_body_mesh(config.bodies[0], registry);
  const double rankine = [&] {
    hydra::SolverOptions options;
    options.velocities = drift != "none";  // near_field and middle_field need them
    auto green = registry.create_as<hydra::GreenFunction>(registry.get(green_name, hydra::PluginKind::green),
                                                          config.greens[0].params);
    const hydra::FirstOrderSolver solver({hydra::SolverBody{"hemi", mesh, hydra::Vec3::Zero(), false, {}}},
                                         config.environment, green, options);
    return solver.rankine_assembly_seconds();
  }();

  Timed best[2];
  std::string samples[2];  // every run's time per frequency: how noisy the machine was
  for (int r = 0; r < repeat; ++r)
    for (int concurrent = 0; concurrent < 2; ++concurrent) {
      Timed t = run(config, registry, concurrent, threads);
      samples[concurrent] += " " + std::to_string((t.seconds - rankine) / frequencies).substr(0, 5);
      if (r == 0 || t.seconds < best[concurrent].seconds) best[concurrent] = std::move(t);
    }
  const Timed one_thread = run(config, registry, false, 1);
  fs::remove_all(out);

  const double serial = (best[0].seconds - rankine) / frequencies,
               concurrent = (best[1].seconds - rankine) / frequencies;
  std::printf(
      "%s panels %5zu symmetry %-4s drift %-4s threads %d frequencies %d | Rankine %.3f s | per frequency: "
      "serial %.3f s, concurrent %.3f s (%.2fx) | peak RSS %.0f / %.0f MB\n",
      green_name.c_str(), mesh.size(), symmetry.c_str(), drift.c_str(), threads, frequencies, rankine, serial,
      concurrent, serial / concurrent, best[0].peak_mb, best[1].peak_mb);
  std::printf("  runs: serial%s s, concurrent%s s\n", samples[0].c_str(), samples[1].c_str());
  std::printf("  concurrent vs serial on 1 thread: %s\n", compare(one_thread.results, best[1].results).c_str());
  std::printf("  concurrent vs serial on %d threads: %s\n", threads, compare(best[0].results, best[1].results).c_str());
  return 0;
}

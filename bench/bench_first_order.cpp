// One frequency of the first-order problem (6 radiation + 1 diffraction) on a
// hemisphere mesh: time split into the frequency-independent Rankine part,
// the per-frequency assembly, the LU factorisation and the rest, with peak
// memory. One configuration per process, so that peak memory is its own.
// The LU's rate is given as a fraction of the machine's dgemm rate measured
// in the same process on the same threads (after the solves, so that its
// matrices do not count in the peak memory).
// SYMMETRY (none, y or xy) solves by the hemisphere's symmetry planes:
// half- or quarter-size problems, the same results. LID (none or lid) adds
// the automatic irregular-frequency lid (bem/lid.hpp); VELOCITIES
// (potential or velocities) also solves the source formulation. METHOD (lu
// by default, mixed, gmres or automatic) is the linear solver
// (linear_solve.hpp); for methods other than the LU the "LU" column is the
// whole linear solve.
// BLAS_THREADS (default THREADS) sets OpenBLAS's threads apart from OpenMP's.
//   bench_first_order PANELS THREADS [REPEAT] [SYMMETRY] [LID] [VELOCITIES] [METHOD] [BLAS_THREADS]
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <omp.h>

#include "bem/lid.hpp"
#include "bem/solver.hpp"
#include "hydra/io/mesh_io.hpp"
#include "plugin/registry.hpp"

extern "C" {
void openblas_set_num_threads(int);
void dgemm_(const char* ta, const char* tb, const int* m, const int* n, const int* k, const double* alpha,
            const double* a, const int* lda, const double* b, const int* ldb, const double* beta, double* c,
            const int* ldc, std::size_t, std::size_t);
}

namespace {

// The machine's dgemm rate on these threads (GFLOP/s, 2 n^3 per product of
// n x n matrices, best of 3): the reference the LU's rate is judged by.
double dgemm_gflops(int n) {
  std::vector<double> a(static_cast<std::size_t>(n) * n, 0.5), b(a.size(), 0.25), c(a.size(), 0.0);
  const double one = 1.0, zero = 0.0;
  double best = 1e300;
  for (int r = 0; r < 3; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    dgemm_("N", "N", &n, &n, &n, &one, a.data(), &n, b.data(), &n, &zero, c.data(), &n, 1, 1);
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return 2.0 * n * n * static_cast<double>(n) / best * 1e-9;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr,
                 "usage: bench_first_order PANELS THREADS [REPEAT] [none|y|xy] [none|lid] [potential|velocities] "
                 "[METHOD] [BLAS_THREADS]\n");
    return 2;
  }
  const long long panels = std::atoll(argv[1]);
  const int threads = std::atoi(argv[2]);
  const int repeat = argc > 3 ? std::atoi(argv[3]) : 3;
  const std::string symmetry = argc > 4 ? argv[4] : "none";
  const std::string lid = argc > 5 ? argv[5] : "none";
  const std::string formulation = argc > 6 ? argv[6] : "potential";
  if (symmetry != "none" && symmetry != "y" && symmetry != "xy") {
    std::fprintf(stderr, "bench_first_order: SYMMETRY is none, y or xy, not '%s'\n", symmetry.c_str());
    return 2;
  }
  hydra::SolverOptions options;
  options.linear.method = hydra::LinearMethod::lu;
  const std::string method = argc > 7 ? argv[7] : "lu";
  if ((lid != "none" && lid != "lid") || (formulation != "potential" && formulation != "velocities") ||
      !hydra::parse_linear_method(method, options.linear.method)) {
    std::fprintf(stderr,
                 "bench_first_order: LID is none or lid, VELOCITIES potential or velocities, METHOD "
                 "automatic, lu, mixed or gmres\n");
    return 2;
  }
  const int blas_threads = argc > 8 ? std::atoi(argv[8]) : threads;
  omp_set_num_threads(threads);
  openblas_set_num_threads(blas_threads);

  hydra::PluginRegistry registry;
  registry.add_search_path(HYDRA_PLUGIN_DIR);
  registry.load_all();
  const auto& gen = registry.generator("hemisphere");
  hydra::ParamSet params = hydra::ParamSet::defaults(std::get<hydra::GeneratorSpec>(gen.descriptor.spec).params);
  params.set("panels", panels);
  hydra::Mesh mesh = registry.create_as<hydra::MeshGenerator>(gen, {})->generate(params);
  const auto& green_plugin = registry.get("deep_water", hydra::PluginKind::green);
  auto green =
      registry.create_as<hydra::GreenFunction>(green_plugin, hydra::ParamSet::defaults(green_plugin.descriptor.params));
  mesh.set_symmetry({symmetry == "xy", symmetry != "none"});
  hydra::Environment env;
  env.rho = 1000;
  env.g = 9.81;
  hydra::SolverBody body{"hemi", mesh, hydra::Vec3::Zero(), false, {}};
  if (lid == "lid") body.lid = hydra::make_lid(mesh, body.name);
  options.velocities = formulation == "velocities";
  const hydra::FirstOrderSolver solver({body}, env, green, options);

  double best_total = 1e300;
  hydra::SolveTimings best;
  for (int r = 0; r < repeat; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto sol = solver.solve(std::sqrt(9.81), {0.0});  // ka = 1
    const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (total < best_total) best_total = total, best = hydra::FirstOrderAccess::timings(sol);
  }
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const double n = static_cast<double>(mesh.size()), n_lid = static_cast<double>(body.lid.size());
  // complex LU: 8/3 N^3 real flops per matrix of size N (hull + lid unknowns), one or two systems
  const double blocks = symmetry == "xy" ? 4.0 : symmetry == "y" ? 2.0 : 1.0;
  const double m = (n + n_lid) / blocks;  // size of each class's matrix
  const double systems = options.velocities ? 2.0 : 1.0;
  const double lu_gflops = systems * blocks * (8.0 / 3.0) * m * m * m / best.factorization * 1e-9;
  const double matrices_mb =
      blocks * (1.0 + systems) * 16.0 * m * m / 1e6;  // S, 2 pi I - D (and the source system) of every class
  const double peak_mb = usage.ru_maxrss / 1024.0;    // before the dgemm's own matrices
  const double dgemm = dgemm_gflops(2048);
  std::printf(
      "panels %6.0f lid %4.0f threads %d (BLAS %d) symmetry %-4s %-10s | rankine (once) %7.3f s | per frequency: total "
      "%7.3f s = "
      "assembly %7.3f + LU %7.3f (%5.1f GFLOP/s, %3.0f%% of dgemm %5.1f) + rest %6.3f | peak RSS %7.1f MB "
      "(complex matrices %7.1f MB) | %s %s\n",
      n, n_lid, threads, blas_threads, symmetry.c_str(), formulation.c_str(), solver.rankine_assembly_seconds(),
      best_total, best.assembly, best.factorization, lu_gflops, 100.0 * lu_gflops / dgemm, dgemm, best.solve, peak_mb,
      matrices_mb, method.c_str(), hydra::describe(best.linear_solves).c_str());
  return 0;
}

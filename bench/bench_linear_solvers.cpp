// The linear solvers of linear_solve.hpp on the real boundary-integral system
// of the floating hemisphere (deep water, ka = 1 by default): (2 pi I - D)
// phi = -S q for 6 radiation + H diffraction right-hand sides (H = 1 by
// default, headings evenly spaced in [0, 180) deg), assembled as
// FirstOrderSolver::solve does (no symmetry). For each size, number of
// headings and thread count: each method's time (best of REPEAT), iterations
// and largest relative difference from the LU solution,
// max_j ||x_j - x_lu,j||_2 / ||x_lu,j||_2, the 1-norm condition number
// estimate of the matrix (LAPACK zgecon), and the break-even of GMRES: the
// iterations that cost one LU, and that count times columns / N (the
// constant automatic_method() uses). Methods are compared within one run:
// the machine may be loaded.
//   bench_linear_solvers [PANELS,...] [THREADS,...] [REPEAT] [HEADINGS,...] [KA] [BLOCK]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <sstream>
#include <string>

#include <omp.h>

#include "bem/linear_solve.hpp"
#include "hydra/bem/waves.hpp"
#include "hydra/greens/green_function.hpp"
#include "hydra/io/mesh_io.hpp"
#include "plugin/registry.hpp"

extern "C" {
void openblas_set_num_threads(int);
void zgetrf_(const int* m, const int* n, std::complex<double>* a, const int* lda, int* ipiv, int* info);
void zgecon_(const char* norm, const int* n, const std::complex<double>* a, const int* lda, const double* anorm,
             double* rcond, std::complex<double>* work, double* rwork, int* info, std::size_t norm_len);
}

namespace {

using hydra::LinearMethod;

std::vector<int> list(const char* arg, std::vector<int> fallback) {
  if (!arg) return fallback;
  std::vector<int> v;
  std::stringstream s(arg);
  for (std::string item; std::getline(s, item, ',');) v.push_back(std::atoi(item.c_str()));
  return v;
}

struct System {
  Eigen::MatrixXcd A, B;
  std::vector<hydra::Vec3> points;
};

// (2 pi I - D) and -S q at omega, as in FirstOrderSolver::solve: the
// kernel's blocks column by column (every centroid, one panel).
System assemble(const hydra::Mesh& mesh, const hydra::GreenFunction& green, const hydra::Environment& env, double omega,
                int headings) {
  const auto& panels = mesh.panels();
  const int n = static_cast<int>(panels.size());
  const auto kernel = green.bind(panels, env);
  System s;
  s.A.resize(n, n);
  Eigen::MatrixXcd S(n, n), q(n, 6 + headings);
  std::vector<hydra::Vec3> centroids;
  for (const auto& p : panels) centroids.push_back(p.centroid);
#pragma omp parallel for schedule(dynamic, 8)
  for (int j = 0; j < n; ++j) {
    Eigen::MatrixXd rs(n, 1), rd(n, 1), none;
    Eigen::MatrixXcd ws(n, 1), wd(n, 1), wave_none;
    hydra::RankineBlock rankine{rs, rd, none, none, none};
    hydra::WaveBlock wave{ws, wd, wave_none, wave_none, wave_none};
    const int column[] = {j};
    const hydra::BlockRequest request{column, centroids};
    kernel->rankine_block(request, rankine);
    kernel->wave_block(request, omega, wave);
    S.col(j) = rs.col(0).cast<std::complex<double>>() + ws.col(0);
    s.A.col(j) = -(rd.col(0).cast<std::complex<double>>() + wd.col(0));
  }
  s.A.diagonal().array() += 2.0 * std::numbers::pi;
  for (int i = 0; i < n; ++i) {
    const auto& p = panels[i];
    q.block<1, 3>(i, 0) = p.normal.transpose().cast<std::complex<double>>();
    q.block<1, 3>(i, 3) = p.centroid.cross(p.normal).transpose().cast<std::complex<double>>();
    for (int h = 0; h < headings; ++h) {
      const hydra::IncidentWave wave(omega, std::numbers::pi * h / headings, env);
      q(i, 6 + h) = -hydra::normal_component(wave.velocity(p.centroid), p.normal);
    }
    s.points.push_back(p.centroid);
  }
  s.B = -S * q;
  return s;
}

double condition_number(Eigen::MatrixXcd A) {
  const int n = static_cast<int>(A.rows());
  const double norm1 = A.cwiseAbs().colwise().sum().maxCoeff();
  std::vector<int> pivots(n);
  int info = 0;
  zgetrf_(&n, &n, A.data(), &n, pivots.data(), &info);
  double rcond = 0.0;
  std::vector<std::complex<double>> work(2 * n);
  std::vector<double> rwork(2 * n);
  const char one = '1';
  zgecon_(&one, &n, A.data(), &n, &norm1, &rcond, work.data(), rwork.data(), &info, 1);
  return 1.0 / rcond;
}

double difference(const Eigen::MatrixXcd& X, const Eigen::MatrixXcd& reference) {
  double worst = 0.0;
  for (Eigen::Index j = 0; j < X.cols(); ++j)
    worst = std::max(worst, (X.col(j) - reference.col(j)).norm() / reference.col(j).norm());
  return worst;
}

struct Variant {
  const char* name;
  LinearMethod method;
  hydra::Preconditioner preconditioner;
};

}  // namespace

int main(int argc, char** argv) {
  const auto sizes = list(argc > 1 ? argv[1] : nullptr, {1024, 2048, 4096});
  const auto thread_counts = list(argc > 2 ? argv[2] : nullptr, {1, 2});
  const int repeat = argc > 3 ? std::atoi(argv[3]) : 2;
  const auto heading_counts = list(argc > 4 ? argv[4] : nullptr, {1});
  const double ka = argc > 5 ? std::atof(argv[5]) : 1.0;
  const int block = argc > 6 ? std::atoi(argv[6]) : 0;

  hydra::PluginRegistry registry;
  registry.add_search_path(HYDRA_PLUGIN_DIR);
  registry.load_all();
  const auto& gen = registry.generator("hemisphere");
  const auto& green_plugin = registry.get("deep_water", hydra::PluginKind::green);
  auto green =
      registry.create_as<hydra::GreenFunction>(green_plugin, hydra::ParamSet::defaults(green_plugin.descriptor.params));
  hydra::Environment env;
  env.rho = 1000;
  env.g = 9.81;
  const Variant variants[] = {{"lu", LinearMethod::lu, hydra::Preconditioner::diagonal},
                              {"mixed", LinearMethod::mixed, hydra::Preconditioner::diagonal},
                              {"gmres diagonal", LinearMethod::gmres, hydra::Preconditioner::diagonal},
                              {"gmres block-jacobi", LinearMethod::gmres, hydra::Preconditioner::block_jacobi},
                              {"automatic", LinearMethod::automatic, hydra::Preconditioner::block_jacobi}};

  for (int panels : sizes) {
    hydra::ParamSet params = hydra::ParamSet::defaults(std::get<hydra::GeneratorSpec>(gen.descriptor.spec).params);
    params.set("panels", static_cast<long long>(panels));
    const hydra::Mesh mesh = registry.create_as<hydra::MeshGenerator>(gen, {})->generate(params);
    for (int headings : heading_counts) {
      omp_set_num_threads(2);
      openblas_set_num_threads(2);
      const System system = assemble(mesh, *green, env, std::sqrt(9.81 * ka), headings);
      const int n = static_cast<int>(system.A.rows()), columns = static_cast<int>(system.B.cols());
      std::printf("panels %d, %d right-hand sides, ka = %g: kappa_1(A) = %.3g, automatic: %s\n", n, columns, ka,
                  condition_number(system.A), hydra::linear_method_name(hydra::automatic_method(n, columns)));
      Eigen::MatrixXcd reference = system.B;
      {
        Eigen::MatrixXcd A = system.A;
        hydra::lu_solve(A, reference);
      }
      for (int threads : thread_counts) {
        omp_set_num_threads(threads);
        openblas_set_num_threads(threads);
        double lu_seconds = 0.0;
        for (const auto& v : variants) {
          double best = 1e300, diff = 0.0;
          hydra::LinearSolveStats stats;
          for (int r = 0; r < repeat; ++r) {
            Eigen::MatrixXcd A = system.A, X = system.B;
            hydra::LinearSolveOptions options;
            options.method = v.method;
            options.preconditioner = v.preconditioner;
            options.block_size = block;
            const auto s = hydra::linear_solve(A, X, options, system.points);
            if (s.seconds < best) best = s.seconds, stats = s;
            diff = std::max(diff, difference(X, reference));
          }
          if (v.method == LinearMethod::lu) lu_seconds = best;
          const char* unit = stats.attempted == LinearMethod::mixed   ? "refinement"
                             : stats.attempted == LinearMethod::gmres ? "iterations"
                                                                      : "";
          std::printf(
              "  panels %5d rhs %2d threads %d %-19s %8.3f s (%5.2f x lu) | %3d %-10s | residual %8.1e | "
              "vs LU %8.1e",
              n, columns, threads, v.name, best, best / lu_seconds, stats.iterations, unit, stats.residual, diff);
          if (v.method == LinearMethod::gmres && stats.iterations > 0) {
            const double break_even = lu_seconds / (best / stats.iterations);
            std::printf(" | break-even %4.0f iterations = %.3f N / rhs", break_even, break_even * columns / n);
          }
          std::printf("%s\n", stats.fallback ? "  (fell back to the LU)" : "");
          std::fflush(stdout);
        }
      }
    }
  }
  return 0;
}

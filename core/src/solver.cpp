#include "hydra/bem/solver.hpp"

#include <chrono>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "hydra/error.hpp"

// LAPACK / BLAS (OpenBLAS), Fortran interface with 32-bit integers.
extern "C" {
void zgetrf_(const int* m, const int* n, std::complex<double>* a, const int* lda, int* ipiv, int* info);
void zgetrs_(const char* trans, const int* n, const int* nrhs, const std::complex<double>* a, const int* lda,
             const int* ipiv, std::complex<double>* b, const int* ldb, int* info, std::size_t trans_len);
void zgemm_(const char* transa, const char* transb, const int* m, const int* n, const int* k,
            const std::complex<double>* alpha, const std::complex<double>* a, const int* lda,
            const std::complex<double>* b, const int* ldb, const std::complex<double>* beta,
            std::complex<double>* c, const int* ldc, std::size_t la, std::size_t lb);
}

namespace hydra {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::shared_ptr<BemGeometry> make_geometry(const std::vector<SolverBody>& bodies) {
  auto g = std::make_shared<BemGeometry>();
  std::size_t total = 0;
  for (const auto& b : bodies) total += b.mesh.size();
  const int B = static_cast<int>(bodies.size());
  g->generalised_normals = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(total), 6 * B);
  for (int b = 0; b < B; ++b) {
    g->body_names.push_back(bodies[b].name);
    g->reference_points.push_back(bodies[b].reference_point);
    g->fixed.push_back(bodies[b].fixed);
    for (const auto& p : bodies[b].mesh.panels()) {
      const auto row = static_cast<Eigen::Index>(g->panels.size());
      g->generalised_normals.block<1, 3>(row, 6 * b) = p.normal.transpose();
      g->generalised_normals.block<1, 3>(row, 6 * b + 3) =
          (p.centroid - bodies[b].reference_point).cross(p.normal).transpose();
      g->panels.push_back(p);
      g->body_of_panel.push_back(b);
    }
    const int offset = static_cast<int>(g->panels.size() - bodies[b].mesh.size());
    for (auto s : bodies[b].mesh.waterline(1e-6 * bodies[b].mesh.characteristic_length())) {
      s.panel += offset;
      g->waterline.push_back(s);
    }
  }
  return g;
}

}  // namespace

void lu_solve(Eigen::MatrixXcd& matrix, Eigen::MatrixXcd& rhs, double* factor_seconds) {
  const int n = static_cast<int>(matrix.rows()), nrhs = static_cast<int>(rhs.cols());
  std::vector<int> pivots(static_cast<std::size_t>(n));
  int info = 0;
  const auto t0 = Clock::now();
  zgetrf_(&n, &n, matrix.data(), &n, pivots.data(), &info);
  if (factor_seconds) *factor_seconds = seconds_since(t0);
  if (info != 0)
    throw Error(fmt::format("the boundary-integral matrix is singular (LAPACK zgetrf info {}): check the mesh "
                            "for duplicate or overlapping panels", info));
  const char trans = 'N';
  zgetrs_(&trans, &n, &nrhs, matrix.data(), &n, pivots.data(), rhs.data(), &n, &info, 1);
  if (info != 0) throw Error(fmt::format("LAPACK zgetrs failed (info {})", info));
}

FirstOrderSolver::FirstOrderSolver(const std::vector<SolverBody>& bodies, const Environment& environment,
                                   std::shared_ptr<GreenFunction> green, SolverOptions options)
    : geometry_(make_geometry(bodies)), environment_(environment), green_(std::move(green)), options_(options) {
  std::string reason;
  if (!green_->supports(environment_, reason)) throw InputError("green function: " + reason);
  green_->prepare(geometry_->panels, environment_);
  assemble_rankine();
}

void FirstOrderSolver::assemble_rankine() {
  const auto t0 = Clock::now();
  const int n = geometry_->panel_count();
  rankine_single_.resize(n, n);
  rankine_double_.resize(n, n);
  if (options_.velocities) rankine_normal_gradient_.resize(n, n);
  const auto& panels = geometry_->panels;
#pragma omp parallel for schedule(dynamic, 8)
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const PanelInfluence f = green_->influence_rankine(j, panels[i].centroid);
      rankine_single_(i, j) = f.single_layer.real();
      rankine_double_(i, j) = f.double_layer.real();
      if (options_.velocities) rankine_normal_gradient_(i, j) = f.gradient.real().dot(panels[i].normal);
    }
  rankine_seconds_ = seconds_since(t0);
}

FirstOrderSolution FirstOrderSolver::solve(double omega, const std::vector<double>& headings_rad) const {
  std::string reason;
  if (!green_->supports_frequency(environment_, omega, reason)) throw InputError("green function: " + reason);
  SolveTimings timings;
  const int n = geometry_->panel_count();
  const bool limit = omega == 0.0 || !std::isfinite(omega);
  const std::vector<double> headings = limit ? std::vector<double>{} : headings_rad;
  const auto& panels = geometry_->panels;

  // (2 pi I - D) and S, Rankine parts plus this frequency's wave parts; and
  // for velocities the source-formulation matrix (-2 pi I + K).
  auto t0 = Clock::now();
  const bool velocities = options_.velocities;
  Eigen::MatrixXcd lhs(n, n), single(n, n), source_lhs(velocities ? n : 0, velocities ? n : 0);
#pragma omp parallel for schedule(dynamic, 8)
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const PanelInfluence w = green_->influence_wave(j, panels[i].centroid, omega);
      single(i, j) = rankine_single_(i, j) + w.single_layer;
      lhs(i, j) = -(rankine_double_(i, j) + w.double_layer);
      if (velocities)
        source_lhs(i, j) = rankine_normal_gradient_(i, j) + normal_component(w.gradient, panels[i].normal);
    }
  lhs.diagonal().array() += 2.0 * std::numbers::pi;
  if (velocities) source_lhs.diagonal().array() -= 2.0 * std::numbers::pi;
  timings.assembly = seconds_since(t0);

  // Right-hand sides -S q: radiation (generalised normals) and diffraction (-dphi_I/dn).
  t0 = Clock::now();
  const int R = 6 * geometry_->body_count(), H = static_cast<int>(headings.size());
  Eigen::MatrixXcd q(n, R + H);
  q.leftCols(R) = geometry_->generalised_normals.cast<std::complex<double>>();
  for (int h = 0; h < H; ++h) {
    const IncidentWave wave(omega, headings[h], environment_);
    for (int i = 0; i < n; ++i) q(i, R + h) = -normal_component(wave.velocity(panels[i].centroid), panels[i].normal);
  }
  Eigen::MatrixXcd rhs(n, R + H);
  const std::complex<double> minus_one(-1.0), zero(0.0);
  const int cols = R + H;
  const char no = 'N';
  zgemm_(&no, &no, &n, &cols, &n, &minus_one, single.data(), &n, q.data(), &n, &zero, rhs.data(), &n, 1, 1);
  single.resize(0, 0);  // release before the factorisation needs its workspace
  double factor = 0.0;
  lu_solve(lhs, rhs, &factor);
  timings.factorization = factor;
  Eigen::MatrixXcd sources;
  if (velocities) {
    lhs.resize(0, 0);
    sources = q;
    lu_solve(source_lhs, sources, &factor);
    timings.factorization += factor;
  }
  timings.solve = seconds_since(t0) - timings.factorization;
  FirstOrderSolution solution(geometry_, environment_, omega, headings, std::move(rhs), std::move(q), timings);
  if (velocities) solution.set_sources(std::move(sources), green_);
  return solution;
}

}  // namespace hydra

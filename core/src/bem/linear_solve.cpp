#include "bem/linear_solve.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>

#include <fmt/format.h>
#include <Eigen/LU>

#include "hydra/error.hpp"
#include "hydra/util/log.hpp"

// LAPACK / BLAS (OpenBLAS), Fortran interface with 32-bit integers.
extern "C" {
void zgetrf_(const int* m, const int* n, std::complex<double>* a, const int* lda, int* ipiv, int* info);
void zgetrs_(const char* trans, const int* n, const int* nrhs, const std::complex<double>* a, const int* lda,
             const int* ipiv, std::complex<double>* b, const int* ldb, int* info, std::size_t trans_len);
void cgetrf_(const int* m, const int* n, std::complex<float>* a, const int* lda, int* ipiv, int* info);
void cgetrs_(const char* trans, const int* n, const int* nrhs, const std::complex<float>* a, const int* lda,
             const int* ipiv, std::complex<float>* b, const int* ldb, int* info, std::size_t trans_len);
void zgemm_(const char* transa, const char* transb, const int* m, const int* n, const int* k,
            const std::complex<double>* alpha, const std::complex<double>* a, const int* lda,
            const std::complex<double>* b, const int* ldb, const std::complex<double>* beta, std::complex<double>* c,
            const int* ldc, std::size_t la, std::size_t lb);
}

namespace hydra {

namespace {

using cd = std::complex<double>;
using cf = std::complex<float>;
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

constexpr double kInf = std::numeric_limits<double>::infinity();

// Refinement must shrink the largest relative residual at least this much
// per step: each step multiplies the error by about c kappa(A) u_single, so
// a ratio above 1/2 means kappa(A) u_single is near 1, where refinement
// needs more steps than the single-precision LU saves, or diverges.
constexpr double kRefinementContraction = 0.5;

// One GMRES iteration on s right-hand sides (a zgemm reading the matrix
// once, at memory bandwidth) against an LU (compute bound): measured on the
// project's machine, an LU costs as much as 0.086 to 0.67 N / s iterations
// (516 to 4170 unknowns, 7 and 14 right-hand sides, 1 and 2 threads; the
// lowest at 4170 on 2 threads, where the LU gains most from the second
// core); near the low end, so that `automatic` errs towards the LU.
constexpr double kLuIterationsPerUnknown = 0.1;

// `automatic` chooses GMRES where an LU costs this many iterations: more
// than any system measured needs (7-15 smooth hull, 14-22 sharp-edged,
// two bodies or an irregular frequency, 28-39 with a lid at 1176 unknowns
// and 31 at 3384, block Jacobi), so GMRES is
// expected at well under half an LU, and a failed attempt costs at most
// about one LU more.
constexpr int kAutomaticGmresIterations = 40;

// Below this size the single-precision LU does not reliably pay for its copy
// and refinement step (measured: 0.58 to 1.05 of the LU's time at 516
// unknowns, 0.63 to 0.77 at 1010, 0.60 to 0.66 at 2016).
constexpr int kAutomaticMixedSize = 800;

// A restart cycle of GMRES must shrink the largest relative residual at
// least this much, else it has stagnated (restarted GMRES can stall when
// the restart length is shorter than the spectrum needs).
constexpr double kCycleContraction = 0.9;

// GMRES's inner loop stops on the residual its least-squares problem
// estimates; that equals the true residual up to round-off, and the true one
// decides. Stopping the estimate at half the tolerance saves a restart cycle
// when the two differ in the last digits, for about one iteration more.
constexpr double kEstimateMargin = 0.5;

// R = B - A X (zgemm on the double matrix: the residual refinement and GMRES restarts need).
void residual(const Eigen::MatrixXcd& A, const Eigen::MatrixXcd& X, const Eigen::MatrixXcd& B, Eigen::MatrixXcd& R) {
  const int n = static_cast<int>(A.rows()), cols = static_cast<int>(X.cols());
  R = B;
  const cd minus_one(-1.0), one(1.0);
  const char no = 'N';
  zgemm_(&no, &no, &n, &cols, &n, &minus_one, A.data(), &n, X.data(), &n, &one, R.data(), &n, 1, 1);
}

// W = A Z.
void product(const Eigen::MatrixXcd& A, const Eigen::MatrixXcd& Z, Eigen::MatrixXcd& W) {
  const int n = static_cast<int>(A.rows()), cols = static_cast<int>(Z.cols());
  W.resize(n, cols);
  const cd one(1.0), zero(0.0);
  const char no = 'N';
  zgemm_(&no, &no, &n, &cols, &n, &one, A.data(), &n, Z.data(), &n, &zero, W.data(), &n, 1, 1);
}

// ||b_j - A x_j|| / ||b_j|| per column (a zero column's solution is zero: 0).
Eigen::VectorXd relative_residuals(const Eigen::MatrixXcd& R, const Eigen::VectorXd& b_norms) {
  Eigen::VectorXd r = R.colwise().norm().transpose();
  for (Eigen::Index j = 0; j < r.size(); ++j) r(j) = b_norms(j) > 0.0 ? r(j) / b_norms(j) : 0.0;
  return r;
}

// The largest entry, or infinity if any is not finite (a NaN never passes a test).
double worst(const Eigen::VectorXd& relative) { return relative.allFinite() ? relative.maxCoeff() : kInf; }

LinearSolveStats fall_back(Eigen::MatrixXcd& matrix, Eigen::MatrixXcd& rhs, LinearSolveStats stats,
                           const std::string& why) {
  log::warning(fmt::format("linear system of {} unknowns, {} right-hand sides: {} {}; solved by the LU instead",
                           stats.size, stats.columns, linear_method_name(stats.attempted), why));
  double factor = 0.0;
  lu_solve(matrix, rhs, &factor);
  stats.method = LinearMethod::lu;
  stats.fallback = true;
  stats.factor_seconds += factor;
  return stats;
}

// ---------------------------------------------------------------- mixed

// Solves with the single-precision factors: X = (LU)^{-1} R, R rounded to single.
Eigen::MatrixXcd single_solve(const Eigen::MatrixXcf& factors, const std::vector<int>& pivots,
                              const Eigen::MatrixXcd& R) {
  Eigen::MatrixXcf x = R.cast<cf>();
  const int n = static_cast<int>(factors.rows()), cols = static_cast<int>(R.cols());
  int info = 0;
  const char trans = 'N';
  cgetrs_(&trans, &n, &cols, factors.data(), &n, pivots.data(), x.data(), &n, &info, 1);
  if (info != 0) throw Error(fmt::format("LAPACK cgetrs failed (info {})", info));
  return x.cast<cd>();
}

// Iterative refinement (Higham 2002, ch. 12, Algorithm 12.1 with the LU in
// single precision; Buttari et al. 2007): x_0 from the single LU, then
// x_{k+1} = x_k + (LU)^{-1} (b - A x_k) with the residual in double. Each
// step gains about -log10(kappa u_single) digits: on these systems one step
// takes the single LU's relative residual 2e-7 to 2e-14 (measured).
LinearSolveStats mixed_solve(Eigen::MatrixXcd& A, Eigen::MatrixXcd& B, const LinearSolveOptions& options,
                             LinearSolveStats stats) {
  const int n = stats.size;
  const int steps = options.max_iterations > 0 ? options.max_iterations : kDefaultRefinementSteps;
  const auto t0 = Clock::now();
  Eigen::MatrixXcf factors = A.cast<cf>();  // half a double matrix: the extra memory of this method
  auto fail = [&](const std::string& why) {
    factors.resize(0, 0);  // before the LU
    return fall_back(A, B, stats, why);
  };
  if (!factors.allFinite()) return fail("found entries beyond single precision's range");
  std::vector<int> pivots(static_cast<std::size_t>(n));
  int info = 0;
  cgetrf_(&n, &n, factors.data(), &n, pivots.data(), &info);
  stats.factor_seconds = seconds_since(t0);
  if (info != 0) return fail(fmt::format("found the matrix singular in single precision (cgetrf info {})", info));

  const Eigen::VectorXd b_norms = B.colwise().norm().transpose();
  Eigen::MatrixXcd X = single_solve(factors, pivots, B), R;
  double previous = kInf;
  for (int step = 0;; ++step) {
    residual(A, X, B, R);
    const double largest = worst(relative_residuals(R, b_norms));
    stats.iterations = step;
    stats.residual = largest;
    if (largest <= options.tolerance) break;
    if (!(largest < kRefinementContraction * previous))
      return fail(fmt::format("refinement stagnated at relative residual {:.1e} after {} steps (tolerance {:.0e})",
                              largest, step, options.tolerance));
    if (step == steps)
      return fail(fmt::format("refinement did not reach the tolerance {:.0e} in {} steps (relative residual {:.1e})",
                              options.tolerance, steps, largest));
    previous = largest;
    X += single_solve(factors, pivots, R);
  }
  B.swap(X);
  return stats;
}

// ---------------------------------------------------------------- gmres

// Clusters of nearby points by recursive bisection at the median of the
// longest extent: blocks of `largest` / 2 to `largest` points.
void bisect(std::span<const Eigen::Vector3d> points, std::vector<int>& index, int begin, int end, int largest,
            std::vector<std::vector<int>>& clusters) {
  if (end - begin <= largest) {
    clusters.emplace_back(index.begin() + begin, index.begin() + end);
    return;
  }
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(kInf), hi = -lo;
  for (int k = begin; k < end; ++k) {
    lo = lo.cwiseMin(points[index[k]]);
    hi = hi.cwiseMax(points[index[k]]);
  }
  Eigen::Index axis = 0;
  (hi - lo).maxCoeff(&axis);
  const int middle = begin + (end - begin) / 2;
  std::nth_element(index.begin() + begin, index.begin() + middle, index.begin() + end,
                   [&](int a, int b) { return points[a](axis) < points[b](axis); });
  bisect(points, index, begin, middle, largest, clusters);
  bisect(points, index, middle, end, largest, clusters);
}

// M^{-1} for right preconditioning: the inverse of A's diagonal, or of its
// diagonal blocks over clusters of nearby collocation points (block Jacobi,
// one small LU per cluster). The clusters are contiguous in `order_` (a
// permutation of the unknowns), so that M^{-1} works on contiguous rows.
class JacobiPreconditioner {
 public:
  JacobiPreconditioner(const Eigen::MatrixXcd& A, Preconditioner kind, int block_size,
                       std::span<const Eigen::Vector3d> points) {
    const int n = static_cast<int>(A.rows());
    if (kind == Preconditioner::diagonal || points.empty()) {
      // A zero diagonal entry (never in a boundary-integral system) is left unscaled.
      inverse_diagonal_ = A.diagonal().unaryExpr([](cd d) { return d == 0.0 ? cd(1.0) : 1.0 / d; });
      return;
    }
    if (static_cast<int>(points.size()) != n)
      throw Error(fmt::format("linear_solve: {} points for {} unknowns", points.size(), n));
    order_.resize(static_cast<std::size_t>(n));
    std::iota(order_.begin(), order_.end(), 0);
    std::vector<std::vector<int>> clusters;
    bisect(points, order_, 0, n, std::max(1, block_size), clusters);
    int offset = 0;
    for (const auto& I : clusters) {
      const auto m = static_cast<Eigen::Index>(I.size());
      Eigen::MatrixXcd block(m, m);
      for (Eigen::Index j = 0; j < m; ++j)
        for (Eigen::Index i = 0; i < m; ++i) block(i, j) = A(I[i], I[j]);
      offsets_.push_back(offset);
      blocks_.emplace_back(block);
      offset += static_cast<int>(m);
    }
  }

  // Z <- M^{-1} Z.
  void apply(Eigen::MatrixXcd& Z) const {
    if (order_.empty()) {
      Z = inverse_diagonal_.asDiagonal() * Z;
      return;
    }
    const auto n = static_cast<Eigen::Index>(order_.size());
    Eigen::MatrixXcd permuted(n, Z.cols()), part;
    for (Eigen::Index i = 0; i < n; ++i) permuted.row(i) = Z.row(order_[i]);
    for (std::size_t c = 0; c < blocks_.size(); ++c) {
      auto rows = permuted.middleRows(offsets_[c], blocks_[c].rows());
      part = blocks_[c].solve(rows);
      rows = part;
    }
    for (Eigen::Index i = 0; i < n; ++i) Z.row(order_[i]) = permuted.row(i);
  }

 private:
  Eigen::VectorXcd inverse_diagonal_;
  std::vector<int> order_;    // the unknowns cluster by cluster
  std::vector<int> offsets_;  // of each cluster in order_
  std::vector<Eigen::PartialPivLU<Eigen::MatrixXcd>> blocks_;
};

// One right-hand side's GMRES cycle (Saad & Schultz 1986, with Givens
// rotations): the Arnoldi basis V of the preconditioned operator A M^{-1},
// the Hessenberg matrix H turned upper triangular by the rotations, and the
// rotated beta e_1, g, whose last entry's modulus is the residual norm.
struct Krylov {
  Eigen::MatrixXcd V, H;
  Eigen::VectorXcd g;
  std::vector<double> cosines;
  std::vector<cd> sines;
  int steps = 0;
  bool done = false;  // the estimated residual met the tolerance in this cycle

  void start(const Eigen::VectorXcd& r, int restart) {
    const double beta = r.norm();
    V.resize(r.size(), restart + 1);
    H.setZero(restart + 1, restart);
    g.setZero(restart + 1);
    cosines.assign(static_cast<std::size_t>(restart), 0.0);
    sines.assign(static_cast<std::size_t>(restart), cd(0.0));
    V.col(0) = r / beta;
    g(0) = beta;
    steps = 0;
    done = false;
  }

  // Takes w = A M^{-1} v_j, orthogonalises it against v_0..v_j, appends
  // v_{j+1}, and returns the residual norm |g_{j+1}|.
  double arnoldi_step(Eigen::VectorXcd w) {
    const int j = steps;
    // Classical Gram-Schmidt twice (Giraud, Langou, Rozloznik 2005: as
    // orthogonal as modified Gram-Schmidt, but in matrix-vector products).
    // The Hermitian inner product v^H w, deliberately: adjoint() conjugates V.
    const auto basis = V.leftCols(j + 1);
    Eigen::VectorXcd h = basis.adjoint() * w;
    w.noalias() -= basis * h;
    const Eigen::VectorXcd h2 = basis.adjoint() * w;
    w.noalias() -= basis * h2;
    h += h2;
    const double next = w.norm();
    H.col(j).head(j + 1) = h;
    H(j + 1, j) = next;
    // A zero `next` is the happy breakdown: the Krylov space holds the solution.
    if (next > 0.0) V.col(j + 1) = w / next;
    for (int i = 0; i < j; ++i) rotate(i, H(i, j), H(i + 1, j));
    make_rotation(j);
    rotate(j, g(j), g(j + 1));
    ++steps;
    return std::abs(g(j + 1));
  }

  // The rotation zeroing H(j + 1, j): [c s; -conj(s) c] with c real.
  void make_rotation(int j) {
    const cd a = H(j, j), b = H(j + 1, j);
    const double t = std::hypot(std::abs(a), std::abs(b));
    if (t == 0.0) {
      cosines[j] = 1.0, sines[j] = 0.0;
    } else if (std::abs(a) == 0.0) {
      cosines[j] = 0.0, sines[j] = 1.0;
    } else {
      cosines[j] = std::abs(a) / t;
      sines[j] = (a / std::abs(a)) * std::conj(b) / t;
    }
    rotate(j, H(j, j), H(j + 1, j));
  }

  void rotate(int i, cd& x, cd& y) const {
    const double c = cosines[i];
    const cd s = sines[i];
    const cd new_x = c * x + s * y;
    y = -std::conj(s) * x + c * y;
    x = new_x;
  }

  // V y with H y = g (the least-squares minimiser): the cycle's correction
  // before M^{-1}.
  Eigen::VectorXcd correction() const {
    const auto R = H.topLeftCorner(steps, steps).triangularView<Eigen::Upper>();
    const Eigen::VectorXcd y = R.solve(g.head(steps));
    return V.leftCols(steps) * y;
  }
};

// One restart cycle of GMRES on the columns `active` of X: at most `restart`
// steps (fewer if `budget` of iterations runs out); A's product with the
// current basis vector of every running column is one zgemm.
int gmres_cycle(const Eigen::MatrixXcd& A, const JacobiPreconditioner& M, const Eigen::MatrixXcd& R,
                const Eigen::VectorXd& b_norms, const std::vector<int>& active, int restart, int budget,
                double tolerance, std::vector<Krylov>& krylov, Eigen::MatrixXcd& X) {
  for (int col : active) krylov[col].start(R.col(col), restart);
  int iterations = 0;
  Eigen::MatrixXcd Z, W;
  for (int j = 0; j < restart && iterations < budget; ++j) {
    std::vector<int> running;
    for (int col : active)
      if (!krylov[col].done) running.push_back(col);
    if (running.empty()) break;
    Z.resize(A.rows(), static_cast<Eigen::Index>(running.size()));
    for (std::size_t k = 0; k < running.size(); ++k) Z.col(k) = krylov[running[k]].V.col(j);
    M.apply(Z);
    product(A, Z, W);
    ++iterations;
    for (std::size_t k = 0; k < running.size(); ++k) {
      Krylov& K = krylov[running[k]];
      const double estimate = K.arnoldi_step(W.col(k));
      K.done = estimate <= kEstimateMargin * tolerance * b_norms(running[k]);  // 0 at a breakdown
    }
  }
  Eigen::MatrixXcd update(A.rows(), static_cast<Eigen::Index>(active.size()));
  for (std::size_t k = 0; k < active.size(); ++k) update.col(k) = krylov[active[k]].correction();
  M.apply(update);
  for (std::size_t k = 0; k < active.size(); ++k) X.col(active[k]) += update.col(k);
  return iterations;
}

// Restarted GMRES from x_0 = 0 until every column's true relative residual
// meets the tolerance; falls back to the LU at the iteration limit or when a
// whole cycle hardly reduces the residual.
LinearSolveStats gmres_solve(Eigen::MatrixXcd& A, Eigen::MatrixXcd& B, const LinearSolveOptions& options,
                             std::span<const Eigen::Vector3d> points, LinearSolveStats stats) {
  const int n = stats.size, s = stats.columns;
  const int limit = options.max_iterations > 0 ? options.max_iterations : kDefaultGmresIterations;
  // Every column's basis is held at once: with many right-hand sides the
  // restart is shortened so that the bases take at most half the matrix's
  // memory (s (restart + 1) <= N / 2), but never below 10. The solver has
  // released the single-layer matrix, as large as this one, before the
  // solve, so the peak stays the assembly's.
  const int restart =
      std::min({options.restart > 0 ? options.restart : kDefaultRestart, n, limit, std::max(10, n / (2 * s) - 1)});
  const auto t0 = Clock::now();
  const JacobiPreconditioner M(A, options.preconditioner,
                               options.block_size > 0 ? options.block_size : kDefaultBlockSize, points);
  stats.factor_seconds = seconds_since(t0);

  const Eigen::VectorXd b_norms = B.colwise().norm().transpose();
  Eigen::MatrixXcd X = Eigen::MatrixXcd::Zero(n, s), R = B;
  std::vector<Krylov> krylov(static_cast<std::size_t>(s));
  double previous = kInf;
  for (int cycle = 0;; ++cycle) {
    if (cycle > 0) residual(A, X, B, R);
    const Eigen::VectorXd relative = relative_residuals(R, b_norms);
    stats.residual = worst(relative);
    std::vector<int> active;
    for (int j = 0; j < s; ++j)
      if (!(relative(j) <= options.tolerance)) active.push_back(j);  // NaN too
    if (active.empty()) break;
    if (stats.iterations >= limit)
      return fall_back(A, B, stats,
                       fmt::format("did not converge in {} iterations (relative residual {:.1e}, "
                                   "tolerance {:.0e})",
                                   stats.iterations, stats.residual, options.tolerance));
    if (!(stats.residual < kCycleContraction * previous))
      return fall_back(
          A, B, stats,
          fmt::format("stagnated at relative residual {:.1e} after {} iterations", stats.residual, stats.iterations));
    previous = stats.residual;
    stats.iterations +=
        gmres_cycle(A, M, R, b_norms, active, restart, limit - stats.iterations, options.tolerance, krylov, X);
  }
  B.swap(X);
  return stats;
}

}  // namespace

const char* linear_method_name(LinearMethod method) {
  switch (method) {
    case LinearMethod::automatic:
      return "automatic";
    case LinearMethod::lu:
      return "lu";
    case LinearMethod::mixed:
      return "mixed";
    case LinearMethod::gmres:
      return "gmres";
  }
  return "?";
}

std::vector<std::string> linear_method_names() { return {"automatic", "lu", "mixed", "gmres"}; }

bool parse_linear_method(const std::string& name, LinearMethod& method) {
  for (LinearMethod m : {LinearMethod::automatic, LinearMethod::lu, LinearMethod::mixed, LinearMethod::gmres})
    if (name == linear_method_name(m)) {
      method = m;
      return true;
    }
  return false;
}

int lu_equivalent_iterations(int size, int columns) {
  return static_cast<int>(kLuIterationsPerUnknown * size / std::max(1, columns));
}

LinearMethod automatic_method(int size, int columns) {
  if (lu_equivalent_iterations(size, columns) >= kAutomaticGmresIterations) return LinearMethod::gmres;
  if (size >= kAutomaticMixedSize && columns <= size / 8) return LinearMethod::mixed;
  return LinearMethod::lu;
}

void lu_solve(Eigen::MatrixXcd& matrix, Eigen::MatrixXcd& rhs, double* factor_seconds) {
  const int n = static_cast<int>(matrix.rows()), nrhs = static_cast<int>(rhs.cols());
  std::vector<int> pivots(static_cast<std::size_t>(n));
  int info = 0;
  const auto t0 = Clock::now();
  zgetrf_(&n, &n, matrix.data(), &n, pivots.data(), &info);
  if (factor_seconds) *factor_seconds = seconds_since(t0);
  if (info != 0)
    throw Error(
        fmt::format("the boundary-integral matrix is singular (LAPACK zgetrf info {}): check the mesh "
                    "for duplicate or overlapping panels",
                    info));
  const char trans = 'N';
  zgetrs_(&trans, &n, &nrhs, matrix.data(), &n, pivots.data(), rhs.data(), &n, &info, 1);
  if (info != 0) throw Error(fmt::format("LAPACK zgetrs failed (info {})", info));
}

LinearSolveStats linear_solve(Eigen::MatrixXcd& matrix, Eigen::MatrixXcd& rhs, const LinearSolveOptions& options,
                              std::span<const Eigen::Vector3d> points) {
  if (matrix.rows() != matrix.cols() || rhs.rows() != matrix.rows())
    throw Error(fmt::format("linear_solve: a {} x {} matrix with {} x {} right-hand sides", matrix.rows(),
                            matrix.cols(), rhs.rows(), rhs.cols()));
  const auto t0 = Clock::now();
  LinearSolveStats stats;
  stats.size = static_cast<int>(matrix.rows());
  stats.columns = static_cast<int>(rhs.cols());
  stats.attempted =
      options.method == LinearMethod::automatic ? automatic_method(stats.size, stats.columns) : options.method;
  stats.method = stats.attempted;
  if (stats.size == 0 || stats.columns == 0) return stats;
  LinearSolveOptions resolved = options;
  if (options.method == LinearMethod::automatic && stats.attempted == LinearMethod::gmres &&
      options.max_iterations == 0)
    resolved.max_iterations = lu_equivalent_iterations(stats.size, stats.columns);
  switch (stats.attempted) {
    case LinearMethod::mixed:
      stats = mixed_solve(matrix, rhs, resolved, stats);
      break;
    case LinearMethod::gmres:
      stats = gmres_solve(matrix, rhs, resolved, points, stats);
      break;
    default:
      lu_solve(matrix, rhs, &stats.factor_seconds);
      break;
  }
  stats.seconds = seconds_since(t0);
  return stats;
}

std::string describe(const std::vector<LinearSolveStats>& solves) {
  // Consecutive systems solved alike are counted: "4 x gmres (12-15 iterations)".
  auto label = [](const LinearSolveStats& s) {
    if (s.fallback) return fmt::format("{} -> lu (fallback)", linear_method_name(s.attempted));
    return std::string(linear_method_name(s.method));
  };
  std::string out;
  for (std::size_t i = 0; i < solves.size();) {
    std::size_t end = i;
    int lo = solves[i].iterations, hi = lo;
    while (end < solves.size() && label(solves[end]) == label(solves[i])) {
      lo = std::min(lo, solves[end].iterations), hi = std::max(hi, solves[end].iterations);
      ++end;
    }
    if (!out.empty()) out += ", ";
    if (end - i > 1) out += fmt::format("{} x ", end - i);
    out += label(solves[i]);
    if (solves[i].attempted != LinearMethod::lu) {
      const std::string unit = solves[i].attempted == LinearMethod::mixed ? "step" : "iteration";
      out += lo == hi ? fmt::format(" ({} {}{})", lo, unit, lo == 1 ? "" : "s")
                      : fmt::format(" ({}-{} {}s)", lo, hi, unit);
    }
    i = end;
  }
  return out.empty() ? "no system" : out;
}

}  // namespace hydra

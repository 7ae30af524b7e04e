// linear_solve (linear_solve.hpp) on synthetic matrices: every method
// against the LU, the tolerance met, and each fallback to the LU (logged):
// mixed precision on an ill-conditioned matrix and on entries beyond single
// precision's range, GMRES at its iteration limit and when restarts stagnate,
// a singular matrix. The real boundary-integral systems are in
// tests/physics/test_linear_solvers.cpp.
#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/QR>

#include "bem/linear_solve.hpp"
#include "hydra/error.hpp"
#include "hydra/util/log.hpp"

using namespace hydra;
using cd = std::complex<double>;

namespace {

Eigen::MatrixXcd gaussian(int rows, int cols, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::MatrixXcd m(rows, cols);
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i) m(i, j) = cd(g(rng), g(rng));
  return m;
}

// Like a boundary-integral matrix of the second kind: 2 pi I plus a random
// part whose eigenvalues fill a disc of radius about 1 (condition about 1.5).
Eigen::MatrixXcd second_kind(int n, unsigned seed) {
  Eigen::MatrixXcd A = gaussian(n, n, seed) / std::sqrt(2.0 * n);
  A.diagonal().array() += 2.0 * std::numbers::pi;
  return A;
}

// U diag(sigma) V^H with random unitary U, V and singular values from 1 down
// to 1 / condition, evenly in their logarithm.
Eigen::MatrixXcd conditioned(int n, double condition, unsigned seed) {
  const Eigen::MatrixXcd U = Eigen::HouseholderQR<Eigen::MatrixXcd>(gaussian(n, n, seed)).householderQ();
  const Eigen::MatrixXcd V = Eigen::HouseholderQR<Eigen::MatrixXcd>(gaussian(n, n, seed + 1)).householderQ();
  Eigen::VectorXd sigma(n);
  for (int i = 0; i < n; ++i) sigma(i) = std::pow(condition, -static_cast<double>(i) / (n - 1));
  return U * sigma.asDiagonal() * V.adjoint();
}

Eigen::MatrixXcd lu_reference(Eigen::MatrixXcd A, Eigen::MatrixXcd B) {
  lu_solve(A, B);
  return B;
}

double column_difference(const Eigen::MatrixXcd& a, const Eigen::MatrixXcd& b) {
  double worst = 0.0;
  for (Eigen::Index j = 0; j < b.cols(); ++j)
    if (b.col(j).norm() > 0.0) worst = std::max(worst, (a.col(j) - b.col(j)).norm() / b.col(j).norm());
  return worst;
}

double worst_residual(const Eigen::MatrixXcd& A, const Eigen::MatrixXcd& X, const Eigen::MatrixXcd& B) {
  return column_difference(A * X, B);
}

// The warnings hydra::log receives while alive.
class Warnings {
 public:
  Warnings() {
    previous_ = log::set_sink([this](log::Level level, const std::string& m) {
      if (level == log::Level::warning) messages.push_back(m);
    });
  }
  ~Warnings() { log::set_sink(previous_); }
  std::vector<std::string> messages;

 private:
  log::Sink previous_;
};

LinearSolveOptions with(LinearMethod method, double tolerance = 1e-10, int max_iterations = 0) {
  LinearSolveOptions o;
  o.method = method;
  o.tolerance = tolerance;
  o.max_iterations = max_iterations;
  return o;
}

// Solves a copy and returns the solution, the statistics and the matrix afterwards.
struct Solved {
  Eigen::MatrixXcd X, matrix_after;
  LinearSolveStats stats;
};

Solved solve(const Eigen::MatrixXcd& A, const Eigen::MatrixXcd& B, const LinearSolveOptions& options,
             std::span<const Eigen::Vector3d> points = {}) {
  Solved s{B, A, {}};
  s.stats = linear_solve(s.matrix_after, s.X, options, points);
  return s;
}

std::vector<Eigen::Vector3d> random_points(int n) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i < n; ++i) p.emplace_back(u(rng), u(rng), u(rng));
  return p;
}

}  // namespace

TEST(LinearSolve, EveryMethodGivesTheLuSolution) {
  const int n = 300;
  const Eigen::MatrixXcd A = second_kind(n, 1), B = gaussian(n, 5, 2);
  const Eigen::MatrixXcd reference = lu_reference(A, B);
  const auto points = random_points(n);
  for (LinearMethod m : {LinearMethod::mixed, LinearMethod::gmres}) {
    for (Preconditioner p : {Preconditioner::diagonal, Preconditioner::block_jacobi}) {
      LinearSolveOptions o = with(m);
      o.preconditioner = p;
      o.block_size = 16;
      const Solved s = solve(A, B, o, points);
      // kappa about 1.5: the error is about the relative residual, at most 1e-10.
      EXPECT_LT(column_difference(s.X, reference), 1e-9) << linear_method_name(m);
      EXPECT_LE(worst_residual(A, s.X, B), 1e-10);
      EXPECT_EQ(s.stats.attempted, m);
      EXPECT_EQ(s.stats.method, m);
      EXPECT_FALSE(s.stats.fallback);
      EXPECT_GT(s.stats.iterations, 0);
      EXPECT_LE(s.stats.residual, 1e-10);
      EXPECT_EQ(s.matrix_after, A) << "mixed and gmres leave the matrix intact";
      if (m == LinearMethod::mixed) break;  // no preconditioner
    }
  }
  const Solved lu = solve(A, B, with(LinearMethod::lu));
  EXPECT_EQ(lu.X, reference);
  EXPECT_EQ(lu.stats.method, LinearMethod::lu);
  EXPECT_EQ(lu.stats.iterations, 0);
  const Solved automatic = solve(A, B, with(LinearMethod::automatic));
  EXPECT_EQ(automatic.stats.attempted, automatic_method(n, 5));
  EXPECT_LT(column_difference(automatic.X, reference), 1e-9);
}

// The stopping rule is each column's true relative residual.
TEST(LinearSolve, ToleranceIsEachColumnsRelativeResidual) {
  const int n = 200;
  const Eigen::MatrixXcd A = second_kind(n, 3);
  Eigen::MatrixXcd B = gaussian(n, 3, 4);
  B.col(1) *= 1e-8;  // columns of very different sizes are each solved to the tolerance
  for (double tolerance : {1e-4, 1e-8, 1e-12})
    for (LinearMethod m : {LinearMethod::mixed, LinearMethod::gmres}) {
      const Solved s = solve(A, B, with(m, tolerance));
      for (int j = 0; j < 3; ++j)
        EXPECT_LE((A * s.X.col(j) - B.col(j)).norm(), tolerance * B.col(j).norm()) << linear_method_name(m);
      EXPECT_FALSE(s.stats.fallback);
    }
  // A looser tolerance is fewer GMRES iterations.
  EXPECT_LT(solve(A, B, with(LinearMethod::gmres, 1e-4)).stats.iterations,
            solve(A, B, with(LinearMethod::gmres, 1e-12)).stats.iterations);
}

// Many right-hand sides shorten the restart (the bases within half the
// matrix): GMRES restarts and still converges.
TEST(LinearSolve, GmresRestartsWithManyColumns) {
  const int n = 100;
  const Eigen::MatrixXcd A = second_kind(n, 17), B = gaussian(n, 20, 18);
  const Solved s = solve(A, B, with(LinearMethod::gmres));
  EXPECT_FALSE(s.stats.fallback);
  EXPECT_GT(s.stats.iterations, 10) << "more than one cycle of 10";
  EXPECT_LE(worst_residual(A, s.X, B), 1e-10);
}

// A zero right-hand side (a symmetry class a mode does not excite) has the
// zero solution, exactly.
TEST(LinearSolve, ZeroColumnsStayZero) {
  const int n = 100;
  const Eigen::MatrixXcd A = second_kind(n, 5);
  Eigen::MatrixXcd B = gaussian(n, 3, 6);
  B.col(1).setZero();
  for (LinearMethod m : {LinearMethod::lu, LinearMethod::mixed, LinearMethod::gmres}) {
    const Solved s = solve(A, B, with(m));
    EXPECT_TRUE(s.X.col(1).isZero(0.0)) << linear_method_name(m);
    EXPECT_FALSE(s.stats.fallback);
  }
  const Solved none = solve(A, Eigen::MatrixXcd::Zero(n, 2), with(LinearMethod::gmres));
  EXPECT_TRUE(none.X.isZero(0.0));
  EXPECT_EQ(none.stats.iterations, 0);
}

// kappa = 1e9: kappa u_single = 60, refinement cannot converge.
TEST(LinearSolve, MixedFallsBackOnAnIllConditionedMatrix) {
  const int n = 120;
  const Eigen::MatrixXcd A = conditioned(n, 1e9, 8), B = gaussian(n, 2, 9);
  Warnings warnings;
  const Solved s = solve(A, B, with(LinearMethod::mixed));
  EXPECT_TRUE(s.stats.fallback);
  EXPECT_EQ(s.stats.attempted, LinearMethod::mixed);
  EXPECT_EQ(s.stats.method, LinearMethod::lu);
  EXPECT_EQ(s.X, lu_reference(A, B)) << "the fallback is the LU itself";
  ASSERT_EQ(warnings.messages.size(), 1u);
  EXPECT_NE(warnings.messages[0].find("mixed refinement"), std::string::npos) << warnings.messages[0];
  EXPECT_NE(warnings.messages[0].find("solved by the LU instead"), std::string::npos);
  // Moderately ill-conditioned (kappa u_single = 0.06) still converges, in more steps.
  const Solved moderate = solve(conditioned(n, 1e6, 8), B, with(LinearMethod::mixed));
  EXPECT_FALSE(moderate.stats.fallback);
  EXPECT_GT(moderate.stats.iterations, 1);
}

TEST(LinearSolve, MixedFallsBackBeyondSinglePrecisionRange) {
  const int n = 50;
  const Eigen::MatrixXcd A = second_kind(n, 10) * 1e40, B = gaussian(n, 2, 11);
  Warnings warnings;
  const Solved s = solve(A, B, with(LinearMethod::mixed));
  EXPECT_TRUE(s.stats.fallback);
  EXPECT_EQ(s.X, lu_reference(A, B));
  ASSERT_EQ(warnings.messages.size(), 1u);
  EXPECT_NE(warnings.messages[0].find("single precision's range"), std::string::npos) << warnings.messages[0];
}

TEST(LinearSolve, GmresFallsBackAtItsIterationLimit) {
  const int n = 150;
  const Eigen::MatrixXcd A = conditioned(n, 1e6, 12), B = gaussian(n, 3, 13);
  Warnings warnings;
  const Solved s = solve(A, B, with(LinearMethod::gmres, 1e-10, 5));
  EXPECT_TRUE(s.stats.fallback);
  EXPECT_EQ(s.stats.attempted, LinearMethod::gmres);
  EXPECT_EQ(s.stats.method, LinearMethod::lu);
  EXPECT_EQ(s.stats.iterations, 5);
  EXPECT_EQ(s.X, lu_reference(A, B));
  ASSERT_EQ(warnings.messages.size(), 1u);
  EXPECT_NE(warnings.messages[0].find("gmres did not converge in 5 iterations"), std::string::npos)
      << warnings.messages[0];
}

// The cyclic shift: A e_j = e_{j+1}, b = e_0, x = e_{n-1}. Every Krylov space
// shorter than n is orthogonal to b after one product, so restarted GMRES
// makes no progress at all: a cycle that hardly reduces the residual ends it.
TEST(LinearSolve, GmresFallsBackWhenRestartsStagnate) {
  const int n = 40;
  Eigen::MatrixXcd A = Eigen::MatrixXcd::Zero(n, n), B = Eigen::MatrixXcd::Zero(n, 1);
  for (int j = 0; j < n; ++j) A((j + 1) % n, j) = 1.0;
  B(0, 0) = 1.0;
  LinearSolveOptions o = with(LinearMethod::gmres, 1e-10, 1000);
  o.restart = 10;
  Warnings warnings;
  const Solved s = solve(A, B, o);
  EXPECT_TRUE(s.stats.fallback);
  EXPECT_EQ(s.stats.iterations, 10) << "one cycle, then stagnation is detected";
  EXPECT_NEAR(std::abs(s.X(n - 1, 0) - 1.0), 0.0, 1e-14);
  ASSERT_EQ(warnings.messages.size(), 1u);
  EXPECT_NE(warnings.messages[0].find("stagnated"), std::string::npos) << warnings.messages[0];
}

TEST(LinearSolve, SingularMatrixIsAnError) {
  const Eigen::MatrixXcd A = Eigen::MatrixXcd::Zero(20, 20), B = gaussian(20, 1, 14);
  for (LinearMethod m : {LinearMethod::lu, LinearMethod::mixed, LinearMethod::gmres}) {
    Warnings quiet;
    EXPECT_THROW(solve(A, B, with(m)), Error) << linear_method_name(m);
  }
}

TEST(LinearSolve, ArgumentsAreChecked) {
  Eigen::MatrixXcd A = second_kind(10, 15), B = gaussian(9, 1, 16);
  EXPECT_THROW(linear_solve(A, B), Error);
  B = gaussian(10, 1, 16);
  const auto points = random_points(9);
  LinearSolveOptions o = with(LinearMethod::gmres);
  o.preconditioner = Preconditioner::block_jacobi;
  EXPECT_THROW(linear_solve(A, B, o, points), Error);
}

TEST(LinearSolve, NamesAndDescription) {
  for (const auto& name : linear_method_names()) {
    LinearMethod m = LinearMethod::lu;
    ASSERT_TRUE(parse_linear_method(name, m));
    EXPECT_EQ(name, linear_method_name(m));
  }
  LinearMethod m = LinearMethod::gmres;
  EXPECT_FALSE(parse_linear_method("LU", m));
  EXPECT_EQ(m, LinearMethod::gmres);

  LinearSolveStats lu, gmres, fallback;
  gmres.attempted = gmres.method = LinearMethod::gmres;
  gmres.iterations = 12;
  fallback.attempted = LinearMethod::gmres;
  fallback.fallback = true;
  fallback.iterations = 200;
  EXPECT_EQ(describe({lu, lu}), "2 x lu");
  EXPECT_EQ(describe({gmres}), "gmres (12 iterations)");
  gmres.iterations = 9;
  EXPECT_EQ(describe({gmres, gmres, gmres}), "3 x gmres (9 iterations)");
  LinearSolveStats other = gmres;
  other.iterations = 14;
  EXPECT_EQ(describe({gmres, other, lu, fallback}),
            "2 x gmres (9-14 iterations), lu, gmres -> lu (fallback) (200 iterations)");
  EXPECT_EQ(describe({}), "no system");
  LinearSolveStats mixed;
  mixed.attempted = mixed.method = LinearMethod::mixed;
  mixed.iterations = 1;
  EXPECT_EQ(describe({mixed}), "mixed (1 step)");
}

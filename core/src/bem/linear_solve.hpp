#pragma once
// Dense complex linear systems A X = B with many right-hand sides: the
// boundary-integral systems of the first-order solver (solver.hpp), solved by
// one of three methods.
//
//   lu      LAPACK zgetrf + zgetrs (OpenBLAS), 8/3 N^3 real operations: the
//           reference, exact but for round-off.
//   mixed   LU of a complex<float> copy (cgetrf: half the memory, 1.5 to 1.7
//           times as fast measured), then iterative refinement in double: the
//           residual R = B - A X is formed with zgemm on the double matrix and
//           the correction solved with the single-precision factors (Higham,
//           Accuracy and Stability of Numerical Algorithms, 2nd ed., ch. 12;
//           Buttari, Dongarra, Langou et al. 2007, "Mixed precision iterative
//           refinement techniques for the solution of dense linear systems",
//           IJHPCA 21). Each step multiplies the error by about
//           kappa(A) u_single (u_single = 6e-8); it converges for kappa(A) well
//           below 1e7, and the result is as accurate as the double LU's.
//   gmres   restarted GMRES (Saad & Schultz 1986, SIAM J. Sci. Stat. Comput.
//           7) on every right-hand side at once: one Krylov basis per column,
//           but the products A V of all columns in one zgemm, so that the matrix
//           is read once per iteration. The boundary-integral systems are of
//           the second kind, (2 pi I - D) phi = -S q, whose spectrum clusters
//           around 2 pi: the iterations do not grow with the mesh (9 for the
//           hemisphere at 1010 to 4170 panels), so O(N^2) per frequency
//           instead of O(N^3). Right preconditioning
//           (the residual GMRES minimises is the true one) by block Jacobi:
//           the LU of the diagonal blocks of clusters of nearby collocation
//           points (the near-field interactions, the largest off-diagonal
//           entries), or by the diagonal when no points are given.
//   automatic  the fastest of these for the matrix size and the number of
//           right-hand sides (crossovers measured, docs/performance.md
//           "Beyond the dense LU"; automatic_method()).
//
// Every method but lu stops when each column's relative residual
// ||b - A x||_2 / ||b||_2 is at most `tolerance`; then the relative error of
// x is at most kappa(A) * tolerance (kappa: the condition number; see
// LinearSolveOptions::tolerance), while the LU's own error is about
// kappa(A) * 1e-15. If refinement stagnates or diverges, or GMRES
// does not converge within its iteration limit, the system is solved by the
// LU instead and a warning says so (hydra::log): the result always meets the
// tolerance or is the LU's.

#include <complex>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace hydra {

enum class LinearMethod { automatic, lu, mixed, gmres };

// "automatic", "lu", "mixed", "gmres" (the config's names), and back; parse
// returns false for an unknown name.
const char* linear_method_name(LinearMethod method);
bool parse_linear_method(const std::string& name, LinearMethod& method);
std::vector<std::string> linear_method_names();

// GMRES's preconditioner (LinearSolveOptions::preconditioner). Measured
// (docs/performance.md): block Jacobi takes a third fewer iterations on a
// lid system (31 against 46 at 3384 unknowns), 10-20% fewer on sharp-edged
// and multi-body hulls and at an irregular frequency, and up to 4 more on
// the smooth hemisphere (9-15 against 7-11), for 3-4% more work per
// iteration: the default, since it cuts the largest counts.
enum class Preconditioner { diagonal, block_jacobi };

struct LinearSolveOptions {
  LinearMethod method = LinearMethod::automatic;
  // Largest relative residual ||b - A x||_2 / ||b||_2 of any column (mixed,
  // gmres). The relative error is at most kappa(A) times that. kappa_1 is 2
  // to 30 for these systems (hemisphere, barge, cylinder; 1000 panels) but
  // near an irregular frequency without a lid it grows with the mesh (the
  // cylinder at omega = 4.897: 1e3 at 840 panels, 3.5e3 at 2532), so 1e-10
  // bounds the difference from the LU's solution by 3.5e-7 there and 3e-9
  // elsewhere (measured: 4e-10 and 1e-10), below the 1e-6 the tests ask;
  // each factor 10 tighter costs one or two GMRES iterations, down to the
  // floor of double round-off in the residual itself (about 1e-14).
  double tolerance = 1e-10;
  // Refinement steps (mixed) or GMRES iterations (gmres) before falling back
  // to the LU; 0: kDefaultRefinementSteps, kDefaultGmresIterations, and for
  // `automatic`'s GMRES lu_equivalent_iterations() (beyond them GMRES has
  // lost to the LU it falls back to).
  int max_iterations = 0;
  Preconditioner preconditioner = Preconditioner::block_jacobi;
  int restart = 0;     // GMRES restart length, 0: kDefaultRestart
  int block_size = 0;  // largest cluster of the block-Jacobi preconditioner, 0: kDefaultBlockSize
};

// One refinement step gains about -log10(kappa u_single) = 4 to 7 digits on
// these systems (measured: one step from the single LU's 2e-7 to 2e-14, 8e-13
// at an irregular frequency), so 10 steps only run out where refinement is
// failing anyway.
inline constexpr int kDefaultRefinementSteps = 10;
// Five restart cycles; the systems measured need 7 to 46 iterations.
inline constexpr int kDefaultGmresIterations = 300;
// Long enough for every system measured to converge in the first cycle
// (46 at most), short enough that the bases of all columns stay small
// (61 N entries per right-hand side: 10% of the matrix for 7 at N = 4096;
// shortened to keep them within half of it with more).
inline constexpr int kDefaultRestart = 60;
// Clusters of 32 to 64 collocation points: the lid system takes 31, 30, 28,
// 26, 25 iterations with blocks of 16 to 256 and 36 without; 64 is where the
// set-up (the blocks' LU, 64^2 N) is still negligible.
inline constexpr int kDefaultBlockSize = 64;

// The GMRES iterations that cost as much as one LU of a system of `size`
// unknowns with `columns` right-hand sides: 0.1 size / columns, near the
// lowest ratio measured (docs/performance.md).
int lu_equivalent_iterations(int size, int columns);

// What one linear_solve did.
struct LinearSolveStats {
  LinearMethod method = LinearMethod::lu;     // the method that gave the result (lu after a fallback)
  LinearMethod attempted = LinearMethod::lu;  // the method tried first (automatic resolved)
  bool fallback = false;                      // attempted failed: the LU solved the system
  int size = 0, columns = 0;
  int iterations = 0;           // refinement steps (mixed) or GMRES iterations (gmres), those of the attempt
  double residual = 0.0;        // largest relative residual of a column (mixed, gmres; 0 for lu)
  double factor_seconds = 0.0;  // zgetrf, cgetrf, or the preconditioner's set-up
  double seconds = 0.0;         // the whole call

  // SolveTimings::factorization's share: the LU's factorisation (its
  // triangular solves are the cheap rest), or all of an iterative solve.
  double factorization() const { return attempted == LinearMethod::lu ? factor_seconds : seconds; }
};

// The method `automatic` uses for a system of `size` unknowns and `columns`
// right-hand sides (docs/performance.md, "Beyond the dense LU"): GMRES where
// an LU costs at least 40 of its iterations (size >= 400 columns: more
// iterations than any system measured needs), else mixed precision from 800
// unknowns (1.3 to 1.7 times faster than the LU there) unless there are more
// than size / 8 right-hand sides (its single-precision solves and refinement
// would cost more than half of what the single LU saves), else the LU.
LinearMethod automatic_method(int size, int columns);

// Solves matrix * X = rhs in place: on return `rhs` holds X and `matrix` has
// been overwritten (by the LU factors; mixed and gmres leave it intact unless
// they fall back). `points` (one per row: the collocation points) give the
// clusters of the block-Jacobi preconditioner; without them GMRES uses the
// diagonal. Throws hydra::Error if the matrix is singular.
LinearSolveStats linear_solve(Eigen::MatrixXcd& matrix, Eigen::MatrixXcd& rhs, const LinearSolveOptions& options = {},
                              std::span<const Eigen::Vector3d> points = {});

// The reference path, complex LU factorisation and solve in place (LAPACK
// zgetrf + zgetrs): on return `rhs` holds the solution, `factor_seconds` the
// time of zgetrf. Throws hydra::Error if singular.
void lu_solve(Eigen::MatrixXcd& matrix, Eigen::MatrixXcd& rhs, double* factor_seconds = nullptr);

// One line for the log, e.g. "gmres (23 iterations)", "2 x lu", or
// "mixed (1 step), gmres -> lu (fallback) (40 iterations)": each system's
// method in order, consecutive alike ones counted.
std::string describe(const std::vector<LinearSolveStats>& solves);

}  // namespace hydra

#include "bem/motions.hpp"

#include <Eigen/LU>

#include "hydra/error.hpp"

namespace hydra {

Eigen::MatrixXcd solve_motions(double omega, const std::vector<BodyDynamics>& bodies, const Eigen::MatrixXd& added_mass,
                               const Eigen::MatrixXd& damping, const Eigen::MatrixXcd& excitation) {
  const int n = 6 * static_cast<int>(bodies.size());
  Eigen::MatrixXcd rao = Eigen::MatrixXcd::Zero(n, excitation.cols());
  std::vector<int> free;  // dofs of bodies that move
  for (int b = 0; b < static_cast<int>(bodies.size()); ++b)
    if (!bodies[b].fixed)
      for (int d = 0; d < 6; ++d) free.push_back(6 * b + d);
  if (free.empty() || excitation.cols() == 0) return rao;
  const int m = static_cast<int>(free.size());
  Eigen::MatrixXcd Z(m, m);
  Eigen::MatrixXcd X(m, excitation.cols());
  const std::complex<double> i_omega(0.0, omega);
  for (int r = 0; r < m; ++r) {
    X.row(r) = excitation.row(free[r]);
    for (int c = 0; c < m; ++c) {
      const int I = free[r], J = free[c];
      const bool same = I / 6 == J / 6;
      const BodyDynamics& b = bodies[I / 6];
      const double M = same ? b.mass(I % 6, J % 6) : 0.0;
      const double C = same ? b.restoring(I % 6, J % 6) + b.external_stiffness(I % 6, J % 6) : 0.0;
      const double Bx = same ? b.external_damping(I % 6, J % 6) : 0.0;
      Z(r, c) = -omega * omega * (M + added_mass(I, J)) + i_omega * (damping(I, J) + Bx) + C;
    }
  }
  const Eigen::FullPivLU<Eigen::MatrixXcd> lu(Z);
  if (!lu.isInvertible())
    throw Error("the equations of motion are singular at omega = " + std::to_string(omega) +
                " rad/s: a free body needs restoring or mass in every dof (use external_stiffness, or fixed: true)");
  const Eigen::MatrixXcd xi = lu.solve(X);
  for (int r = 0; r < m; ++r) rao.row(free[r]) = xi.row(r);
  return rao;
}

}  // namespace hydra

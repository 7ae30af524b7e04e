#pragma once
// Rigid-body motions from the 6B equations of motion (WAMIT manual Sec. 4.3):
//   [ -omega^2 (M + A) + i omega (B + B_ext) + C + C_ext ] xi = X ,
// all about each body's reference point. Fixed bodies do not move: their
// rows and columns are removed and their RAOs are zero.

#include <vector>

#include <Eigen/Core>

#include "hydra/hydrostatics/hydrostatics.hpp"

namespace hydra {

struct BodyDynamics {
  Mat6 mass = Mat6::Zero();
  Mat6 restoring = Mat6::Zero();
  Mat6 external_stiffness = Mat6::Zero();
  Mat6 external_damping = Mat6::Zero();
  bool fixed = false;
};

// RAOs (6B x headings) per unit wave amplitude for excitation X (6B x headings).
Eigen::MatrixXcd solve_motions(double omega, const std::vector<BodyDynamics>& bodies, const Eigen::MatrixXd& added_mass,
                               const Eigen::MatrixXd& damping, const Eigen::MatrixXcd& excitation);

}  // namespace hydra

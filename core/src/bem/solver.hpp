#pragma once
// The first-order boundary-element solver (potential formulation, WAMIT's
// low-order method): (2 pi I - D) phi = -S q at the panel centroids for 6
// radiation modes per body and one diffraction problem per heading, the
// Rankine parts of S and D assembled once, the wave parts per frequency;
// velocities from the source formulation solved alongside; vertical symmetry
// planes reduce each problem to one per symmetry class; a lid (SolverBody::lid)
// removes the irregular frequencies by the extended equations. The
// derivations, references and measurements: docs/theory/solver.md.

#include <memory>
#include <vector>

#include "bem/first_order_internal.hpp"
#include "bem/linear_solve.hpp"
#include "hydra/bem/first_order.hpp"
#include "hydra/greens/green_function.hpp"

namespace hydra {

struct SolverBody {
  std::string name;
  Mesh mesh;               // full body, normals into the fluid
  Vec3 reference_point = Vec3::Zero();
  bool fixed = false;
  // Interior free-surface lid (panels on z = 0 inside the waterline,
  // lid.hpp) for irregular-frequency removal; empty: none.
  Mesh lid;
  // The mirror images of the mesh's and the lid's panels, when known
  // (run/prepare.hpp matches them once, with its checks): used where their
  // planes are those the solver reduces by, matched here otherwise.
  SymmetryImages images = {}, lid_images = {};
};

struct SolverOptions {
  bool velocities = false;  // also solve the source formulation (fluid velocities, field points)
  // Use the symmetry planes every body's mesh has (Mesh::symmetry()); planes
  // not shared by all bodies are not used. false: always the full problem.
  bool symmetry = true;
  // How every linear system is solved (LU, mixed precision, GMRES;
  // linear_solve.hpp); the statistics land in SolveTimings::linear_solves.
  LinearSolveOptions linear{};
};

// The symmetry planes shared by all bodies (those a solver with
// SolverOptions::symmetry uses).
Symmetry common_symmetry(const std::vector<SolverBody>& bodies);

struct SymmetryPlan;  // solver.cpp: fundamental panels, their images, Rankine blocks

class FirstOrderSolver {
 public:
  FirstOrderSolver(const std::vector<SolverBody>& bodies, const Environment& environment,
                   std::shared_ptr<GreenFunction> green, SolverOptions options = {});

  // Solves radiation and diffraction at omega (0 and infinity: radiation only).
  FirstOrderSolution solve(double omega, const std::vector<double>& headings_rad) const;

  const BemGeometry& geometry() const { return *geometry_; }
  double rankine_assembly_seconds() const { return rankine_seconds_; }
  // The planes this solver reduces the problems by (none: the full problem).
  Symmetry symmetry() const;

 private:
  void assemble_rankine();
  void assemble_rankine_symmetric();
  void assemble_rankine_lid();
  FirstOrderSolution solve_with_lid(double omega, const std::vector<double>& headings) const;
  FirstOrderSolution factor_and_solve(Eigen::MatrixXcd& lhs, Eigen::MatrixXcd& single, Eigen::MatrixXcd& source_lhs,
                                      double omega, const std::vector<double>& headings, SolveTimings timings) const;
  const Vec3& collocation(int i) const;  // centroid of hull panel i, or of lid panel i - hull panels
  FirstOrderSolution solve_symmetric(double omega, const std::vector<double>& headings) const;
  std::shared_ptr<BemGeometry> geometry_;
  Environment environment_;
  std::shared_ptr<GreenFunction> green_;
  SolverOptions options_;
  Eigen::MatrixXd rankine_single_;  // frequency-independent parts, panels x panels
  Eigen::MatrixXd rankine_double_;
  Eigen::MatrixXd rankine_normal_gradient_;  // n_i . grad S, for the source formulation
  double rankine_seconds_ = 0.0;
  std::vector<Panel> lid_panels_;  // all bodies' lids, after the hull panels in the Green function's list
  std::shared_ptr<SymmetryPlan> symmetry_;  // null: the full problem
};

}  // namespace hydra

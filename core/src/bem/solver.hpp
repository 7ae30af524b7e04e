#pragma once
// The first-order boundary-element solver (potential formulation, WAMIT's
// low-order method): (2 pi I - D) phi = -S q at the panel centroids for 6
// radiation modes per body and one diffraction problem per heading, the
// Rankine parts of S and D assembled once, the wave parts per frequency;
// velocities from the source formulation solved alongside; vertical symmetry
// planes reduce each problem to one per symmetry class; a lid (SolverBody::lid)
// removes the irregular frequencies by the extended equations. The Green
// function fills blocks the solver asks for (GreenKernel); reflections and
// the pair shortcut are the solver's (influence_pairs.hpp). The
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
  Mesh mesh;  // full body, normals into the fluid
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

struct SymmetryPlan;   // solver.cpp: fundamental panels, their images, Rankine blocks
struct ClassMatrices;  // solver.cpp: one system's matrices per symmetry class
struct WaveTile;       // solver.cpp: a block of wave parts the kernel fills
struct TileRange;      // solver.cpp: a pair of tiles of the class matrices

// `green` bound to `panels` (GreenFunction::bind), the kernel keeping the
// plugin object, and so its library, alive as long as itself.
std::shared_ptr<const GreenKernel> bind_kernel(std::shared_ptr<const GreenFunction> green,
                                               const std::vector<Panel>& panels, const Environment& environment);

// One assembly and solve path: without symmetry planes the problem is the
// trivial group's, one class (SymmetryPlan); a lid adds its panels'
// fundamentals after the hulls' in the same systems.
class FirstOrderSolver {
 public:
  FirstOrderSolver(const std::vector<SolverBody>& bodies, const Environment& environment,
                   std::shared_ptr<const GreenFunction> green, SolverOptions options = {});

  // Solves radiation and diffraction at omega (0 and infinity: radiation only).
  FirstOrderSolution solve(double omega, const std::vector<double>& headings_rad) const;

  const BemGeometry& geometry() const { return *geometry_; }
  double rankine_assembly_seconds() const { return rankine_seconds_; }
  // The planes this solver reduces the problems by (none: the full problem).
  Symmetry symmetry() const;
  // The Green function bound to the hull panels, then the lids'.
  const std::shared_ptr<const GreenKernel>& kernel() const { return kernel_; }

 private:
  const Vec3& collocation(int k) const;  // centroid of panel k of the bound list (hull, then lid panels)
  const Vec3& normal(int k) const;
  std::vector<std::vector<Vec3>> reflected_collocation() const;
  void assemble_rankine();
  void rankine_columns(int a, int j0, int j1, const std::vector<Vec3>& points);
  ClassMatrices assemble(double omega, int F) const;
  void wave_tiles(int a, const TileRange& tiles, const std::vector<Vec3>& points, const WaveFrequency& frequency,
                  WaveTile& lower, WaveTile& upper) const;
  FirstOrderSolution solve_classes(double omega, const std::vector<double>& headings, ClassMatrices& M,
                                   SolveTimings timings) const;
  std::shared_ptr<BemGeometry> geometry_;
  Environment environment_;
  std::shared_ptr<const GreenFunction> green_;  // validates each frequency
  SolverOptions options_;
  std::vector<Panel> bound_;  // hull panels, then all bodies' lid panels: the kernel's list
  std::shared_ptr<const std::vector<Panel>> bound_shared_;  // the same, for the solutions (Kochin functions)
  std::shared_ptr<const GreenKernel> kernel_;
  double rankine_seconds_ = 0.0;
  std::shared_ptr<SymmetryPlan> plan_;  // the trivial group's without symmetry planes
};

}  // namespace hydra

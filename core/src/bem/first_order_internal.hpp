#pragma once
// The solver's side of FirstOrderSolution (hydra/bem/first_order.hpp): what
// it leaves in a solution beside the physics, kept out of the SDK so that
// drift methods and writers never compile against it (a change here changes
// no plugin's ABI).

#include <array>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "bem/linear_solve.hpp"
#include "hydra/bem/first_order.hpp"
#include "hydra/greens/green_function.hpp"

namespace hydra {

// The panels as orbits of the vertical symmetry planes a solver reduced its
// problems by (solver.hpp): lets panel_flow() evaluate the influences at the
// fundamental hull panels' centroids only, 1/|G| of them.
struct PanelOrbits {
  std::vector<int> reflections;                 // masks (mesh.hpp) of the group, identity first
  std::array<std::vector<int>, 4> hull_images;  // hull_images[g][f]: the hull panel reflection g makes of fundamental f
  std::array<std::vector<int>, 4> image_of;     // image_of[g][k]: the panel (hulls', then lids') g makes of panel k
};

struct SolveTimings {
  double assembly = 0.0;       // s, influence matrices at this frequency
  double factorization = 0.0;  // s, LU factorisations, or the whole mixed-precision or GMRES solves
  double solve = 0.0;          // s, triangular solves and post-processing
  // Each linear system's method, iterations and times, in the order solved
  // (potential system, then the source system; per symmetry class).
  std::vector<LinearSolveStats> linear_solves;
};

struct FirstOrderSolution::SolverState {
  // Source strengths of the source formulation ((hull + lid panels) x
  // problems; empty without velocities), the Green function bound to the
  // same panels in that order, and the orbits when the solver used symmetry
  // planes (null: none).
  Eigen::MatrixXcd sources;
  std::shared_ptr<const GreenKernel> green;
  std::shared_ptr<const PanelOrbits> orbits;
  SolveTimings timings;
  // The panels of `sources`' rows (hull, then lid: the Green function's
  // list), for the Kochin function of the sources (kochin()); null without.
  std::shared_ptr<const std::vector<Panel>> source_panels;
};

// Core's access to a solution's solver state. Each setter gives the solution
// a state of its own: copies made before keep theirs.
struct FirstOrderAccess {
  static const SolveTimings& timings(const FirstOrderSolution& s) { return s.solver_->timings; }
  static void set_state(FirstOrderSolution& s, FirstOrderSolution::SolverState state);
  // Drops the kept field_flow() results: flows of other sources do not apply.
  static void set_sources(FirstOrderSolution& s, Eigen::MatrixXcd sources, std::shared_ptr<const GreenKernel> green,
                          std::shared_ptr<const PanelOrbits> orbits = nullptr);
};

}  // namespace hydra

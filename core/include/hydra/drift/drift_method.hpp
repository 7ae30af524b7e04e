#pragma once
// Interface of mean wave drift plugins. A method reads the first-order
// solution only through core's post-processing API (bem/first_order.hpp:
// panel potential, pressure and velocity, waterline values, field-point
// flow, Kochin functions) plus the motions, and returns mean forces and
// moments per unit wave amplitude squared, about each body's reference point.
//
// Conventions (docs/conventions.md): e^{i omega t}; the total first-order
// potential for heading h is
//   Phi = phi_I + phi_D + sum_j (i omega xi_j) phi_j ,
// with phi_j the radiation potential per unit velocity of mode j and xi the
// RAO (per unit amplitude). Time averages of products of complex amplitudes
// a, b are (1/2) Re{a conj(b)}.

#include <string>
#include <vector>

#include <Eigen/Core>
#include <boost/config.hpp>

#include "hydra/bem/first_order.hpp"
#include "hydra/hydrostatics/hydrostatics.hpp"
#include "hydra/plugin/plugin.hpp"

namespace hydra {

// Linear external forces on one body (moorings, power take-off: the config's
// external_stiffness and external_damping), about its reference point: the
// first-order external force and moment are F_ext = -(stiffness + i omega damping) xi_6.
struct ExternalForces {
  Mat6 stiffness = Mat6::Zero();
  Mat6 damping = Mat6::Zero();
};

// Everything a drift method may use at one frequency.
struct DriftInput {
  const FirstOrderSolution& solution;             // solved with velocities
  const Eigen::MatrixXcd& rao;                    // 6B x headings; zero rows for fixed bodies
  const std::vector<MassProperties>& mass;        // per body (zero mass for a fixed body without one)
  const std::vector<Hydrostatics>& hydrostatics;  // per body, about its reference point
  std::vector<ExternalForces> external = {};      // per body; empty (or shorter): none
};

// One mean drift value: body, degree of freedom (0..5: surge..yaw) and a term
// name ("total" for the sum; near-field methods add their breakdown).
struct DriftValue {
  int body = 0;
  int dof = 0;
  std::string term = "total";
  double value = 0.0;  // N/m^2 (forces) or N m/m^2 (moments), per unit amplitude squared
};

class BOOST_SYMBOL_VISIBLE DriftMethod : public Plugin {
 public:
  using Spec = DriftMethodSpec;
  static constexpr PluginRole kRole = PluginRole::drift_method;
  ~DriftMethod() override;

  // Whether the method needs fluid velocities (the source formulation) from
  // the solver; most do.
  virtual bool needs_velocities() const { return true; }

  // Mean drift for heading index `heading` of the input's solution. A method
  // returns only the dofs it computes (e.g. far field: surge, sway, yaw),
  // each with term "total", plus any breakdown terms. Called concurrently
  // from several threads, each with its own solution, when frequencies are
  // solved in parallel (docs/config.md `parallel`): must be thread-safe.
  virtual std::vector<DriftValue> compute(const DriftInput& input, int heading) const = 0;
};

}  // namespace hydra

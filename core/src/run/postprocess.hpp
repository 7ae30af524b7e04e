#pragma once
// What a run keeps of one solved frequency: added mass, damping, forces and
// RAOs of the first-order solution, and with them the Kochin function, the
// panel pressures and each drift method's values (FrequencyRecord).

#include <string>
#include <vector>

#include "bem/motions.hpp"
#include "hydra/bem/first_order.hpp"
#include "run/checkpoint.hpp"
#include "run/prepare.hpp"

namespace hydra {

// The bodies as the equations of motion (motions.hpp) and the drift methods
// (DriftInput) take them, one vector each, made once from the PreparedRun's
// bodies.
struct BodyTables {
  explicit BodyTables(const std::vector<PreparedBody>& bodies);
  std::vector<BodyDynamics> dynamics;
  std::vector<ExternalForces> external;
  std::vector<MassProperties> masses;
  std::vector<Hydrostatics> hydrostatics;
};

// What post-processing takes of the run, read-only (frequencies of one Green
// function may be post-processed at once).
struct Postprocessing {
  const std::string& green;
  const std::vector<double>& headings_deg;
  const BodyTables& bodies;
  const std::vector<Instance<DriftMethod>>& drifts;
  int kochin_directions;  // > 0: the total Kochin function at that many directions
  bool panel_pressures;   // RunResults::panel_fields wanted by a writer
};

// The record of `solution`, its timing from `timings`; Error if any value is
// not finite (a singular system, a Green function outside its range): no NaN
// reaches a file or the checkpoint.
FrequencyRecord postprocess(const FirstOrderSolution& solution, const Postprocessing& p,
                            const RunMetadata::FrequencyTiming& timing);

}  // namespace hydra

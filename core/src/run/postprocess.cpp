#include "run/postprocess.hpp"

#include <cmath>
#include <complex>
#include <numbers>

#include <fmt/format.h>

#include "hydra/error.hpp"

namespace hydra {

BodyTables::BodyTables(const std::vector<PreparedBody>& bodies) {
  for (const auto& b : bodies) {
    dynamics.push_back(b.dynamics());
    external.push_back(b.external);
    masses.push_back(b.mass);
    hydrostatics.push_back(b.hydrostatics);
  }
}

namespace {

FrequencyResults frequency_results(const std::string& green, const FirstOrderSolution& solution,
                                   const std::vector<BodyDynamics>& dynamics) {
  FrequencyResults f;
  f.green = green;
  f.omega = solution.omega();
  f.added_mass = solution.added_mass();
  f.damping = solution.damping();
  f.froude_krylov = solution.froude_krylov();
  f.diffraction = solution.diffraction_force();
  f.excitation = f.froude_krylov + f.diffraction;
  f.rao = solve_motions(f.omega, dynamics, f.added_mass, f.damping, f.excitation);
  return f;
}

// The panel pressures of PanelPressures: radiation per unit motion amplitude
// (i omega times the pressure per unit velocity), diffraction with the
// incident wave added.
PanelPressures panel_pressures(const std::string& green, const FirstOrderSolution& solution) {
  const Eigen::MatrixXcd per_problem = solution.panel_pressure();
  const std::complex<double> i_omega(0.0, solution.omega());
  const std::complex<double> incident_factor(0.0, -solution.omega() * solution.environment().rho);
  PanelPressures p;
  p.green = green;
  p.omega = solution.omega();
  p.radiation = i_omega * per_problem.leftCols(solution.radiation_count());
  p.diffraction = per_problem.rightCols(static_cast<Eigen::Index>(solution.headings().size())) +
                  incident_factor * solution.incident_potential();
  return p;
}

// Kochin function of the total disturbance at `directions` equally spaced
// angles, for every heading (directions x headings).
Eigen::MatrixXcd total_kochin(const FirstOrderSolution& solution, const Eigen::MatrixXcd& rao, int directions) {
  std::vector<double> thetas;
  for (int d = 0; d < directions; ++d) thetas.push_back(2.0 * std::numbers::pi * d / directions);
  Eigen::MatrixXcd per_problem(directions, solution.problem_count());
  for (int p = 0; p < solution.problem_count(); ++p) per_problem.col(p) = solution.kochin(p, thetas);
  Eigen::MatrixXcd H(directions, rao.cols());
  for (Eigen::Index h = 0; h < rao.cols(); ++h)
    H.col(h) = per_problem * solution.total_weights(rao, static_cast<int>(h));
  return H;
}

// A frequency whose results are not finite failed: a system singular or so
// ill-conditioned that the LU did not notice, or a Green function outside its
// range. Refused here, so that no NaN reaches a file or the checkpoint.
void check_finite(const FrequencyRecord& r) {
  const FrequencyResults& f = r.frequency;
  const std::pair<const char*, bool> finite[] = {
      {"added mass", f.added_mass.allFinite()},
      {"damping", f.damping.allFinite()},
      {"Froude-Krylov force", f.froude_krylov.allFinite()},
      {"diffraction force", f.diffraction.allFinite()},
      {"motions (RAO)", f.rao.allFinite()},
      {"Kochin function", f.kochin.allFinite()},
      {"panel pressures",
       !r.pressures || (r.pressures->radiation.allFinite() && r.pressures->diffraction.allFinite())}};
  for (const auto& [quantity, ok] : finite)
    if (!ok)
      throw Error(
          fmt::format("the {} is not finite (NaN or infinity): a singular system or a Green function "
                      "outside its range; check the mesh, or leave this frequency out",
                      quantity));
  for (const DriftResult& d : r.drift)
    if (!std::isfinite(d.value))
      throw Error(
          fmt::format("{}: the mean drift ({} of body {}, heading {} deg) is not finite (NaN or infinity); "
                      "leave this frequency or the method out",
                      d.method, d.term, d.body, d.heading_deg));
}

// A drift method that refuses its input (InputError: its control surface
// inside the body) knows its parameters, not where the config gave them.
std::vector<DriftValue> drift_values(const Instance<DriftMethod>& drift, const DriftInput& input, int heading) {
  try {
    return drift.object->compute(input, heading);
  } catch (const InputError& e) {
    if (!e.where().empty() || drift.where.empty()) throw;
    throw InputError(drift.where, e.what());
  }
}

}  // namespace

FrequencyRecord postprocess(const FirstOrderSolution& solution, const Postprocessing& p,
                            const RunMetadata::FrequencyTiming& timing) {
  const double omega = solution.omega();
  FrequencyRecord r{frequency_results(p.green, solution, p.bodies.dynamics), {}, timing, std::nullopt};
  if (!solution.limiting_frequency()) {
    if (p.panel_pressures) r.pressures = panel_pressures(p.green, solution);
    if (p.kochin_directions > 0) r.frequency.kochin = total_kochin(solution, r.frequency.rao, p.kochin_directions);
    DriftInput input{solution, r.frequency.rao, p.bodies.masses, p.bodies.hydrostatics};
    input.external = p.bodies.external;
    for (const auto& drift : p.drifts)
      for (int h = 0; h < static_cast<int>(p.headings_deg.size()); ++h)
        for (const DriftValue& v : drift_values(drift, input, h))
          r.drift.push_back(DriftResult{p.green, drift.name, omega, p.headings_deg[h], v.body, v.dof, v.term, v.value});
  }
  check_finite(r);
  return r;
}

}  // namespace hydra

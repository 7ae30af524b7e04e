// Mean drift by three independent methods from one first-order solution:
// near field (pressure integration), far field (momentum, Kochin functions)
// and middle field (control surface). They share nothing but the solution,
// so their agreement is the check (issue 4, sec. 5). Tolerances: 3% where
// the issue sets them for axisymmetric bodies, 5% for the Wigley hull.
#include <cstdio>

#include "bem/motions.hpp"
#include "first_order_support.hpp"
#include "hydra/drift/drift_method.hpp"
#include "hydra/hydrostatics/hydrostatics.hpp"

using namespace hydra;
using namespace hydra::test;

namespace {

std::shared_ptr<DriftMethod> method(const std::string& name) {
  auto& r = shipped_plugins();
  const auto& p = r.get(name, PluginKind::drift);
  return r.create_as<DriftMethod>(p, ParamSet::defaults(p.descriptor.params));
}

struct Case {
  Mesh mesh;
  bool fixed;
  MassProperties mass;
  Symmetry planes{true, true};  // the mesh's mirror planes, used by the solver
};

// drift[method][dof] for one frequency and heading.
using Drift = std::map<std::string, std::array<double, 6>>;

std::vector<Drift> solve_drift(const Case& c, const std::vector<double>& omegas, double heading_deg) {
  const double rho = 1000.0, g = 9.81;
  const Vec3 ref = c.fixed ? Vec3::Zero() : c.mass.cog;
  SolverOptions options;
  options.velocities = true;
  // Solved by the mesh's planes (solver.hpp): the full-mesh solve gives the
  // same A, B, X, RAOs and drift to round-off (measured with both planes on
  // the cylinder, hemispheres and half-ellipsoid: 1e-15 .. 4e-10 of each
  // one's largest, far_field once 1.5e-8, the floating hemisphere at ka = 0.3).
  Mesh mesh = c.mesh;
  mesh.set_symmetry(c.planes);
  const FirstOrderSolver solver({SolverBody{"body", mesh, ref, c.fixed, {}}}, water(), deep_water(), options);
  const Hydrostatics hs = compute_hydrostatics(c.mesh, c.mass, rho, g, ref);
  const std::vector<MassProperties> masses = {c.mass};
  const std::vector<Hydrostatics> statics = {hs};
  std::vector<Drift> out;
  for (double omega : omegas) {
    const auto sol = solver.solve(omega, {heading_deg * std::numbers::pi / 180.0});
    const Eigen::MatrixXcd rao =
        solve_motions(omega, {BodyDynamics{hs.mass_matrix, hs.restoring, Mat6::Zero(), Mat6::Zero(), c.fixed}},
                      sol.added_mass(), sol.damping(), sol.excitation());
    const DriftInput input{sol, rao, masses, statics};
    Drift d;
    for (const char* name : {"near_field", "far_field", "middle_field"}) {
      d[name].fill(NAN);
      for (const auto& v : method(name)->compute(input, 0))
        if (v.term == "total") d[name][v.dof] = v.value;
    }
    out.push_back(d);
  }
  return out;
}

// Largest relative difference of dof between two methods over the sweep,
// relative to the largest magnitude over the sweep (as drift_comparison.csv).
double max_difference(const std::vector<Drift>& sweep, const std::string& a, const std::string& b, int dof) {
  double diff = 0, peak = 0;
  for (const auto& d : sweep) {
    diff = std::max(diff, std::abs(d.at(a)[dof] - d.at(b)[dof]));
    peak = std::max({peak, std::abs(d.at(a)[dof]), std::abs(d.at(b)[dof])});
  }
  return diff / peak;
}

std::vector<double> omegas_for_ka(const std::vector<double>& kas, double a) {
  std::vector<double> w;
  for (double ka : kas) w.push_back(std::sqrt(ka * 9.81 / a));
  return w;
}

void print(const char* title, const std::vector<Drift>& sweep, const std::vector<double>& omegas, int dof) {
  std::printf("%s, dof %d: omega near far middle [N/m^2]\n", title, dof);
  for (std::size_t i = 0; i < sweep.size(); ++i)
    std::printf("  %.3f %10.4f %10.4f %10.4f\n", omegas[i], sweep[i].at("near_field")[dof],
                sweep[i].at("far_field")[dof], sweep[i].at("middle_field")[dof]);
}

}  // namespace

TEST(Drift, FixedCylinderThreeMethodsAgree) {
  const Case c{generate_mesh("cylinder", {{"radius", 1.0}, {"draft", 1.0}, {"panels", 3000LL}}), true,
               MassProperties{}};
  const auto omegas = omegas_for_ka({0.2, 0.6, 1.2, 2.0}, 1.0);
  const auto sweep = solve_drift(c, omegas, 0.0);
  print("fixed cylinder a = T = 1", sweep, omegas, 0);
  EXPECT_LT(max_difference(sweep, "near_field", "far_field", 0), 0.03);
  EXPECT_LT(max_difference(sweep, "middle_field", "far_field", 0), 0.03);
}

TEST(Drift, FixedHemisphereThreeMethodsAgree) {
  const Case c{generate_mesh("hemisphere", {{"radius", 1.0}, {"panels", 1500LL}}), true, MassProperties{}};
  const auto omegas = omegas_for_ka({0.2, 0.6, 1.2, 2.0}, 1.0);
  const auto sweep = solve_drift(c, omegas, 0.0);
  print("fixed hemisphere", sweep, omegas, 0);
  EXPECT_LT(max_difference(sweep, "near_field", "far_field", 0), 0.03);
  EXPECT_LT(max_difference(sweep, "middle_field", "far_field", 0), 0.03);
}

// Freely floating (the example's mass properties): near vs far within 3%, and
// the two momentum methods, which share no code (Kochin functions on the body
// vs field-point flow on a control surface), within 3% too.
TEST(Drift, FloatingHemisphereMethodsAgree) {
  MassProperties m;
  m.mass = 2094.395;
  m.cog = Vec3(0, 0, -0.375);
  m.inertia = m.mass * Vec3(0.5093 * 0.5093, 0.5093 * 0.5093, 0.6325 * 0.6325).asDiagonal();
  const Case c{generate_mesh("hemisphere", {{"radius", 1.0}, {"panels", 1500LL}}), false, m};
  const auto omegas = omegas_for_ka({0.3, 0.7, 1.0, 1.5, 2.0}, 1.0);
  const auto sweep = solve_drift(c, omegas, 0.0);
  print("floating hemisphere", sweep, omegas, 0);
  EXPECT_LT(max_difference(sweep, "near_field", "far_field", 0), 0.03);
  EXPECT_LT(max_difference(sweep, "middle_field", "far_field", 0), 0.03);
}

// A smooth slender hull of the Wigley hull's proportions (half-ellipsoid,
// L/B = 10, B/T = 1.6) in bow-quartering seas (150 deg), fixed and freely
// floating (rolling, pitching and yawing): near vs far and far vs middle for
// Fx, Fy and Mz within 5% of each dof's peak over the sweep. Measured on 2900
// panels: near vs far <= 4.2% (Mz, floating; 2.6% Fy fixed), middle vs far
// <= 4.6% (Mz, fixed); near vs far about halves from 720 to 2880 panels: the
// sharp-edge trouble of the Wigley hull below is absent. ~40 s.
TEST(Drift, SmoothSlenderHullObliqueSeas) {
  const double L = 2.5, B = 0.25, T = 0.15625, rho = 1000.0;
  const Mesh mesh = generate_mesh("ellipsoid", {{"length", L}, {"beam", B}, {"draft", T}, {"panels", 2900LL}});
  const Hydrostatics h0 = compute_hydrostatics(mesh, MassProperties{}, rho, 9.81, Vec3::Zero());
  MassProperties m;
  m.mass = rho * h0.volume;
  m.cog = Vec3(h0.cob.x(), 0.0, h0.cob.z() + 0.01);  // GM > 0
  m.inertia = m.mass * Vec3(std::pow(0.35 * B, 2), std::pow(0.25 * L, 2), std::pow(0.25 * L, 2)).asDiagonal();
  const std::vector<double> omegas = {std::sqrt(2 * std::numbers::pi * 9.81 / (0.6 * L)),
                                      std::sqrt(2 * std::numbers::pi * 9.81 / (1.0 * L))};
  for (bool fixed : {true, false}) {
    const auto sweep = solve_drift(Case{mesh, fixed, m}, omegas, 150.0);
    for (int dof : {0, 1, 5}) {
      print(fixed ? "fixed half-ellipsoid 150 deg" : "floating half-ellipsoid 150 deg", sweep, omegas, dof);
      EXPECT_LT(max_difference(sweep, "near_field", "far_field", dof), 0.05) << "fixed " << fixed << " dof " << dof;
      EXPECT_LT(max_difference(sweep, "middle_field", "far_field", dof), 0.05) << "fixed " << fixed << " dof " << dof;
    }
  }
}

// Wigley hull (L/B = 10, B/T = 1.6), freely floating, head (180 deg) and bow-quartering
// (150 deg) seas: Fx near vs far within 5% in head seas; Fx, Fy and Mz far vs
// middle within 5% in both. Not asserted: near_field in oblique seas, where
// its Fx is 12% off and its Mz far off: the flow crossing the sharp stems
// (entrance angle 23 deg) makes the velocity-squared integrand nearly
// non-integrable there (near_field.cpp, "sharp edges"); the smooth hull above
// and a fixed barge's Fx, Fy show the same split between edge and no edge.
TEST(Drift, WigleyHullHeadAndObliqueSeas) {
  const double L = 2.5, B = 0.25, T = 0.15625, rho = 1000.0;
  const Mesh mesh = generate_mesh("wigley", {{"length", L}, {"beam", B}, {"draft", T}, {"panels", 1500LL}});
  const Hydrostatics h0 = compute_hydrostatics(mesh, MassProperties{}, rho, 9.81, Vec3::Zero());
  MassProperties m;
  m.mass = rho * h0.volume;
  m.cog = Vec3(h0.cob.x(), 0.0, h0.cob.z() + 0.02);  // CoG above CoB, stable in roll (GM > 0)
  m.inertia = m.mass * Vec3(std::pow(0.35 * B, 2), std::pow(0.25 * L, 2), std::pow(0.25 * L, 2)).asDiagonal();
  const Case c{mesh, false, m, Symmetry{}};  // the generator's panels are not mirrored about x = 0
  // lambda / L from 0.5 to 1.5: where drift is significant.
  const std::vector<double> omegas = {std::sqrt(2 * std::numbers::pi * 9.81 / (0.6 * L)),
                                      std::sqrt(2 * std::numbers::pi * 9.81 / (1.0 * L)),
                                      std::sqrt(2 * std::numbers::pi * 9.81 / (1.4 * L))};
  for (double heading : {180.0, 150.0}) {
    const auto sweep = solve_drift(c, omegas, heading);
    print(heading == 180.0 ? "Wigley 180 deg" : "Wigley 150 deg", sweep, omegas, 0);
    if (heading == 180.0) {
      EXPECT_LT(max_difference(sweep, "near_field", "far_field", 0), 0.05);
    }
    EXPECT_LT(max_difference(sweep, "middle_field", "far_field", 0), 0.05) << heading;
    if (heading == 150.0) {
      print("Wigley 150 deg", sweep, omegas, 1);
      print("Wigley 150 deg", sweep, omegas, 5);
      EXPECT_LT(max_difference(sweep, "middle_field", "far_field", 1), 0.05);
      EXPECT_LT(max_difference(sweep, "middle_field", "far_field", 5), 0.05);
    }
  }
}

// Irregular frequencies of the truncated cylinder (a = 1, T = 1, deep
// water) and their removal by the interior free-surface lid (solver.hpp,
// the extended boundary-integral equation). The first irregular frequency is
// the lowest eigenvalue of the interior Dirichlet problem,
//   K = (j01 / a) coth(j01 T / a),  omega = sqrt(g K) = 4.897 rad/s,
// where without the lid A33, B33 and X3 spike on a coarse mesh.
#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "bem/lid.hpp"
#include "bem/motions.hpp"
#include "first_order_support.hpp"
#include "hydra/drift/drift_method.hpp"
#include "hydra/hydrostatics/hydrostatics.hpp"
#include "hydra/testing/errors.hpp"
#include "run/pipeline.hpp"

using namespace hydra;
using namespace hydra::test;
using hydra::testing::expect_input_error;
namespace fs = std::filesystem;

namespace {

constexpr double kJ01 = 2.404825557695773;

double irregular_omega() { return std::sqrt(9.81 * kJ01 / std::tanh(kJ01)); }

struct Heave {
  double a, b, x;  // A33 / (rho V), B33 / (rho V omega), |X3| / (rho g pi a^2)
};

Mesh cylinder(long long panels) {
  return generate_mesh("cylinder", {{"radius", 1.0}, {"draft", 1.0}, {"panels", panels}});
}

std::vector<Heave> heave(long long panels, bool lid, const std::vector<double>& omegas) {
  SolverBody b = body("cylinder", cylinder(panels));
  if (lid) b.lid = make_lid(b.mesh, b.name);
  const FirstOrderSolver solver({b}, water(), deep_water());
  const double volume = std::numbers::pi, rho = 1000.0, g = 9.81;
  std::vector<Heave> out;
  for (double w : omegas) {
    const auto s = solver.solve(w, {0.0});
    out.push_back({s.added_mass()(2, 2) / (rho * volume), s.damping()(2, 2) / (rho * volume * w),
                   std::abs(s.excitation()(2, 0)) / (rho * g * std::numbers::pi)});
  }
  std::printf("panels %lld (lid %s, %d lid panels):\n", panels, lid ? "on" : "off", lid ? int(b.lid.size()) : 0);
  for (std::size_t i = 0; i < omegas.size(); ++i)
    std::printf("  omega %.4f  A33 %.5f  B33 %.5f  |X3| %.5f\n", omegas[i], out[i].a, out[i].b, out[i].x);
  return out;
}

double relative(double a, double b) { return std::abs(a - b) / std::abs(b); }

}  // namespace

TEST(Irregular, LidCoversTheWaterplane) {
  const Mesh hull = cylinder(800);
  const Mesh lid = make_lid(hull, "cylinder");
  double area = 0.0;
  for (const auto& p : lid.panels()) {
    area += p.area;
    EXPECT_NEAR(p.normal.z(), 1.0, 1e-12);
    for (int v = 0; v < p.vertex_count; ++v) EXPECT_EQ(p.vertices[v].z(), 0.0);
  }
  // The waterline polygon's area (inscribed in the circle).
  const auto waterline = hull.waterline(1e-9);
  const double m = static_cast<double>(waterline.size());
  EXPECT_NEAR(area, 0.5 * m * std::sin(2.0 * std::numbers::pi / m), 1e-10);
  EXPECT_LT(lid.size(), hull.size() / 2);
  EXPECT_NO_THROW(check_lid(lid, hull, "cylinder"));
}

// A slender waterplane (the Wigley hull's, L/B = 10, pointed ends) gets the
// column lid: cells about the hull's mean panel size sqrt(S/N), so about
// A_wp / size^2 of them (the ring lid spaced its rays' panels like the
// waterline's, 10 times finer across the beam than along). It covers the
// waterline polygon short of the chords between its column edges, which lie
// on the polygon: between the parabola y = (B/2)(1 - (2x/L)^2) and the
// chords of L/size columns, (2/3) B size^2 / L of area at most (the chord
// deficit |y''| size^3 / 12 per column and side, y'' = -4B/L^2).
TEST(Irregular, SlenderWaterplaneGetsColumnsOfTheHullsPanelSize) {
  const double L = 2.5, B = 0.25;
  const Mesh hull = generate_mesh("wigley", {{"length", L}, {"beam", B}, {"panels", 800LL}});
  const Mesh lid = make_lid(hull, "wigley");
  double hull_area = 0.0, area = 0.0;
  for (const auto& p : hull.panels()) hull_area += p.area;
  const double size = std::sqrt(hull_area / static_cast<double>(hull.size()));
  for (const auto& p : lid.panels()) {
    area += p.area;
    EXPECT_NEAR(p.normal.z(), 1.0, 1e-12);
    // Mirror images about y = 0 in pairs (the solver's symmetry classes).
    const Vec3 image(p.centroid.x(), -p.centroid.y(), 0.0);
    EXPECT_TRUE(std::any_of(lid.panels().begin(), lid.panels().end(),
                            [&](const Panel& q) { return (q.centroid - image).norm() < 1e-12; }));
  }
  double polygon = 0.0;  // the waterline polygon's area (shoelace; each segment once)
  for (const auto& s : hull.waterline(1e-9))
    polygon += 0.5 * std::abs(s.start.x() * s.end.y() - s.end.x() * s.start.y());
  EXPECT_LE(area, polygon * (1 + 1e-12));
  EXPECT_GE(area, polygon - 2.0 / 3.0 * B * size * size / L);
  const double cells = polygon / (size * size);
  EXPECT_GT(static_cast<double>(lid.size()), 0.7 * cells);
  EXPECT_LT(static_cast<double>(lid.size()), 1.5 * cells);
  EXPECT_NO_THROW(check_lid(lid, hull, "wigley"));
}

// A submerged body has no waterline, two hulls in one mesh have two loops:
// no automatic lid (an InputError asking for a lid mesh).
TEST(Irregular, NoAutomaticLidWithoutOneWaterline) {
  const Mesh sphere = generate_mesh("sphere", {{"radius", 1.0}, {"centre_z", -3.0}, {"panels", 200}});
  EXPECT_THROW(make_lid(sphere, "sphere"), InputError);
  std::vector<std::array<Vec3, 4>> quads;
  for (const Mesh& m : {cylinder(200), cylinder(200).translated(Vec3(5.0, 0.0, 0.0))})
    for (const auto& p : m.panels())
      quads.push_back({p.vertices[0], p.vertices[1], p.vertices[2], p.vertices[p.vertex_count - 1]});
  try {
    make_lid(Mesh::from_quads(quads), "pair");
    ADD_FAILURE() << "no error for two waterlines";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("several loops"), std::string::npos) << e.what();
  }
}

// Deviation at w0 from the straight line through its neighbours w0 -/+ 0.1:
// the measure of smoothness across the irregular frequency.
Heave kink(const std::vector<Heave>& v) {  // v at w0 - 0.1, w0, w0 + 0.1
  return {std::abs(v[1].a - 0.5 * (v[0].a + v[2].a)), std::abs(v[1].b - 0.5 * (v[0].b + v[2].b)),
          std::abs(v[1].x - 0.5 * (v[0].x + v[2].x))};
}

// Tolerances in the nondimensional units of Heave: A33 0.006 (1%), B33
// 0.0002 (0.13% of its peak 0.148 over omega; B33 itself is only 0.002 at
// w0), |X3| 0.0005 (2% of its value at w0, 0.05% of its static value 1).
// Measured (800 panels + 340 lid panels against 2500 + 852):
//   w0 - 0.1: A33 0.56730 / 0.56316, B33 0.00256 / 0.00247, |X3| 0.02586 / 0.02572
//   w0      : A33 0.56880 / 0.56468, B33 0.00207 / 0.00199, |X3| 0.02288 / 0.02264
//   w0 + 0.1: A33 0.57019 / 0.56609, B33 0.00168 / 0.00159, |X3| 0.02021 / 0.01989
// and without the lid at w0: A33 0.55774, B33 -0.01000 (negative damping),
// |X3| 0.08486 (3.7 times the converged value).
TEST(Irregular, CylinderSpikeRemovedByTheLid) {
  const double w0 = irregular_omega();
  EXPECT_NEAR(w0, 4.897, 1e-3);
  const std::vector<double> omegas{w0 - 0.1, w0, w0 + 0.1};
  const auto plain = heave(800, false, omegas);
  const auto lid = heave(800, true, omegas);
  const auto fine = heave(2500, true, omegas);
  // Without the lid: the spike.
  EXPECT_LT(plain[1].b, 0.0);
  EXPECT_GT(plain[1].x, 2.0 * fine[1].x);
  const Heave bent = kink(plain);
  EXPECT_GT(bent.a, 0.005);
  EXPECT_GT(bent.b, 0.005);
  EXPECT_GT(bent.x, 0.03);
  // With it: the finer mesh's values, and smooth across w0.
  for (std::size_t i = 0; i < omegas.size(); ++i) {
    EXPECT_NEAR(lid[i].a, fine[i].a, 0.006) << omegas[i];
    EXPECT_NEAR(lid[i].b, fine[i].b, 0.0002) << omegas[i];
    EXPECT_NEAR(lid[i].x, fine[i].x, 0.0005) << omegas[i];
  }
  for (const auto& v : {lid, fine}) {
    const Heave smooth = kink(v);
    EXPECT_LT(smooth.a, 0.0005);
    EXPECT_LT(smooth.b, 0.0001);
    EXPECT_LT(smooth.x, 0.0005);
  }
}

// Away from irregular frequencies the lid changes the solution by the
// discretisation error only: within 0.5% (A33 of itself, B33 of its peak
// 0.148, |X3| of its static value). Measured at omega = 3: A33 0.53084 /
// 0.52999 (0.16%), B33 0.06065 / 0.06024 (0.28% of the peak), |X3| 0.20325 /
// 0.20469 (0.14%).
TEST(Irregular, LidChangesNothingAwayFromIrregularFrequencies) {
  const std::vector<double> omegas{1.0, 2.0, 3.0};
  const auto plain = heave(800, false, omegas);
  const auto lid = heave(800, true, omegas);
  for (std::size_t i = 0; i < omegas.size(); ++i) {
    EXPECT_LT(relative(lid[i].a, plain[i].a), 0.005) << omegas[i];
    EXPECT_NEAR(lid[i].b, plain[i].b, 0.005 * 0.148) << omegas[i];
    EXPECT_NEAR(lid[i].x, plain[i].x, 0.005) << omegas[i];
  }
}

// The lid's sources mu stay in the solver, the infinite-frequency limit
// (where G vanishes on z = 0) solves the hull alone, and a symmetric body
// with a lid is solved by its symmetry classes, the lid's panels with the
// hull's: the same results as without symmetry (test_symmetry.cpp more).
TEST(Irregular, LimitsAndSymmetryWithALid) {
  SolverBody b = body("cylinder", cylinder(400));
  b.mesh.set_symmetry({true, true});
  b.lid = make_lid(b.mesh, b.name);
  const FirstOrderSolver symmetric({b}, water(), deep_water());
  EXPECT_TRUE(symmetric.symmetry().x_plane && symmetric.symmetry().y_plane);
  SolverOptions full_options;
  full_options.symmetry = false;
  const FirstOrderSolver full({b}, water(), deep_water(), full_options);
  const auto s = symmetric.solve(4.0, {0.0});
  EXPECT_EQ(s.panel_potential().rows(), static_cast<Eigen::Index>(b.mesh.size()));
  EXPECT_LT((s.added_mass() - full.solve(4.0, {0.0}).added_mass()).norm(), 1e-12 * s.added_mass().norm());
  SolverBody plain = b;
  plain.lid = Mesh{};
  const FirstOrderSolver without({plain}, water(), deep_water(), full_options);
  for (double w : {0.0, kInfiniteFrequency}) {
    const auto a = symmetric.solve(w, {}).added_mass(), c = without.solve(w, {}).added_mass();
    EXPECT_LT((a - c).norm(), 1e-12 * c.norm()) << w;
  }
}

// The first irregular frequency of the interior modes in cos theta (those
// surge excites): K = (j11 / a) coth(j11 T / a), omega = 6.134 rad/s. The
// spike is narrow (measured without the lid, rho = 1025: A11 = 392 and 672 kg
// at 6.10 and 6.16 rad/s, 518 and 522 with it), so it shows as a 5-13%
// deviation even 0.1 rad/s away; with the lid A11 is smooth across.
TEST(Irregular, SurgeSpikeRemovedByTheLid) {
  constexpr double kJ11 = 3.831705970207512;
  const double w1 = std::sqrt(9.81 * kJ11 / std::tanh(kJ11));
  const std::vector<double> omegas{w1 - 0.1, w1, w1 + 0.1};
  auto surge = [&](bool with_lid) {
    SolverBody b = body("cylinder", cylinder(800));
    if (with_lid) b.lid = make_lid(b.mesh, b.name);
    const FirstOrderSolver solver({b}, water(), deep_water());
    std::vector<double> a;
    for (double w : omegas) a.push_back(solver.solve(w, {}).added_mass()(0, 0) / (1000.0 * std::numbers::pi));
    std::printf("lid %s: A11 / (rho V) %.5f %.5f %.5f\n", with_lid ? "on" : "off", a[0], a[1], a[2]);
    return a;
  };
  const auto lid = surge(true), plain = surge(false);
  EXPECT_LT(std::abs(lid[1] - 0.5 * (lid[0] + lid[2])), 0.001);
  double worst = 0.0;
  for (std::size_t i = 0; i < omegas.size(); ++i) worst = std::max(worst, relative(plain[i], lid[i]));
  EXPECT_GT(worst, 0.05);
}

// ------------------------------------------------ velocities (source formulation)

namespace {

// What the source formulation gives at one frequency for the fixed cylinder
// in waves along +x: velocities at field points near the hull (diffraction
// and heave radiation) and the surge drift of the three methods.
struct Flow {
  Eigen::MatrixXcd velocity;             // points x (3 components x 2 problems)
  double near = 0, middle = 0, far = 0;  // Fx / (rho g a) per unit amplitude squared
};

std::vector<Vec3> field_points() {
  return {Vec3(1.3, 0.4, -0.3), Vec3(-1.5, 0.2, -0.6), Vec3(0.2, -1.4, -0.9), Vec3(0.3, 0.2, -1.4),
          Vec3(1.1, -0.5, -0.05)};
}

double surge_drift(const std::string& name, const DriftInput& input) {
  auto& r = shipped_plugins();
  const auto& p = r.get(name, PluginKind::drift);
  for (const auto& v : r.create_as<DriftMethod>(p, ParamSet::defaults(p.descriptor.params))->compute(input, 0))
    if (v.term == "total" && v.dof == 0) return v.value / (1000.0 * 9.81);
  return NAN;
}

std::vector<Flow> flows(long long panels, bool lid, const std::vector<double>& omegas) {
  SolverBody b{"cylinder", cylinder(panels), Vec3::Zero(), true, {}};
  if (lid) b.lid = make_lid(b.mesh, b.name);
  SolverOptions options;
  options.velocities = true;
  const FirstOrderSolver solver({b}, water(), deep_water(), options);
  const Hydrostatics hs = compute_hydrostatics(b.mesh, MassProperties{}, 1000.0, 9.81, Vec3::Zero());
  const std::vector<MassProperties> masses = {MassProperties{}};
  const std::vector<Hydrostatics> statics = {hs};
  std::vector<Flow> out;
  for (double w : omegas) {
    const auto s = solver.solve(w, {0.0});
    const FlowValues f = s.field_flow(field_points());
    Flow r;
    r.velocity.resize(f.potential.rows(), 6);
    for (int c = 0; c < 3; ++c) {
      r.velocity.col(c) = f.velocity[c].col(s.diffraction_problem(0));
      r.velocity.col(3 + c) = f.velocity[c].col(s.radiation_problem(0, 2));
    }
    const Eigen::MatrixXcd rao = Eigen::MatrixXcd::Zero(6, 1);  // fixed
    const DriftInput input{s, rao, masses, statics};
    r.near = surge_drift("near_field", input);
    r.middle = surge_drift("middle_field", input);
    r.far = surge_drift("far_field", input);
    out.push_back(r);
  }
  std::printf("velocities, %lld panels, lid %s: omega, |grad phi_D| at the field points, Fx near middle far\n", panels,
              lid ? "on" : "off");
  for (std::size_t i = 0; i < omegas.size(); ++i) {
    std::printf("  %.4f ", omegas[i]);
    for (Eigen::Index p = 0; p < out[i].velocity.rows(); ++p)
      std::printf(" %.5f", out[i].velocity.row(p).head(3).norm());
    std::printf(" | %.5f %.5f %.5f\n", out[i].near, out[i].middle, out[i].far);
  }
  return out;
}

// max |a - b| over the field points and components, relative to max |b|.
double velocity_difference(const Flow& a, const Flow& b) {
  return (a.velocity - b.velocity).cwiseAbs().maxCoeff() / b.velocity.cwiseAbs().maxCoeff();
}

// Deviation at w0 from the straight line through w0 -/+ 0.1, relative to max |v(w0)|.
double velocity_kink(const std::vector<Flow>& v) {
  const Eigen::MatrixXcd line = 0.5 * (v[0].velocity + v[2].velocity);
  return (v[1].velocity - line).cwiseAbs().maxCoeff() / v[1].velocity.cwiseAbs().maxCoeff();
}

double drift_kink(const std::vector<Flow>& v, double Flow::*m) { return std::abs(v[1].*m - 0.5 * (v[0].*m + v[2].*m)); }

}  // namespace

// The source formulation's velocities at the first irregular frequency
// (fixed cylinder, waves along +x): with the lid those of the finer mesh and
// smooth across w0, without it a spike. Tolerances (velocities relative to
// their largest magnitude over the field points, drift in units of rho g a):
// velocities 0.04 and drift 0.015, the 800-panel mesh's discretisation error
// (measured against 2500 + 852 panels: velocities 0.026-0.029 with the lid
// and 0.024 without it at w0 - 0.1, where the spike is not yet felt; Fx 0.63
// vs 0.636 near, 0.608 vs 0.615 middle, 0.610 vs 0.616 far); smoothness
// 0.02 (velocities) and 0.002 (drift), twice the true curvature over
// +/- 0.1 rad/s (the fine mesh's kinks 0.0104 and <= 0.00066).
// Measured without the lid at w0: velocities 0.51 off, kink 0.75; Fx near
// -0.862, middle 0.500, far 0.312 (kinks 1.47, 0.12, 0.30).
TEST(Irregular, VelocitiesSpikeRemovedByTheLid) {
  const double w0 = irregular_omega();
  const std::vector<double> omegas{w0 - 0.1, w0, w0 + 0.1};
  const auto plain = flows(800, false, omegas);
  const auto lid = flows(800, true, omegas);
  const auto fine = flows(2500, true, omegas);
  // Without the lid: the spike.
  EXPECT_GT(velocity_difference(plain[1], fine[1]), 0.3);
  EXPECT_GT(velocity_kink(plain), 0.3);
  EXPECT_GT(drift_kink(plain, &Flow::near), 0.5);
  EXPECT_GT(drift_kink(plain, &Flow::middle), 0.05);
  EXPECT_GT(drift_kink(plain, &Flow::far), 0.1);
  // With it: the finer mesh's values, smooth across w0.
  for (std::size_t i = 0; i < omegas.size(); ++i) {
    EXPECT_LT(velocity_difference(lid[i], fine[i]), 0.04) << omegas[i];
    EXPECT_NEAR(lid[i].near, fine[i].near, 0.015) << omegas[i];
    EXPECT_NEAR(lid[i].middle, fine[i].middle, 0.015) << omegas[i];
    EXPECT_NEAR(lid[i].far, fine[i].far, 0.015) << omegas[i];
  }
  for (const auto& v : {lid, fine}) {
    EXPECT_LT(velocity_kink(v), 0.02);
    for (auto m : {&Flow::near, &Flow::middle, &Flow::far}) EXPECT_LT(drift_kink(v, m), 0.002);
  }
}

// Away from irregular frequencies the lid changes velocities and drift by the
// discretisation error only: velocities within 0.04 of their largest
// magnitude (measured 0.011 at omega = 2, 0.026 at 3, as the 800-panel
// mesh's error above), Fx within 3% (measured <= 1.4%, far_field at 3, whose
// potential the lid changes too); and the difference shrinks on the finer
// mesh (at omega = 3 from 0.026 to 0.015), as a discretisation error does.
TEST(Irregular, LidLeavesVelocitiesAwayFromIrregularFrequencies) {
  const std::vector<double> omegas{2.0, 3.0};
  const auto plain = flows(800, false, omegas);
  const auto lid = flows(800, true, omegas);
  for (std::size_t i = 0; i < omegas.size(); ++i) {
    EXPECT_LT(velocity_difference(lid[i], plain[i]), 0.04) << omegas[i];
    for (auto m : {&Flow::near, &Flow::middle, &Flow::far})
      EXPECT_LT(std::abs(lid[i].*m - plain[i].*m), 0.03 * std::abs(plain[i].*m)) << omegas[i];
  }
  const auto plain_fine = flows(2500, false, {3.0});
  const auto lid_fine = flows(2500, true, {3.0});
  const double coarse = velocity_difference(lid[1], plain[1]), finer = velocity_difference(lid_fine[0], plain_fine[0]);
  std::printf("lid vs no lid at omega = 3: velocities %.4f (800 panels), %.4f (2500)\n", coarse, finer);
  EXPECT_LT(finer, 0.7 * coarse);
}

// WAMIT's low-order GDFs for IRR = 1 carry the interior lid after the hull
// (manual 10.3): panels on z = 0. The IEA-15 VolturnUS-S GDF has 2766 panels
// on the half hull; WAMIT's listing of that run counts 5076 hull panels and
// 456 free-surface panels in the full body. With `lid: true` they become
// the lid; without, solving them as hull would be silently wrong: an error.
TEST(Lid, PanelsOnTheFreeSurfaceOfAGdfAreItsLid) {
  const fs::path gdf =
      fs::path(HYDRA_REFERENCE_DATA) / "iea15_umaine_semi" / "wamit_inputs_1stOrder" / "IEA-15-240-RWT.gdf";
  if (!fs::exists(gdf)) FAIL() << gdf << " not found";
  BodyConfig config;
  config.name = "semi";
  config.mesh.file = gdf;
  config.mesh.format = "gdf";
  config.mesh.plugin = "gdf";
  expect_input_error([&] { load_body_mesh(config, shipped_plugins()); },
                     {"IEA-15-240-RWT.gdf:", "body 'semi': 228 panels lie on the free surface z = 0", "lid: true"});
  config.lid = true;
  Mesh lid;
  const Mesh hull = load_body_mesh(config, shipped_plugins(), &lid);
  EXPECT_EQ(hull.size(), 5076u);
  EXPECT_EQ(lid.size(), 456u);
  EXPECT_TRUE(hull.symmetry().y_plane);
  for (const auto& p : hull.panels()) EXPECT_LT(p.centroid.z(), 0.0);
  // The lid covers the columns' waterplanes: its area is the hull's waterplane area.
  double lid_area = 0.0;
  for (const auto& p : lid.panels()) lid_area += p.area;
  const Hydrostatics h = compute_hydrostatics(hull, {}, 1025.0, 9.80665, Vec3::Zero());
  EXPECT_NEAR(lid_area, h.waterplane_area, 1e-9 * h.waterplane_area);
}

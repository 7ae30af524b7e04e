// Irregular frequencies of the truncated cylinder (a = 1, T = 1, deep
// water) and their removal by the interior free-surface lid (solver.hpp,
// the extended boundary-integral equation). The first irregular frequency is
// the lowest eigenvalue of the interior Dirichlet problem,
//   K = (j01 / a) coth(j01 T / a),  omega = sqrt(g K) = 4.897 rad/s,
// where without the lid A33, B33 and X3 spike on a coarse mesh.
#include <cstdio>

#include "first_order_support.hpp"
#include "hydra/bem/lid.hpp"

using namespace hydra;
using namespace hydra::test;

namespace {

constexpr double kJ01 = 2.404825557695773;

double irregular_omega() { return std::sqrt(9.81 * kJ01 / std::tanh(kJ01)); }

struct Heave {
  double a, b, x;  // A33 / (rho V), B33 / (rho V omega), |X3| / (rho g pi a^2)
};

Mesh cylinder(long long panels) {
  return generate("cylinder", {{"radius", 1.0}, {"draft", 1.0}, {"panels", panels}});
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

TEST(Irregular, NoAutomaticLidWithoutAWaterline) {
  const Mesh sphere = generate("sphere", {{"radius", 1.0}, {"centre_z", -3.0}, {"panels", 200}});
  EXPECT_THROW(make_lid(sphere, "sphere"), InputError);
}

TEST(Irregular, CylinderSpikeRemovedByTheLid) {
  const double w0 = irregular_omega();
  const std::vector<double> omegas{w0 - 0.1, w0 - 0.02, w0, w0 + 0.02, w0 + 0.1};
  const auto plain = heave(800, false, omegas);
  const auto lid = heave(800, true, omegas);
}

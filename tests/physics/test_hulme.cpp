// Floating hemisphere against Hulme (1982, J. Fluid Mech. 121, 443-463):
// heave and surge added mass and damping, the reference the issue names.
// Tolerances: 1% on ~1000 panels, 0.5% on ~4000 (damping relative to its
// peak over ka, as the table's small values at large ka carry few digits).
#include <cstdio>

#include "first_order_support.hpp"

using namespace hydra;
using namespace hydra::test;

namespace {

struct Deviation {
  double heave_a = 0, heave_b = 0, surge_a = 0, surge_b = 0;
};

Deviation hulme_deviation(long long panels, const std::vector<double>& kas) {
  const auto table = hulme_table();
  if (table.empty()) return {NAN, NAN, NAN, NAN};
  const double a = 1.0, rho = 1000.0, g = 9.81, m = rho * 2.0 / 3.0 * std::numbers::pi * a * a * a;
  // Solved by the planes x = 0 and y = 0: A and B as the full-mesh solve's
  // to 7e-11 of their largest on 4096 panels (measured).
  Mesh mesh = generate_mesh("hemisphere", {{"radius", a}, {"panels", panels}});
  mesh.set_symmetry({true, true});
  const FirstOrderSolver solver({body("hemi", mesh)}, water(), deep_water());
  auto lookup = [&](const std::string& mode, double ka) -> const HulmeRow* {
    for (const auto& r : table.at(mode))
      if (std::abs(r.ka - ka) < 1e-9) return &r;
    return nullptr;
  };
  auto peak = [&](const std::string& mode) {
    double p = 0;
    for (const auto& r : table.at(mode))
      if (r.ka >= 0.1 && r.ka <= 2.0 && std::isfinite(r.damping)) p = std::max(p, r.damping);
    return p;
  };
  Deviation d;
  std::printf("panels %lld: ka, A33 hydra/hulme, B33, A11, B11 (relative deviations)\n", panels);
  for (double ka : kas) {
    const double omega = std::sqrt(ka * g / a);
    const auto sol = solver.solve(omega, {});
    const auto A = sol.added_mass(), B = sol.damping();
    const HulmeRow* h = lookup("heave", ka);
    const HulmeRow* s = lookup("surge", ka);
    double e[4] = {0, 0, 0, 0};
    if (h) {
      e[0] = (A(2, 2) / m - h->added_mass) / h->added_mass;
      e[1] = (B(2, 2) / (m * omega) - h->damping) / peak("heave");
    }
    if (s) {
      e[2] = (A(0, 0) / m - s->added_mass) / s->added_mass;
      if (std::isfinite(s->damping)) e[3] = (B(0, 0) / (m * omega) - s->damping) / peak("surge");
    }
    std::printf("  %.2f  %+.4f %+.4f %+.4f %+.4f\n", ka, e[0], e[1], e[2], e[3]);
    d.heave_a = std::max(d.heave_a, std::abs(e[0]));
    d.heave_b = std::max(d.heave_b, std::abs(e[1]));
    d.surge_a = std::max(d.surge_a, std::abs(e[2]));
    d.surge_b = std::max(d.surge_b, std::abs(e[3]));
  }
  return d;
}

}  // namespace

TEST(Hulme, HemisphereWithin1PercentOn1000Panels) {
  const auto d = hulme_deviation(1024, {0.1, 0.2, 0.3, 0.5, 0.8, 1.0, 1.2, 1.6, 2.0});
  if (std::isnan(d.heave_a)) FAIL() << HYDRA_REFERENCE_DATA "/hulme_hemisphere/hulme_hemisphere.csv not found";
  EXPECT_LT(d.heave_a, 0.01);
  EXPECT_LT(d.heave_b, 0.01);
  EXPECT_LT(d.surge_a, 0.01);
  EXPECT_LT(d.surge_b, 0.01);
}

// The finer mesh: 0.5% on ~4000 panels, and the convergence from ~1000 shown
// by the deviation tables printed by both tests.
TEST(Hulme, HemisphereWithinHalfPercentOn4000Panels) {
  const auto d = hulme_deviation(4096, {0.1, 0.3, 0.5, 0.8, 1.0, 1.4, 2.0});
  if (std::isnan(d.heave_a)) FAIL() << HYDRA_REFERENCE_DATA "/hulme_hemisphere/hulme_hemisphere.csv not found";
  EXPECT_LT(d.heave_a, 0.005);
  EXPECT_LT(d.heave_b, 0.005);
  EXPECT_LT(d.surge_a, 0.005);
  EXPECT_LT(d.surge_b, 0.005);
}

// Hydrostatics against closed forms: a box (exact for any mesh), and the
// hemisphere and vertical cylinder whose polyhedral approximations converge
// to the analytic values at second order in the panel size.
#include <cmath>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "hydra/hydrostatics/hydrostatics.hpp"
#include "hydra/testing/meshes.hpp"
#include "test_support.hpp"

using hydra::Hydrostatics;
using hydra::MassProperties;
using hydra::Vec3;
using std::numbers::pi;

namespace {

constexpr double rho = 1025.0, g = 9.81, rg = rho * g;

MassProperties floating(double volume, const Vec3& cog) {
  MassProperties m;
  m.mass = rho * volume;
  m.cog = cog;
  return m;
}

double rel(double value, double exact) { return std::abs(value - exact) / std::abs(exact); }

}  // namespace

// Box L x B x T: every integrand is at most quadratic, so the flat-panel
// result is exact to round-off (1e-12 relative) whatever the panelling.
TEST(Hydrostatics, BoxIsExact) {
  const double L = 2.0, B = 1.0, T = 0.5, V = L * B * T;
  const Vec3 cog(0, 0, -0.1);
  const Hydrostatics h =
      hydra::compute_hydrostatics(hydra::testing::box_mesh(L, B, T, 3), floating(V, cog), rho, g, cog);
  EXPECT_NEAR(h.volume, V, 1e-12);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(h.volume_estimates[i], V, 1e-12);
  EXPECT_LT(h.volume_spread(), 1e-12);
  EXPECT_TRUE(h.cob.isApprox(Vec3(0, 0, -T / 2), 1e-12));
  EXPECT_NEAR(h.waterplane_area, L * B, 1e-12);
  const double zb_minus_zg = -T / 2 - cog.z();  // BG, negative: G above B
  EXPECT_NEAR(h.restoring(2, 2) / rg, L * B, 1e-12);
  EXPECT_NEAR(h.restoring(3, 3) / rg, L * B * B * B / 12 + V * zb_minus_zg, 1e-12);
  EXPECT_NEAR(h.restoring(4, 4) / rg, B * L * L * L / 12 + V * zb_minus_zg, 1e-12);
  for (auto [i, j] : {std::pair{2, 3}, {2, 4}, {3, 4}, {3, 5}, {4, 5}}) EXPECT_NEAR(h.restoring(i, j), 0.0, 1e-9 * rg);
}

// Moving the box off the origin exercises the waterplane moments and the
// CoG/CoB lever terms of WAMIT's restoring matrix (manual Sec. 3.1).
TEST(Hydrostatics, OffCentreBoxAboutTheOrigin) {
  const double L = 2.0, B = 1.0, T = 0.5, V = L * B * T, xc = 1.0, yc = -0.5;
  const auto mesh = hydra::testing::box_mesh(L, B, T, 2).translated(Vec3(xc, yc, 0));
  const Vec3 cog(xc + 0.1, yc, -0.1);  // CoG 0.1 m forward of the CoB: not in equilibrium
  const Hydrostatics h = hydra::compute_hydrostatics(mesh, floating(V, cog), rho, g, Vec3::Zero());
  const double A = L * B;
  EXPECT_NEAR(h.restoring(2, 3) / rg, A * yc, 1e-12);
  EXPECT_NEAR(h.restoring(2, 4) / rg, -A * xc, 1e-12);
  EXPECT_NEAR(h.restoring(3, 4) / rg, -A * xc * yc, 1e-12);
  EXPECT_NEAR(h.restoring(3, 3) / rg, L * B * B * B / 12 + A * yc * yc + V * (-T / 2) - V * cog.z(), 1e-12);
  EXPECT_NEAR(h.restoring(4, 4) / rg, B * L * L * L / 12 + A * xc * xc + V * (-T / 2) - V * cog.z(), 1e-12);
  EXPECT_NEAR(h.restoring(3, 5) / rg, -V * xc + V * cog.x(), 1e-12);
  EXPECT_NEAR(h.restoring(4, 5) / rg, -V * yc + V * cog.y(), 1e-12);
  EXPECT_NEAR(h.waterplane_centroid.x(), xc, 1e-12);
  EXPECT_NEAR(h.waterplane_centroid.y(), yc, 1e-12);
}

// Rigid-body mass matrix about a point other than the CoG: WAMIT manual
// Sec. 3.2 (M15 = m z_g, M16 = -m y_g, ...) and the parallel-axis theorem.
TEST(Hydrostatics, MassMatrixAboutTheOrigin) {
  MassProperties m;
  m.mass = 3.0;
  m.cog = Vec3(0.1, -0.2, -0.3);
  m.inertia = m.mass * Vec3(0.25, 0.36, 0.49).asDiagonal();
  const auto M = hydra::rigid_body_mass_matrix(m, Vec3::Zero());
  const double x = 0.1, y = -0.2, z = -0.3, mm = 3.0;
  EXPECT_DOUBLE_EQ(M(0, 0), mm);
  EXPECT_NEAR(M(0, 4), mm * z, 1e-15);
  EXPECT_NEAR(M(0, 5), -mm * y, 1e-15);
  EXPECT_NEAR(M(1, 3), -mm * z, 1e-15);
  EXPECT_NEAR(M(1, 5), mm * x, 1e-15);
  EXPECT_NEAR(M(2, 3), mm * y, 1e-15);
  EXPECT_NEAR(M(2, 4), -mm * x, 1e-15);
  EXPECT_NEAR(M(3, 3), mm * (0.25 + y * y + z * z), 1e-14);
  EXPECT_NEAR(M(3, 4), -mm * x * y, 1e-15);
  EXPECT_NEAR(M(5, 5), mm * (0.49 + x * x + y * y), 1e-14);
  EXPECT_TRUE(M.isApprox(M.transpose()));
}

namespace {

struct Errors {
  double volume, zb, c33, c44;
};

Errors hemisphere_errors(long long panels) {
  const double a = 1.0, V = 2.0 / 3.0 * pi * a * a * a;
  const Vec3 cog(0, 0, -0.2);
  const auto mesh = hydra::testing::generate_mesh("hemisphere", {{"radius", a}, {"panels", panels}});
  const Hydrostatics h = hydra::compute_hydrostatics(mesh, floating(V, cog), rho, g, cog);
  // C44 = rho g (pi a^4 / 4 + V (z_B - z_G)), z_B = -3a/8.
  const double c44 = rg * (pi * std::pow(a, 4) / 4 + V * (-3.0 * a / 8 - cog.z()));
  return {rel(h.volume, V), rel(h.cob.z(), -3.0 * a / 8), rel(h.restoring(2, 2), rg * pi * a * a),
          rel(h.restoring(3, 3), c44)};
}

}  // namespace

// Hemisphere, a = 1: V = 2/3 pi a^3, z_B = -3a/8, C33 = rho g pi a^2,
// C44 = C55 from BM - BG. A polyhedron inscribed in the sphere errs by
// O(h^2) ~ O(1/N): in the asymptotic range (1024 -> 4096 panels) quadrupling
// the panel count must cut each error by about 4 (at least 3); from 256 the
// error must still fall; 1024 panels must be within 0.5% (the gate).
TEST(Hydrostatics, HemisphereConvergesToClosedForms) {
  const Errors coarse = hemisphere_errors(256), medium = hemisphere_errors(1024), fine = hemisphere_errors(4096);
  std::printf("hemisphere relative errors (panels: volume z_B C33 C44)\n");
  for (auto [n, e] : {std::pair{256, coarse}, {1024, medium}, {4096, fine}})
    std::printf("  %5d: %.3e %.3e %.3e %.3e\n", n, e.volume, e.zb, e.c33, e.c44);
  for (auto [c, m, f] : {std::tuple{coarse.volume, medium.volume, fine.volume},
                         {coarse.zb, medium.zb, fine.zb},
                         {coarse.c33, medium.c33, fine.c33},
                         {coarse.c44, medium.c44, fine.c44}}) {
    EXPECT_GT(c, m);
    EXPECT_GT(m / f, 3.0);
    EXPECT_LT(m, 5e-3);
  }
  const auto mesh = hydra::testing::generate_mesh("hemisphere", {{"radius", 1.0}, {"panels", 1024LL}});
  const Hydrostatics h = hydra::compute_hydrostatics(mesh, floating(1.0, Vec3::Zero()), rho, g, Vec3::Zero());
  EXPECT_NEAR(h.restoring(3, 3), h.restoring(4, 4), 1e-3 * std::abs(h.restoring(3, 3)));  // axisymmetry
  EXPECT_LT(h.volume_spread(), 1e-10);  // three divergence estimates of one closed polyhedron
}

// Truncated vertical cylinder a = 1, T = 1: V = pi a^2 T, z_B = -T/2, A_wp = pi a^2.
TEST(Hydrostatics, CylinderConvergesToClosedForms) {
  double previous = 1.0;
  for (long long panels : {256LL, 1024LL, 4096LL}) {
    const auto mesh = hydra::testing::generate_mesh("cylinder", {{"radius", 1.0}, {"draft", 1.0}, {"panels", panels}});
    const Hydrostatics h = hydra::compute_hydrostatics(mesh, floating(pi, Vec3::Zero()), rho, g, Vec3::Zero());
    const double err = std::max({rel(h.volume, pi), rel(h.cob.z(), -0.5), rel(h.waterplane_area, pi)});
    EXPECT_LT(err, previous / 3.0) << panels;
    previous = err;
    if (panels == 1024) {
      EXPECT_LT(err, 5e-3);
    }
  }
}

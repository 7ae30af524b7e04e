// The deep_water plugin's panel influence coefficients against an
// independent high-order quadrature of the same kernel over the panel, and
// its limits. The wave part is smooth away from the free-surface singular
// point, so the plugin's distance-based Gauss rules must reach the accuracy
// below at the distances where it switches rule.
#include <array>
#include <cstdio>
#include <memory>
#include <numbers>
#include <numeric>

#include <gtest/gtest.h>

#include "bem/influence_pairs.hpp"
#include "hydra/error.hpp"
#include "hydra/greens/deep_water_wave_term.hpp"
#include "hydra/greens/green_function.hpp"
#include "plugin/registry.hpp"

using hydra::Vec3;

namespace {

std::shared_ptr<hydra::GreenFunction> plugin(hydra::PluginRegistry& r) {
  r.load_library(std::string(HYDRA_PLUGIN_DIR) + "/libhydra_plugin_deep_water.so");
  const auto& p = r.get("deep_water");
  return r.create_as<hydra::GreenFunction>(p, hydra::ParamSet::defaults(p.descriptor.params));
}

// Composite 8x8-subpanel, 8-point Gauss-Legendre rule of the wave part over a
// flat quadrilateral (bilinear map): ~1e-10 for the smooth integrands here.
hydra::PanelInfluence reference(const hydra::Panel& p, const Vec3& x, double K) {
  static const double gx[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
                               0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
  static const double gw[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
                               0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
  const auto& v = p.vertices;
  hydra::PanelInfluence f;
  const int sub = 8;
  for (int a = 0; a < sub; ++a)
    for (int b = 0; b < sub; ++b)
      for (int i = 0; i < 8; ++i)
        for (int j = 0; j < 8; ++j) {
          const double s = -1 + (2.0 * a + 1 + gx[i]) / sub, t = -1 + (2.0 * b + 1 + gx[j]) / sub;
          const Vec3 xi = 0.25 * ((1 - s) * (1 - t) * v[0] + (1 + s) * (1 - t) * v[1] + (1 + s) * (1 + t) * v[2] +
                                  (1 - s) * (1 + t) * v[3]);
          const Vec3 ds = 0.25 * ((1 - t) * (v[1] - v[0]) + (1 + t) * (v[2] - v[3]));
          const Vec3 dt = 0.25 * ((1 - s) * (v[3] - v[0]) + (1 + s) * (v[2] - v[1]));
          const double w = gw[i] * gw[j] * ds.cross(dt).norm() / (sub * sub);
          const auto g = hydra::greens::deep_water::wave_part(x, xi, K);
          f.single_layer += w * g.G;
          f.double_layer += w * (-g.grad.x() * p.normal.x() - g.grad.y() * p.normal.y() + g.grad.z() * p.normal.z());
          f.gradient += w * g.grad;
        }
  return f;
}

double relative_error(const hydra::PanelInfluence& a, const hydra::PanelInfluence& b) {
  const double scale = std::abs(b.single_layer) + b.gradient.norm();
  return (std::abs(a.single_layer - b.single_layer) + std::abs(a.double_layer - b.double_layer) +
          (a.gradient - b.gradient).norm()) /
         scale;
}

}  // namespace

// A vertical square panel of side 0.2 m just below the surface (top at
// z = -0.05) and a horizontal one deeper, field points at 0.5 to 10
// diameters D, K = 1 and 5 m^-1 (K D = 0.28 and 1.4). Where the plugin uses
// the centroid (beyond 3 D, K D <= 0.5) the midpoint rule's remainder bounds
// the error by ((D/R)^2 + (K D)^2) / 24 (the integrand varies on the scales
// R and 1/K); the claim allows twice that. The Gauss rules nearer or for
// larger K D: < 1e-3.
TEST(DeepWater, WaveInfluenceMatchesHighOrderQuadrature) {
  hydra::PluginRegistry r;
  auto green = plugin(r);
  hydra::Environment env;
  const hydra::Mesh mesh = hydra::Mesh::from_quads(
      {{Vec3(0, -0.1, -0.25), Vec3(0, 0.1, -0.25), Vec3(0, 0.1, -0.05), Vec3(0, -0.1, -0.05)},
       {Vec3(-0.1, -0.1, -0.6), Vec3(-0.1, 0.1, -0.6), Vec3(0.1, 0.1, -0.6), Vec3(0.1, -0.1, -0.6)}});
  const auto kernel = green->bind(mesh.panels(), env);
  double worst = 0;
  for (int j = 0; j < 2; ++j)
    for (double K : {1.0, 5.0})
      for (double diameters : {0.5, 1.5, 2.9, 3.1, 10.0})
        for (const Vec3& dir : {Vec3(1, 0, 0), Vec3(0.6, 0.64, -0.48), Vec3(0, 0, -1)}) {
          const hydra::Panel& p = mesh.panels()[j];
          const Vec3 x = p.centroid + diameters * 0.2 * std::sqrt(2.0) * dir.normalized();
          if (x.z() > -0.01) continue;
          const double omega = std::sqrt(K * env.g);
          const double e = relative_error(kernel->wave_influence(j, x, omega), reference(p, x, K));
          worst = std::max(worst, e);
          const double D = 0.2 * std::sqrt(2.0), R = diameters * D;
          const bool single_point = diameters >= 3.0 && K * D <= 0.5;
          const double bound = single_point ? ((D / R) * (D / R) + (K * D) * (K * D)) / 12.0 : 1e-3;
          EXPECT_LT(e, bound) << "panel " << j << " K " << K << " at " << diameters << " diameters";
        }
  std::printf("worst relative error of the wave influence: %.2e\n", worst);
}

TEST(DeepWater, LimitsAndPointValues) {
  hydra::PluginRegistry r;
  auto green = plugin(r);
  hydra::Environment env;
  // validate(): every refusal, none here.
  const auto refused = [&](const hydra::Environment& e, const std::vector<hydra::Panel>& panels,
                           const std::vector<double>& omegas) { return !green->validate(e, panels, omegas).empty(); };
  EXPECT_FALSE(refused(env, {}, {}));
  EXPECT_FALSE(refused(env, {}, {0.0}));
  // Finite depth only where it is at least three wavelengths (K h >= 6 pi).
  env.depth = 10.0;
  EXPECT_FALSE(refused(env, {}, {}));
  const double omega_3 = std::sqrt(6.0 * std::numbers::pi * env.g / env.depth);
  EXPECT_FALSE(refused(env, {}, {1.001 * omega_3}));
  const auto below = green->validate(env, {}, {0.999 * omega_3});
  ASSERT_EQ(below.size(), 1u);
  EXPECT_NE(below[0].find("finite_depth"), std::string::npos) << below[0];
  EXPECT_TRUE(refused(env, {}, {0.0}));
  EXPECT_TRUE(refused(env, {}, {std::numeric_limits<double>::infinity()}));
  env.depth = -1.0;
  EXPECT_TRUE(refused(env, {}, {}));
  env.depth = std::numeric_limits<double>::infinity();
  const hydra::Mesh mesh =
      hydra::Mesh::from_quads({{Vec3(0, -0.1, -0.25), Vec3(0, 0.1, -0.25), Vec3(0, 0.1, -0.05), Vec3(0, -0.1, -0.05)}});
  // In finite depth the body must be small against the depth (h >= 10 size;
  // this panel's size is its 0.25 m draft).
  hydra::Environment bed = env;
  bed.depth = 2.0;
  EXPECT_TRUE(refused(bed, mesh.panels(), {}));
  bed.depth = 2.6;
  EXPECT_FALSE(refused(bed, mesh.panels(), {}));
  EXPECT_NO_THROW(green->bind(mesh.panels(), bed));
  const auto kernel = green->bind(mesh.panels(), env);
  const Vec3 x(0.3, 0.1, -0.2);
  // omega = 0: no wave part; omega = infinity: minus twice the image (G = 1/r - 1/r').
  EXPECT_EQ(std::abs(kernel->wave_influence(0, x, 0.0).single_layer), 0.0);
  const auto inf = kernel->wave_influence(0, x, hydra::kInfiniteFrequency);
  const auto rk = kernel->rankine_influence(0, x);
  // The Rankine part is ∫1/r + ∫1/r' and the wave part at infinity -2∫1/r',
  // so their sum ∫1/r - ∫1/r' > 0 (x is nearer the panel than its image).
  EXPECT_LT(inf.single_layer.real(), 0.0);
  EXPECT_GT(rk.single_layer.real() + inf.single_layer.real(), 0.0);
  EXPECT_NEAR(inf.single_layer.imag(), 0.0, 1e-15);
  // Point values are the kernel's (wave_term.hpp is tested against the integral).
  const auto g = kernel->evaluate(x, Vec3(0, 0, -0.5), 2.0);
  const auto k = hydra::greens::deep_water::green(x, Vec3(0, 0, -0.5), 4.0 / env.g);
  EXPECT_EQ(g.value, k.G);
}

// validate() returns every refusal, in order: each frequency where the water
// is shallow for the waves (here omega = 0, 1 and 1.5 rad/s of 0, 1, 1.5, 5 in
// 10 m of water: K h >= 6 pi from 4.30 rad/s), then the body's size against
// the depth (the 2 m wide panel in 10 m); core shows the first, at the
// config's `green`.
TEST(DeepWater, ValidateReturnsEveryRefusal) {
  hydra::PluginRegistry r;
  auto green = plugin(r);
  hydra::Environment env;
  env.depth = 10.0;
  const hydra::Mesh wide =
      hydra::Mesh::from_quads({{Vec3(-1, -1, -0.5), Vec3(1, -1, -0.5), Vec3(1, 1, -0.5), Vec3(-1, 1, -0.5)}});
  const auto refusals = green->validate(env, wide.panels(), {0.0, 1.0, 1.5, 5.0});
  ASSERT_EQ(refusals.size(), 4u);
  EXPECT_NE(refusals[0].find("at omega = 0 rad/s"), std::string::npos) << refusals[0];
  EXPECT_NE(refusals[0].find("not at the limiting frequencies"), std::string::npos) << refusals[0];
  EXPECT_NE(refusals[1].find("at omega = 1 rad/s"), std::string::npos) << refusals[1];
  EXPECT_NE(refusals[2].find("at omega = 1.5 rad/s"), std::string::npos) << refusals[2];
  EXPECT_NE(refusals[3].find("the depth 10 m is 5.0 times the bodies' size 2 m"), std::string::npos) << refusals[3];
  EXPECT_TRUE(green->validate(hydra::Environment{}, wide.panels(), {0.0, 1.0}).empty());  // deep water: anything
}

// The panels of the block and pair tests: small vertical panels along x,
// then large ones, and a tilted one, all off both symmetry planes (x, y != 0)
// so that a wrong sign in a reflected gradient shows.
hydra::Mesh test_panels() {
  std::vector<std::array<Vec3, 4>> quads;
  for (int k = 0; k < 6; ++k) {
    const double x = 0.3 + 0.3 * k, s = k < 4 ? 0.1 : 0.6, top = -0.02 - 0.15 * k;
    quads.push_back(
        {Vec3(x, 0.2 - s, top - s), Vec3(x, 0.2 + s, top - s), Vec3(x, 0.2 + s, top), Vec3(x, 0.2 - s, top)});
  }
  quads.push_back({Vec3(3, -0.1, -0.9), Vec3(3, 0.1, -0.9), Vec3(3.2, 0.1, -0.8), Vec3(3.2, -0.1, -0.8)});
  return hydra::Mesh::from_quads(quads);
}

bool same(const hydra::PanelInfluence& a, const hydra::PanelInfluence& b) {
  return a.single_layer == b.single_layer && a.double_layer == b.double_layer && a.gradient == b.gradient;
}

const double kOmegas[] = {0.0, 0.5, 2.0, 3.1, 8.0, hydra::kInfiniteFrequency};

// A block of every panel at every centroid and its mirror images equals
// the entries asked one by one, bit for bit, and the entries the core skips
// keep what it wrote there.
TEST(DeepWater, BlocksEqualTheirEntriesAndLeaveSkippedOnes) {
  hydra::PluginRegistry r;
  const hydra::Mesh mesh = test_panels();
  const auto kernel = plugin(r)->bind(mesh.panels(), hydra::Environment{});
  std::vector<int> panels(mesh.size());
  std::iota(panels.begin(), panels.end(), 0);
  std::vector<Vec3> points;
  for (int g = 0; g < 4; ++g)
    for (const auto& p : mesh.panels()) points.push_back(hydra::reflect(p.centroid, g));
  const auto rows = static_cast<Eigen::Index>(points.size()), cols = static_cast<Eigen::Index>(panels.size());
  const std::size_t entries = points.size() * panels.size();
  const auto skip = std::make_unique<bool[]>(entries);
  for (std::size_t k = 0; k < entries; k += 3) skip[k] = true;  // every third entry, column by column
  const hydra::BlockRequest request{panels, points, {skip.get(), entries}};
  const std::complex<double> mark(-7.0, 3.0);
  for (double omega : kOmegas) {
    Eigen::MatrixXcd m[5];
    for (auto& v : m) v = Eigen::MatrixXcd::Constant(rows, cols, mark);
    hydra::WaveBlock block{m[0], m[1], m[2], m[3], m[4]};
    kernel->wave_block(request, omega, block);
    for (Eigen::Index c = 0; c < cols; ++c)
      for (Eigen::Index r = 0; r < rows; ++r) {
        const hydra::PanelInfluence f{m[0](r, c), m[1](r, c), Eigen::Vector3cd(m[2](r, c), m[3](r, c), m[4](r, c))};
        if (request.skipped(static_cast<std::size_t>(r), static_cast<std::size_t>(c)))
          EXPECT_TRUE(same(f, {mark, mark, Eigen::Vector3cd::Constant(mark)}));
        else
          EXPECT_TRUE(same(f, kernel->wave_influence(panels[c], points[r], omega)))
              << "panel " << c << " at point " << r << ", omega " << omega;
      }
  }
  Eigen::MatrixXd single(rows, cols), dipole(rows, cols), none;
  hydra::RankineBlock rankine{single, dipole, none, none, none};  // the gradient not wanted
  kernel->rankine_block({panels, points}, rankine);
  for (Eigen::Index c = 0; c < cols; ++c)
    for (Eigen::Index r = 0; r < rows; ++r) {
      const auto f = kernel->rankine_influence(panels[c], points[r]);
      EXPECT_EQ(single(r, c), f.single_layer.real());
      EXPECT_EQ(dipole(r, c), f.double_layer.real());
    }
}

// The core's pair shortcut (bem/influence_pairs.hpp: one kernel value for
// both panels of a pair integrated by their centroids) gives exactly (bit
// for bit) the two entries the kernel's blocks hold, for near and far pairs,
// small and large panels (the centroid rule holding for one panel of the
// pair only), the limits, and field points reflected in the symmetry planes.
TEST(DeepWater, CorePairShortcutEqualsTwoEntries) {
  hydra::PluginRegistry r;
  const hydra::Mesh mesh = test_panels();
  const auto kernel = plugin(r)->bind(mesh.panels(), hydra::Environment{});
  const bool reciprocal = kernel->properties().reciprocal;
  EXPECT_TRUE(reciprocal);
  const auto& panels = mesh.panels();
  int shortcuts = 0, others = 0;
  for (int g = 0; g < 4; ++g)  // the centroids reflected in x = 0, y = 0, both (symmetry classes)
    for (double omega : kOmegas)
      for (int i = 0; i < static_cast<int>(mesh.size()); ++i)
        for (int j = 0; j < static_cast<int>(mesh.size()); ++j) {
          if (i == j) continue;
          const Vec3 x_i = hydra::reflect(panels[i].centroid, g), x_j = hydra::reflect(panels[j].centroid, g);
          hydra::PanelInfluence j_at_i, i_at_j;
          if (!hydra::centroid_pair(*kernel, reciprocal, {i, x_i, panels[i].normal}, {j, x_j, panels[j].normal}, g,
                                    omega, j_at_i, i_at_j)) {
            ++others;
            continue;
          }
          ++shortcuts;
          EXPECT_TRUE(same(j_at_i, kernel->wave_influence(j, x_i, omega)))
              << "panel " << j << " at " << i << ", omega " << omega << ", reflection " << g;
          EXPECT_TRUE(same(i_at_j, kernel->wave_influence(i, x_j, omega)))
              << "panel " << i << " at " << j << ", omega " << omega << ", reflection " << g;
        }
  EXPECT_EQ(shortcuts + others, 4 * 6 * 7 * 6);
  EXPECT_GT(shortcuts, 100);         // the far small panels at the finite frequencies
  EXPECT_GT(others, 4 * 2 * 7 * 6);  // at least the limits, which have no centroid rule
}

// The source at rest refuses what forward speed would ask (the contract's
// reserved parts): a frequency with a speed, and the waterline integrals,
// whose default refuses rather than returning zero.
TEST(DeepWater, RefusesForwardSpeedAndWaterlineIntegrals) {
  hydra::PluginRegistry r;
  const hydra::Mesh mesh = test_panels();
  const auto kernel = plugin(r)->bind(mesh.panels(), hydra::Environment{});
  EXPECT_FALSE(kernel->properties().forward_speed);
  const Vec3 x(0.1, 0.4, -0.3);
  EXPECT_NO_THROW(kernel->wave_influence(0, x, hydra::WaveFrequency(2.0, 0.0)));
  EXPECT_THROW(kernel->wave_influence(0, x, hydra::WaveFrequency(2.0, 1.5)), hydra::Error);
  EXPECT_THROW(kernel->evaluate(x, mesh.panels()[0].centroid, hydra::WaveFrequency(2.0, 1.5)), hydra::Error);
  const auto segments = mesh.waterline(1e-6);
  const Vec3 points[] = {x};
  Eigen::MatrixXcd single(1, static_cast<Eigen::Index>(segments.size())), none;
  hydra::WaveBlock block{single, none, none, none, none};
  EXPECT_THROW(kernel->waterline_block({segments, points}, 2.0, block), hydra::Error);
}

// Tests of the double_body plugin, loaded by name through HydRA's registry
// from this build's folder (HYDRA_PLUGIN_DIR) and the installed plugins
// (the hemisphere mesh comes from the primitives plugin): hydra::testing.
#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "hydra/testing/first_order.hpp"
#include "hydra/testing/meshes.hpp"
#include "hydra/testing/plugins.hpp"

using namespace hydra;
using namespace hydra::testing;

namespace {

constexpr double kRho = 1000.0, kPi = std::numbers::pi;

// Surge and heave added mass [kg] and the largest |damping| of a floating
// hemisphere of radius a on about `panels` panels at omega = 0.
struct ZeroFrequency {
  double a11, a33, damping;
};
ZeroFrequency hemisphere(double a, long long panels) {
  const FirstOrderSolution s = solve_first_order(hemisphere_mesh(a, panels), 0.0, {.green = "double_body"});
  return {s.added_mass()(0, 0), s.added_mass()(2, 2), s.damping().cwiseAbs().maxCoeff()};
}

}  // namespace

TEST(DoubleBody, DescribesItself) {
  const PluginDescriptor& d = plugin_descriptor("double_body");
  EXPECT_EQ(d.kind, PluginKind::green);
  EXPECT_EQ(d.version, "1.0.0");
  EXPECT_NE(plugin_library("double_body").string().find("libhydra_plugin_double_body.so"), std::string::npos);
}

// G = 1/r + 1/r': the source and its image in z = 0, dG/dz = 0 on z = 0.
TEST(DoubleBody, PointValueIsSourcePlusImage) {
  const auto g = green_function("double_body");
  const auto kernel = g->bind({}, water());
  const Vec3 x(1.0, 2.0, -0.5), xi(-0.5, 0.5, -1.5);
  const auto v = kernel->evaluate(x, xi, 0.0);
  EXPECT_NEAR(v.value.real(), 1.0 / (x - xi).norm() + 1.0 / (x - Vec3(-0.5, 0.5, 1.5)).norm(), 1e-15);
  EXPECT_EQ(v.value.imag(), 0.0);
  EXPECT_NEAR(kernel->evaluate(Vec3(0.3, -0.2, 0.0), xi, 0.0).gradient.z().real(), 0.0, 1e-15);
  const auto refusals = g->validate(water(), {}, {0.0, 1.0});
  ASSERT_EQ(refusals.size(), 1u);
  EXPECT_NE(refusals[0].find("omega = 1"), std::string::npos) << refusals[0];
}

// Surge: the hemisphere and its image are a sphere translating in unbounded
// fluid, whose added mass is half the displaced mass (Lamb 1932, sec. 92),
// 0.5 rho (4/3) pi a^3; half of it acts on the hemisphere:
//   A11 = rho pi a^3 / 3 .
// Heave: the image moves the other way (the rigid free surface), no closed
// form: Hulme (1982, J. Fluid Mech. 121) gives A33 = 0.8310 rho (2/3) pi a^3
// at ka = 0. Damping: none (no waves).
// Tolerance from the discretisation error, which falls as the panels
// shrink (measured, a = 1: surge -0.48% on 256 panels, -0.17% on 1024 and
// -0.08% on 2048; heave -0.83%, -0.10%, -0.05%); both meshes are solved here
// and the finer must be the closer.
TEST(DoubleBody, HemisphereAddedMassIsHalfTheDoubleBodys) {
  const double a = 2.0;
  const double a11 = kRho * kPi * a * a * a / 3.0, a33 = 0.8310 * kRho * 2.0 / 3.0 * kPi * a * a * a;
  const ZeroFrequency coarse = hemisphere(a, 256), fine = hemisphere(a, 1024);
  EXPECT_NEAR(fine.a11, a11, 0.004 * a11);
  EXPECT_NEAR(fine.a33, a33, 0.004 * a33);
  EXPECT_LT(std::abs(fine.a11 - a11), std::abs(coarse.a11 - a11));
  EXPECT_LT(std::abs(fine.a33 - a33), std::abs(coarse.a33 - a33));
  EXPECT_EQ(fine.damping, 0.0);
}

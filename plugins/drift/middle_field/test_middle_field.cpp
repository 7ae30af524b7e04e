// Tests of the middle_field (control-surface momentum) drift plugin.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <numbers>
#include <string>
#include <tuple>

#include "bem/motions.hpp"
#include "hydra/drift/drift_method.hpp"
#include "hydra/hydrostatics/hydrostatics.hpp"
#include "hydra/testing/errors.hpp"
#include "hydra/testing/first_order.hpp"
#include "hydra/testing/meshes.hpp"
#include "hydra/testing/plugins.hpp"

using namespace hydra;
using namespace hydra::testing;

namespace {

constexpr double kRho = 1000.0, kG = 9.81;

std::shared_ptr<DriftMethod> method(const std::vector<std::pair<std::string, ParamValue>>& values = {}) {
  return drift_method("middle_field", values);
}

// Havelock (1940), deep water, fixed vertical cylinder of infinite draft
// (formulas.md sec. 2 with kh -> infinity):
//   Fx / (rho g A^2) = (1/k) sum_m |d_m - d_{m+1}|^2 ,  d_m = J_m'(ka) / H_m'(ka).
// With H = J - iY (e^{+i omega t}) d_m is the conjugate of the H^(1) value:
// the moduli of the differences are the same.
double havelock(double ka, double a) {
  auto dj = [](int m, double x) {
    return m == 0 ? -std::cyl_bessel_j(1, x) : 0.5 * (std::cyl_bessel_j(m - 1, x) - std::cyl_bessel_j(m + 1, x));
  };
  auto dy = [](int m, double x) {
    return m == 0 ? -std::cyl_neumann(1, x) : 0.5 * (std::cyl_neumann(m - 1, x) - std::cyl_neumann(m + 1, x));
  };
  auto d = [&](int m) { return std::complex<double>(dj(m, ka), 0) / std::complex<double>(dj(m, ka), -dy(m, ka)); };
  double sum = 0;
  for (int m = 0; m < static_cast<int>(ka) + 25; ++m) sum += std::norm(d(m) - d(m + 1));
  return kRho * kG * sum / (ka / a);
}

double omega_of(double ka, double a) { return std::sqrt(kG * ka / a); }

// Values of one body by dof ("total" only).
std::map<int, double> totals(const std::vector<DriftValue>& values, int body = 0) {
  std::map<int, double> m;
  for (const auto& v : values)
    if (v.body == body && v.term == "total") m[v.dof] = v.value;
  return m;
}

struct FixedCase {
  FirstOrderSolution solution;
  Eigen::MatrixXcd rao;
  std::vector<MassProperties> mass;
  std::vector<Hydrostatics> hydrostatics;
  DriftInput input() const { return {solution, rao, mass, hydrostatics}; }
};

FixedCase fixed_case(const Mesh& mesh, const Vec3& reference, double omega, const std::vector<double>& headings) {
  TestBody b = body("cyl", mesh, reference);
  b.fixed = true;
  const FirstOrderFixture solver({b}, water(), green_function("deep_water"), FirstOrderOptions{true});
  FirstOrderSolution sol = solver.solve(omega, headings);
  const std::vector<MassProperties> mass(1);
  std::vector<Hydrostatics> hs{compute_hydrostatics(mesh, mass[0], kRho, kG, reference)};
  return {std::move(sol), Eigen::MatrixXcd::Zero(6, static_cast<Eigen::Index>(headings.size())), mass, hs};
}

Mesh deep_cylinder(long long panels) {
  return generate_mesh("cylinder", {{"radius", 1.0}, {"draft", 6.0}, {"panels", panels}});
}

// The shared-validation solutions, solved once per (panels, ka) for all tests.
const FixedCase& deep_cylinder_case(long long panels, double ka) {
  static std::map<std::pair<long long, double>, std::unique_ptr<FixedCase>> cache;
  auto& c = cache[{panels, ka}];
  if (!c) c = std::make_unique<FixedCase>(fixed_case(deep_cylinder(panels), Vec3::Zero(), omega_of(ka, 1.0), {0.0}));
  return *c;
}

}  // namespace

// Shared validation case: fixed cylinder a = 1, T = 6 (e^{-2kT} <= 2.5e-3 at
// ka = 0.5: the field at the bottom is negligible and Havelock's (1940)
// infinite-draft result applies to ~0.3%). The control-surface quadrature is
// converged (radius test below: < 0.5%), so the error is the first-order BEM
// solution's: piecewise-constant sources, O(h) in the panel size h. Measured
// on 600 and 1500 panels (h ratio r = sqrt(600/1500) = 0.63) it falls by r at
// ka = 0.5 and 1 (6.6% -> 4.3%, 4.0% -> 2.6%) and is ~1% at ka = 2. The
// claims tested: (i) on 1500 panels within 5% (the first-order error at
// ka = 0.5, where the drift is a small difference, ~ 0.65 x 6.6%); (ii) the
// Richardson extrapolation h -> 0 assuming O(h), (F2 - r F1) / (1 - r),
// within 2% of Havelock (what is left is higher order).
TEST(MiddleField, FixedDeepCylinderMatchesHavelock) {
  const auto m = method();
  for (double ka : {0.5, 1.0, 2.0}) {
    double f[2], n[2];
    int i = 0;
    const double ref = havelock(ka, 1.0);
    for (long long panels : {600LL, 1500LL}) {
      const auto t0 = std::chrono::steady_clock::now();
      const FixedCase& c = deep_cylinder_case(panels, ka);
      const auto t1 = std::chrono::steady_clock::now();
      f[i] = totals(m->compute(c.input(), 0)).at(0);
      n[i] = c.solution.geometry().panel_count();
      const auto t2 = std::chrono::steady_clock::now();
      std::printf("ka %.1f panels %.0f: Fx/(rho g a) %.5f Havelock %.5f rel.err %.4f (solve %.2fs, drift %.2fs)\n", ka,
                  n[i], f[i] / (kRho * kG), ref / (kRho * kG), f[i] / ref - 1,
                  std::chrono::duration<double>(t1 - t0).count(), std::chrono::duration<double>(t2 - t1).count());
      ++i;
    }
    const double r = std::sqrt(n[0] / n[1]), extrapolated = (f[1] - r * f[0]) / (1 - r);
    std::printf("ka %.1f: extrapolated rel.err %.4f\n", ka, extrapolated / ref - 1);
    EXPECT_NEAR(f[1], ref, 0.05 * ref) << "ka " << ka;
    EXPECT_NEAR(extrapolated, ref, 0.02 * ref) << "ka " << ka;
  }
}

// Momentum is conserved exactly in the fluid between two control surfaces,
// so R_c = 2a and 3a (and a doubled quadrature density) must agree up to the
// control-surface quadrature error only. The field there is smooth on the
// scale of the gap and the wavelength and is integrated by the trapezoidal
// rule in theta (spectral) and 2-point Gauss in z, r (4th order) at 10
// intervals per wavelength: 1% is a generous bound for that; the BEM
// solution is the same in every evaluation and does not enter the difference.
TEST(MiddleField, IndependentOfControlSurfaceRadius) {
  auto fx = [](const FixedCase& c, const std::vector<std::pair<std::string, ParamValue>>& p) {
    return totals(method(p)->compute(c.input(), 0)).at(0);
  };
  for (double ka : {1.0, 2.0}) {
    const FixedCase& c = deep_cylinder_case(1500, ka);
    const double r2 = fx(c, {{"radius", 2.0}}), r3 = fx(c, {{"radius", 3.0}});
    std::printf("ka %.1f: Fx/(rho g a) R=2a %.5f R=3a %.5f\n", ka, r2 / (kRho * kG), r3 / (kRho * kG));
    EXPECT_NEAR(r3, r2, 0.01 * std::abs(r2));
    if (ka != 1.0) continue;
    const double fine = fx(c, {{"radius", 2.0}, {"panels_per_wavelength", 20.0}, {"min_circumference", 128LL}});
    std::printf("ka %.1f: R=2a with doubled quadrature %.5f\n", ka, fine / (kRho * kG));
    EXPECT_NEAR(fine, r2, 0.01 * std::abs(r2));
  }
}

// Symmetry: a body symmetric about y = 0 in waves along +x has no mean sway
// force or yaw moment. Mesh, Green function and control surface are all
// mirror-symmetric, so only round-off and non-symmetric summation remain:
// 1e-6 of Fx (of Fx a for the moment).
TEST(MiddleField, SymmetricCylinderHasNoSwayOrYaw) {
  const FixedCase& c = deep_cylinder_case(1500, 1.0);
  const auto f = totals(method()->compute(c.input(), 0));
  std::printf("heading 0: Fx %.6e Fy %.3e Mz %.3e\n", f.at(0), f.at(1), f.at(5));
  EXPECT_LT(std::abs(f.at(1)), 1e-6 * f.at(0));
  EXPECT_LT(std::abs(f.at(5)), 1e-6 * f.at(0) * 1.0);
}

// A fixed vertical circular cylinder feels no moment about its own axis (the
// pressure on its wall is radial, on its bottom vertical), so about the origin
// Mz = x0 Fy - y0 Fx exactly. In the control-surface result the moment about
// the axis is discretisation error of both the BEM and the surface
// quadrature, each ~1% of the force as above: 1% of |r0| |F_h|. (Here the
// control cylinder is concentric with the body, whose +m and -m azimuthal
// modes carry opposite angular momentum, so the axis moment cancels to
// round-off: the test checks the lever arm about the reference point.)
TEST(MiddleField, OffCentreCylinderMomentIsLeverArmOfForce) {
  const double x0 = 3.0, y0 = -2.0, heading = 30.0 * std::numbers::pi / 180;
  const Mesh m =
      generate_mesh("cylinder", {{"radius", 1.0}, {"draft", 2.0}, {"panels", 900LL}}).translated(Vec3(x0, y0, 0));
  const FixedCase c = fixed_case(m, Vec3::Zero(), omega_of(1.0, 1.0), {heading});
  const auto f = totals(method()->compute(c.input(), 0));
  const double lever = x0 * f.at(1) - y0 * f.at(0), scale = std::hypot(x0, y0) * std::hypot(f.at(0), f.at(1));
  std::printf("off-centre: Fx %.5e Fy %.5e Mz %.5e x0 Fy - y0 Fx %.5e (diff/scale %.2e)\n", f.at(0), f.at(1), f.at(5),
              lever, std::abs(f.at(5) - lever) / scale);
  EXPECT_NEAR(f.at(5), lever, 0.01 * scale);
  // The force itself points along the waves (axisymmetric body): Fy/Fx = tan(heading).
  EXPECT_NEAR(f.at(1), std::tan(heading) * f.at(0), 0.01 * std::hypot(f.at(0), f.at(1)));
}

// A freely floating body in long waves moves with the fluid and scatters
// nothing: the drift force vanishes like (ka)^3 or faster (Maruo 1960; the
// far-field balance formulas.md sec. 3: |D|^2 -> 0). At ka = 0.05 the
// hemisphere's drift is ~1e-5 rho g a or less, so |Fx| < 1e-3 rho g a
// bounds the numerical error of the total (incident + diffracted + radiated)
// momentum flux, whose separate parts are O(rho g a) at the surface.
TEST(MiddleField, FreeHemisphereInLongWavesHasNoDrift) {
  const double a = 1.0, ka = 0.05;
  const Mesh mesh = generate_mesh("hemisphere", {{"radius", a}, {"panels", 800LL}});
  MassProperties mp;
  mp.mass = kRho * 2.0 / 3.0 * std::numbers::pi * a * a * a;
  mp.cog = Vec3(0, 0, -0.2 * a);  // below the metacentre (the sphere centre): stable in roll and pitch
  mp.inertia = Mat3::Identity() * 0.4 * mp.mass * a * a;
  const FirstOrderFixture solver({body("hemi", mesh, mp.cog)}, water(), green_function("deep_water"),
                                 FirstOrderOptions{true});
  const FirstOrderSolution sol = solver.solve(omega_of(ka, a), {0.0});
  const Hydrostatics hs = compute_hydrostatics(mesh, mp, kRho, kG, mp.cog);
  BodyDynamics dyn;
  dyn.mass = hs.mass_matrix;
  dyn.restoring = hs.restoring;
  const Eigen::MatrixXcd rao = solve_motions(sol.omega(), {dyn}, sol.added_mass(), sol.damping(), sol.excitation());
  const std::vector<MassProperties> mass{mp};
  const std::vector<Hydrostatics> hydro{hs};
  const auto f = totals(method()->compute(DriftInput{sol, rao, mass, hydro}, 0));
  std::printf("free hemisphere ka %.2f: surge RAO %.4f heave RAO %.4f Fx/(rho g a) %.3e\n", ka, std::abs(rao(0, 0)),
              std::abs(rao(2, 0)), f.at(0) / (kRho * kG * a));
  EXPECT_GT(std::abs(rao(2, 0)), 0.9);  // the body really follows the wave
  EXPECT_LT(std::abs(f.at(0)), 1e-3 * kRho * kG * a);
  // A rotating body gets all six dofs (eqs. 4-5 of middle_field.cpp; checked in the floating-body tests below).
  EXPECT_EQ(f.size(), 6u);
}

// A control surface must contain its own body only.
TEST(MiddleField, RefusesControlSurfaceThatCutsAnotherBody) {
  const Mesh m = generate_mesh("hemisphere", {{"panels", 200LL}});
  const FirstOrderFixture solver({body("a", m), body("b", m.translated(Vec3(3.0, 0, 0)), Vec3(3.0, 0, 0))}, water(),
                                 green_function("deep_water"), FirstOrderOptions{true});
  const FirstOrderSolution sol = solver.solve(1.0, {0.0});
  const Eigen::MatrixXcd rao = Eigen::MatrixXcd::Zero(12, 1);
  const std::vector<MassProperties> mass(2);
  const std::vector<Hydrostatics> hydro(2);
  const DriftInput in{sol, rao, mass, hydro};
  expect_input_error([&] { method({{"radius", 2.0}})->compute(in, 0); }, {"'a'", "contains or touches body 'b'"});
  expect_input_error([&] { method({{"radius", 1.95}})->compute(in, 0); }, {"'a'", "touches body 'b'"});
  expect_input_error([&] { method({{"radius", 0.5}})->compute(in, 0); }, {"does not enclose the body"});
  EXPECT_EQ(method()->compute(in, 0).size(), 12u);  // fixed bodies: all six dofs each
}

namespace {

// One instance: near_field keeps the panel flow of the last solution it saw
// (one influence evaluation), which both headings of a case then share.
std::shared_ptr<DriftMethod> near_field() {
  static const std::shared_ptr<DriftMethod> instance = [] { return drift_method("near_field"); }();
  return instance;
}

const double kDeg30 = 30.0 * std::numbers::pi / 180;

// Fixed truncated cylinder a = 1, T = 1 and fixed hemisphere a = 1, headings
// 0 and 30 deg, solved once per (shape, panels, ka) for all tests below.
const FixedCase& vertical_case(const std::string& shape, long long panels, double ka) {
  static std::map<std::tuple<std::string, long long, double>, std::unique_ptr<FixedCase>> cache;
  auto& c = cache[{shape, panels, ka}];
  if (!c) {
    const Mesh mesh = shape == "cylinder"
                          ? generate_mesh("cylinder", {{"radius", 1.0}, {"draft", 1.0}, {"panels", panels}})
                          : generate_mesh("hemisphere", {{"radius", 1.0}, {"panels", panels}});
    c = std::make_unique<FixedCase>(fixed_case(mesh, Vec3::Zero(), omega_of(ka, 1.0), {0.0, kDeg30}));
  }
  return *c;
}

struct Pair {
  std::map<int, double> middle, near;
  double horizontal() const { return std::hypot(middle.at(0), middle.at(1)); }  // |F_h|, the moment scale / a
};

Pair both(const FixedCase& c, int heading) {
  return {totals(method()->compute(c.input(), heading)), totals(near_field()->compute(c.input(), heading))};
}

void print(const char* shape, long long panels, double ka, int h, const Pair& p) {
  const double s = kRho * kG;
  std::printf("%s %lld ka %.1f heading %d: Fz %.5f (near %.5f) Mx %.5f (%.5f) My %.5f (%.5f) |Fh| %.5f [rho g a^k]\n",
              shape, panels, ka, h, p.middle.at(2) / s, p.near.at(2) / s, p.middle.at(3) / s, p.near.at(3) / s,
              p.middle.at(4) / s, p.near.at(4) / s, p.horizontal() / s);
}

}  // namespace

// Vertical force and horizontal moments of fixed bodies against near_field
// (pressure integration, Pinkster 1980; for fixed bodies only its waterline
// and velocity-squared terms remain, validated against Havelock in its tests).
// Hemisphere Fz: the hull is smooth, near_field's velocity-squared term and
// this plugin's flow both carry the O(h) error of the first-order BEM; the
// differences measured are 0.6, 0.2, 4.3% at ka = 0.5, 1, 2 on 600 panels
// and 0.5, 0.2, 2.5% on 1500 (falling with h at ka = 2): 4% on 1500.
// Moments (both bodies): both methods carry the O(h) BEM error, of the size
// of the horizontal force's (2-4% of |F_h| a at 1500 panels, see the Havelock
// test); e.g. the fixed hemisphere's exact My about its centre is 0 (every
// normal passes through it) and both give |My| <= 5-7% |F_h| a, falling like
// h from 600 panels. The differences measured are <= 3.0% of |F_h| a: 4%.
// The truncated cylinder's Fz is not compared here: near_field's |v|^2 n_z on
// the bottom converges like h^{1/3} (the velocity at the 90 deg corner
// is singular like r^{-1/3}: the 600 -> 1500 differences shrink by 0.87 =
// 0.63^{1/3}), and is 12-30% off on 1500 panels; see the long test below.
// By default a subset (runtime): hemisphere ka 0.5 and 2, cylinder ka 1.
TEST(MiddleField, FixedBodiesVerticalAgreeWithNearField) {
  // A subset by default (runtime); all of ka = 0.5, 1, 2 for both bodies with HYDRA_LONG_TESTS.
  std::vector<std::pair<std::string, double>> cases = {{"hemisphere", 0.5}, {"hemisphere", 2.0}, {"cylinder", 1.0}};
  if (std::getenv("HYDRA_LONG_TESTS"))
    cases = {{"hemisphere", 0.5}, {"hemisphere", 1.0}, {"hemisphere", 2.0},
             {"cylinder", 0.5},   {"cylinder", 1.0},   {"cylinder", 2.0}};
  for (const auto& [shape, ka] : cases)
    for (int h = 0; h < 2; ++h) {
      const Pair p = both(vertical_case(shape, 1500, ka), h);
      print(shape.c_str(), 1500, ka, h, p);
      const double moment_tolerance = 0.04 * p.horizontal() * 1.0;  // a = 1
      EXPECT_NEAR(p.middle.at(3), p.near.at(3), moment_tolerance) << shape << " ka " << ka << " heading " << h;
      EXPECT_NEAR(p.middle.at(4), p.near.at(4), moment_tolerance) << shape << " ka " << ka << " heading " << h;
      if (shape == "hemisphere") {
        EXPECT_NEAR(p.middle.at(2), p.near.at(2), 0.04 * std::abs(p.near.at(2))) << "ka " << ka << " heading " << h;
      }
    }
}

// Mesh convergence of the comparison above (600 and 1500 panels; slow, run with
// HYDRA_LONG_TESTS). Both methods' moments converge like h (Richardson with
// r = sqrt(N1/N2)): the extrapolated values agree within 1% of |F_h| a
// (measured 0.05-0.3%; for the hemisphere both extrapolate to |M| < 0.6% of
// |F_h| a, the exact 0). Cylinder Fz: near_field converges like h^{1/3} (see
// above), this plugin like h; with those orders the extrapolations agree
// within 3% of |F_h| (Fz is itself a difference of O(|F_h|) parts; measured
// 1.4, 1.1, 0.3% of |F_h|, i.e. 0.6, 2.9, 5.3% of Fz: the h^{1/3}
// extrapolation of the corner-limited near_field is the uncertain part).
#ifdef HYDRA_LONG_TESTS  // cmake -DHYDRA_LONG_TESTS=ON (~60 s)
TEST(MiddleField, FixedBodiesVerticalConvergeWithNearField) {
  for (const char* shape : {"hemisphere", "cylinder"})
    for (double ka : {0.5, 1.0, 2.0}) {
      const FixedCase& coarse = vertical_case(shape, 600, ka);
      const FixedCase& fine = vertical_case(shape, 1500, ka);
      const double r = std::sqrt(static_cast<double>(coarse.solution.geometry().panel_count()) /
                                 fine.solution.geometry().panel_count());
      const Pair p1 = both(coarse, 1), p2 = both(fine, 1);
      print(shape, 600, ka, 1, p1);
      auto extrapolate = [](double f1, double f2, double q) { return (f2 - q * f1) / (1 - q); };
      for (int dof : {3, 4}) {
        const double m = extrapolate(p1.middle.at(dof), p2.middle.at(dof), r);
        const double n = extrapolate(p1.near.at(dof), p2.near.at(dof), r);
        std::printf("  dof %d extrapolated: middle %.5f near %.5f\n", dof, m / (kRho * kG), n / (kRho * kG));
        EXPECT_NEAR(m, n, 0.01 * p2.horizontal()) << shape << " ka " << ka << " dof " << dof;
      }
      if (std::string(shape) != "cylinder") continue;
      const double m = extrapolate(p1.middle.at(2), p2.middle.at(2), r);
      const double n = extrapolate(p1.near.at(2), p2.near.at(2), std::cbrt(r));
      std::printf("  Fz extrapolated: middle %.5f near %.5f\n", m / (kRho * kG), n / (kRho * kG));
      EXPECT_NEAR(m, n, 0.03 * p2.horizontal()) << "ka " << ka;
    }
}
#endif

// Conservation of momentum between two control surfaces (with the mean
// excess weight of the fluid over the annulus between them, eq. 2): Fz from
// R_c = 2a and 3a differs by the quadrature error only (the BEM solution is
// the same). Its integrands (flux, free-surface weight) are O(|F_h|) each and
// Fz is their difference, so the bound is 1% of |F_h| a^k (as for Fx above;
// measured <= 0.2% for Fz, <= 0.13% for My).
TEST(MiddleField, VerticalIndependentOfControlSurfaceRadius) {
  for (const auto& [shape, ka] : std::vector<std::pair<std::string, double>>{{"cylinder", 1.0}, {"hemisphere", 2.0}}) {
    const FixedCase& c = vertical_case(shape, 1500, ka);
    const auto r2 = totals(method({{"radius", 2.0}})->compute(c.input(), 1));
    const auto r3 = totals(method({{"radius", 3.0}})->compute(c.input(), 1));
    std::printf("%s ka %.1f: Fz/(rho g a^2) R=2a %.5f R=3a %.5f; My R=2a %.5f R=3a %.5f\n", shape.c_str(), ka,
                r2.at(2) / (kRho * kG), r3.at(2) / (kRho * kG), r2.at(4) / (kRho * kG), r3.at(4) / (kRho * kG));
    const double scale = std::hypot(r2.at(0), r2.at(1));
    EXPECT_NEAR(r3.at(2), r2.at(2), 0.01 * scale) << shape << " ka " << ka;
    EXPECT_NEAR(r3.at(3), r2.at(3), 0.01 * scale * 1.0) << shape << " ka " << ka;
    EXPECT_NEAR(r3.at(4), r2.at(4), 0.01 * scale * 1.0) << shape << " ka " << ka;
    // Doubled quadrature density (control surface and free surface): the same bound.
    if (shape != "cylinder") continue;
    const auto fine = totals(method({{"radius", 2.0}, {"panels_per_wavelength", 20.0}, {"min_circumference", 128LL}})
                                 ->compute(c.input(), 1));
    std::printf("  doubled quadrature: Fz %.5f My %.5f\n", fine.at(2) / (kRho * kG), fine.at(4) / (kRho * kG));
    EXPECT_NEAR(fine.at(2), r2.at(2), 0.01 * scale) << shape << " ka " << ka;
    EXPECT_NEAR(fine.at(4), r2.at(4), 0.01 * scale * 1.0) << shape << " ka " << ka;
  }
}

// Symmetry: the cylinder (symmetric about y = 0, as are its mesh and control
// surface) in waves along +x has no mean roll moment: round-off only, 1e-6
// of |Fx| a. The same heading's My agrees with near_field (4% of |Fx| a, see
// the comparison test) and Fz does not depend on the heading (axisymmetric
// body; the theta rule is not rotated with it: 1e-4).
TEST(MiddleField, SymmetricCylinderHasNoRollAtHeadingZero) {
  const FixedCase& c = vertical_case("cylinder", 1500, 1.0);
  const Pair p = both(c, 0);
  const auto f30 = totals(method()->compute(c.input(), 1));
  std::printf("heading 0: Fx %.5e Mx %.3e My %.5e (near %.5e) Fz %.5e (30 deg: %.5e)\n", p.middle.at(0), p.middle.at(3),
              p.middle.at(4), p.near.at(4), p.middle.at(2), f30.at(2));
  EXPECT_LT(std::abs(p.middle.at(3)), 1e-6 * p.middle.at(0) * 1.0);
  EXPECT_NEAR(p.middle.at(4), p.near.at(4), 0.04 * p.middle.at(0) * 1.0);
  EXPECT_NEAR(f30.at(2), p.middle.at(2), 1e-4 * std::abs(p.middle.at(2)));
}

// A translating body (middle_field.cpp eq. 3: the strips on its moving
// waterline and its volume below z = 0): Fz against near_field, which is
// valid for translations (its rotation terms vanish; Pinkster 1980 terms
// I-III). The hemisphere, a = 1, ka = 1 (near heave resonance, |xi3| = 1.9),
// is given prescribed motions: its free heave RAO alone (Fz is then a small
// difference of large parts), and its free surge and heave RAOs with the
// rotations held (the surge adds the -<X_n eta> strip, ~0.5 rho g a^2).
// Both carry the O(h) BEM error, amplified by the resonant motion: here
// near_field's Fx differs from this plugin's (validated against far_field)
// by 6-8%. Claims: on 1500 panels |dFz| <= 8% of |F_h| (measured 6.3, 4.9%),
// and the difference falls at least like h^0.6 from 600 panels (ratio <=
// 0.76 = 0.63^0.6; measured 0.59 and 0.59, and 0.67, 0.69 on to 3000
// panels, where both extrapolate (Richardson, O(h)) to within 0.4% of |F_h|).
TEST(MiddleField, TranslatingHemisphereVerticalAgreesWithNearField) {
  const double a = 1.0, ka = 1.0;
  std::map<std::pair<long long, bool>, double> difference;
  for (long long panels : {600LL, 1500LL}) {
    const Mesh mesh = generate_mesh("hemisphere", {{"radius", a}, {"panels", panels}});
    MassProperties mp;
    mp.mass = kRho * 2.0 / 3.0 * std::numbers::pi * a * a * a;
    mp.cog = Vec3(0, 0, -0.2 * a);
    mp.inertia = Mat3::Identity() * 0.4 * mp.mass * a * a;
    const FirstOrderFixture solver({body("hemi", mesh, Vec3::Zero())}, water(), green_function("deep_water"),
                                   FirstOrderOptions{true});
    const FirstOrderSolution sol = solver.solve(omega_of(ka, a), {0.0});
    const Hydrostatics hs = compute_hydrostatics(mesh, mp, kRho, kG, Vec3::Zero());
    BodyDynamics dyn;
    dyn.mass = hs.mass_matrix;
    dyn.restoring = hs.restoring;
    const Eigen::MatrixXcd free_rao =
        solve_motions(sol.omega(), {dyn}, sol.added_mass(), sol.damping(), sol.excitation());
    const std::vector<MassProperties> mass{mp};
    const std::vector<Hydrostatics> hydro{hs};
    for (bool surge : {false, true}) {
      Eigen::MatrixXcd rao = Eigen::MatrixXcd::Zero(6, 1);
      rao(2, 0) = free_rao(2, 0);
      if (surge) rao(0, 0) = free_rao(0, 0);
      const DriftInput in{sol, rao, mass, hydro};
      const auto m = totals(method()->compute(in, 0)), n = totals(near_field()->compute(in, 0));
      std::printf(
          "translating hemisphere, %lld panels (surge %d) |xi1| %.3f |xi3| %.3f: Fz %.5f near %.5f Fx %.5f near %.5f\n",
          panels, surge, std::abs(rao(0, 0)), std::abs(rao(2, 0)), m.at(2) / (kRho * kG), n.at(2) / (kRho * kG),
          m.at(0) / (kRho * kG), n.at(0) / (kRho * kG));
      const double d = std::abs(m.at(2) - n.at(2));
      difference[std::make_pair(panels, surge)] = d;
      if (panels == 1500) {
        EXPECT_LT(d, 0.08 * std::abs(m.at(0))) << "surge " << surge;
      }
    }
  }
  for (bool surge : {false, true}) {
    const double coarse = difference.at(std::make_pair(600LL, surge)),
                 fine = difference.at(std::make_pair(1500LL, surge));
    EXPECT_LT(fine, 0.76 * coarse) << "surge " << surge;
  }
}

namespace {

// A freely floating body (no external forces): the RAO from the first-order
// solution, the body's mass matrix and hydrostatic restoring about `reference`.
FixedCase floating_case(const Mesh& mesh, const MassProperties& mp, const Vec3& reference, double omega,
                        const std::vector<double>& headings) {
  const FirstOrderFixture solver({body("free", mesh, reference)}, water(), green_function("deep_water"),
                                 FirstOrderOptions{true});
  FirstOrderSolution sol = solver.solve(omega, headings);
  const Hydrostatics hs = compute_hydrostatics(mesh, mp, kRho, kG, reference);
  BodyDynamics dyn;
  dyn.mass = hs.mass_matrix;
  dyn.restoring = hs.restoring;
  Eigen::MatrixXcd rao = solve_motions(sol.omega(), {dyn}, sol.added_mass(), sol.damping(), sol.excitation());
  return {std::move(sol), std::move(rao), {mp}, {hs}};
}

// The floating hemisphere of the brief: a = 1, m = rho (2/3) pi a^3, CoG
// (0, 0, -0.375 a), radii of gyration 0.5093, 0.5093, 0.6325 a; reference point the CoG.
MassProperties hemisphere_mass() {
  MassProperties mp;
  mp.mass = 2094.395;
  mp.cog = Vec3(0, 0, -0.375);
  mp.inertia = mp.mass * Vec3(0.5093 * 0.5093, 0.5093 * 0.5093, 0.6325 * 0.6325).asDiagonal();
  return mp;
}

const FixedCase& floating_hemisphere(long long panels, double ka) {
  static std::map<std::pair<long long, double>, std::unique_ptr<FixedCase>> cache;
  auto& c = cache[{panels, ka}];
  if (!c) {
    const MassProperties mp = hemisphere_mass();
    c = std::make_unique<FixedCase>(floating_case(generate_mesh("hemisphere", {{"radius", 1.0}, {"panels", panels}}),
                                                  mp, mp.cog, omega_of(ka, 1.0), {0.0}));
  }
  return *c;
}

// Half-ellipsoid x = a cos u, y = b sin u cos t, z = -c sin u sin t (u, t in
// [0, pi]); smooth everywhere, wall-sided at the waterline; nu x nt quads,
// triangles at the ends u = 0, pi; vertex order for normals into the fluid.
Mesh half_ellipsoid(double a, double b, double c, int nu, int nt) {
  auto point = [&](int i, int j) {
    const double u = std::numbers::pi * i / nu, t = std::numbers::pi * j / nt;
    const double su = i == nu ? 0.0 : std::sin(u), st = j == nt ? 0.0 : std::sin(t);  // exact zeros on y = 0, z = 0
    return Vec3(a * std::cos(u), b * su * std::cos(t), -c * su * st);
  };
  std::vector<std::array<Vec3, 4>> quads;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nt; ++j) {
      std::array<Vec3, 4> q = {point(i, j), point(i, j + 1), point(i + 1, j + 1), point(i + 1, j)};
      if (i == 0) q = {point(0, 0), point(1, j + 1), point(1, j), point(1, j)};
      if (i == nu - 1) q = {point(nu - 1, j), point(nu - 1, j + 1), point(nu, 0), point(nu, 0)};
      quads.push_back(q);
    }
  return Mesh::from_quads(quads);
}

}  // namespace

namespace {

void print_floating(const char* name, int panels, double k, const FixedCase& c, const Pair& p) {
  const double s = kRho * kG;
  std::printf(
      "%s %d panels k %.2f |xi1| %.3f |xi3| %.3f |alpha2| %.3f: Fz %.5f (near %.5f) My %.5f (near %.5f) |Fh| %.5f\n",
      name, panels, k, std::abs(c.rao(0, 0)), std::abs(c.rao(2, 0)), std::abs(c.rao(4, 0)), p.middle.at(2) / s,
      p.near.at(2) / s, p.middle.at(4) / s, p.near.at(4) / s, p.horizontal() / s);
}

int panels_of(const FixedCase& c) { return c.solution.geometry().panel_count(); }

}  // namespace

// Freely floating hemisphere (heave, surge and pitch, reference point at the
// CoG): Fz and My against near_field, which reaches the rotation terms by
// Newton's law with the mass matrix (its terms IV, V) where this plugin uses
// the fluid volume's change (eqs. 4-5) and no mass: independent routes. The
// body terms are large here (at ka = 1, near the pitch resonance, leaving out
// eqs. 4-5 changes Fz from 2.47 to -0.24 rho g a^2). Both methods carry the
// O(h) error of the first-order BEM; the differences measured on 1500 panels,
// as a fraction of the load scale S = max(|Fz|, |F_h|) (moments: of
// max(|My|, S a); in long waves F_h and My vanish, Fz does not), are Fz 0.13,
// 0.30, 0.83, 1.3, 1.7% and My 0.0, 0.0, 0.18, 1.3, 1.6% at ka = 0.3, 0.5, 1,
// 1.5, 2, and (where not ~0) fall from 600 panels by 0.52-0.65, My at ka = 1
// by 0.84 (h ratio 0.65: O(h); the long test below extrapolates them to
// <= 0.53%). Claim: 2.5% of S on 1500 panels (ka = 0.5 is left to the long test).
TEST(MiddleField, FloatingHemisphereVerticalAgreesWithNearField) {
  for (double ka : {0.3, 1.0, 1.5, 2.0}) {
    const FixedCase& c = floating_hemisphere(1500, ka);
    const Pair p = both(c, 0);
    print_floating("floating hemisphere", panels_of(c), ka, c, p);
    const double force_scale = std::max(std::abs(p.near.at(2)), p.horizontal());
    const double moment_scale = std::max(std::abs(p.near.at(4)), force_scale * 1.0);  // a = 1
    EXPECT_NEAR(p.middle.at(2), p.near.at(2), 0.025 * force_scale) << "ka " << ka;
    EXPECT_NEAR(p.middle.at(4), p.near.at(4), 0.025 * moment_scale) << "ka " << ka;
  }
}

// Mesh convergence of the comparison above (slow: HYDRA_LONG_TESTS). With both
// methods' errors O(h), the Richardson extrapolation of the difference,
// (d2 - r d1) / (1 - r) with r = sqrt(N1/N2), is the difference of the
// converged values: measured <= 0.53% of S (Fz), <= 0.2% (My), ka = 0.3 .. 2;
// claim 1%.
#ifdef HYDRA_LONG_TESTS  // cmake -DHYDRA_LONG_TESTS=ON (~30 s)
TEST(MiddleField, FloatingHemisphereVerticalConvergesWithNearField) {
  for (double ka : {0.3, 0.5, 1.0, 1.5, 2.0}) {
    const FixedCase& coarse = floating_hemisphere(600, ka);
    const FixedCase& fine = floating_hemisphere(1500, ka);
    const Pair p1 = both(coarse, 0), p2 = both(fine, 0);
    print_floating("floating hemisphere", panels_of(coarse), ka, coarse, p1);
    print_floating("floating hemisphere", panels_of(fine), ka, fine, p2);
    const double r = std::sqrt(static_cast<double>(panels_of(coarse)) / panels_of(fine));
    for (int dof : {2, 4}) {
      const double d1 = p1.middle.at(dof) - p1.near.at(dof), d2 = p2.middle.at(dof) - p2.near.at(dof);
      const double extrapolated = (d2 - r * d1) / (1 - r);
      const double force_scale = std::max(std::abs(p2.near.at(2)), p2.horizontal());
      const double scale = dof == 2 ? force_scale : std::max(std::abs(p2.near.at(4)), force_scale * 1.0);  // a = 1
      std::printf("  dof %d: difference %.5f -> %.5f, extrapolated %.5f (%.2f%% of S)\n", dof, d1 / (kRho * kG),
                  d2 / (kRho * kG), extrapolated / (kRho * kG), 100 * std::abs(extrapolated) / scale);
      EXPECT_LT(std::abs(extrapolated), 0.01 * scale) << "ka " << ka << " dof " << dof;
    }
  }
}
#endif

namespace {

// Freely floating slender half-ellipsoid, semi-axes 2.5 (x), 0.5, 0.5: smooth,
// so near_field's velocity-squared term converges like the rest (no edges);
// m = rho V, CoG (0, 0, -0.15) (GM_T = 0.15, GM_L = 4.7), inertia of a
// uniform ellipsoid m (b^2 + c^2, a^2 + c^2, a^2 + b^2) / 5; reference point the CoG.
constexpr double kEllA = 2.5, kEllB = 0.5, kEllC = 0.5;

const FixedCase& floating_ellipsoid(int nu, int nt, double k) {
  static std::map<std::tuple<int, int, double>, std::unique_ptr<FixedCase>> cache;
  auto& c = cache[{nu, nt, k}];
  if (!c) {
    MassProperties mp;
    mp.mass = kRho * 2.0 / 3.0 * std::numbers::pi * kEllA * kEllB * kEllC;
    mp.cog = Vec3(0, 0, -0.15);
    mp.inertia =
        mp.mass / 5 *
        Vec3(kEllB * kEllB + kEllC * kEllC, kEllA * kEllA + kEllC * kEllC, kEllA * kEllA + kEllB * kEllB).asDiagonal();
    c = std::make_unique<FixedCase>(
        floating_case(half_ellipsoid(kEllA, kEllB, kEllC, nu, nt), mp, mp.cog, std::sqrt(kG * k), {0.0}));
  }
  return *c;
}

}  // namespace

// The half-ellipsoid in head seas, where pitch matters: at k = 1.2 (pitch
// 0.56 rad per m of amplitude) leaving out eqs. 4-5 changes Fz by 0.046 and
// My by 0.033 (rho g units; |Fz| = 0.06, |My| = 0.02 here). Fz and My against
// near_field at k = 1.2, 1.8, 2.5 (kL = 6 .. 12.5) on 480 and 1280 panels.
// The scale is the body's: S = the largest max(|Fz|, |F_h|) over the three
// frequencies (Fz is a small difference of large parts at k = 1.2), moments
// max(|My|, S a), a = 2.5 the half-length. Measured on 1280 panels: |dFz| =
// 2.1, 3.9, 4.5% of S, |dMy| = 0.2, 0.3, 0.8%; both fall from 480 panels by
// 0.51-0.58 (h ratio 0.61: O(h), the BEM error of both; the long test below
// follows them to 2880 panels and extrapolates). Claims: on 1280 panels Fz
// within 6% and My within 2% of the scale, and each difference falls by at
// least 0.7 from 480 panels (the larger of the two differences: a vanishing
// coarse difference would make the ratio meaningless).
TEST(MiddleField, FloatingEllipsoidPitchAgreesWithNearField) {
  const std::vector<double> ks = {1.2, 1.8, 2.5};
  std::vector<Pair> coarse, fine;
  double scale = 0;
  for (double k : ks) {
    const FixedCase& c1 = floating_ellipsoid(40, 12, k);
    const FixedCase& c2 = floating_ellipsoid(64, 20, k);
    coarse.push_back(both(c1, 0));
    fine.push_back(both(c2, 0));
    print_floating("floating ellipsoid", panels_of(c1), k, c1, coarse.back());
    print_floating("floating ellipsoid", panels_of(c2), k, c2, fine.back());
    scale = std::max({scale, std::abs(fine.back().near.at(2)), fine.back().horizontal()});
  }
  for (std::size_t i = 0; i < ks.size(); ++i)
    for (int dof : {2, 4}) {
      const double tolerance = dof == 2 ? 0.06 * scale : 0.02 * std::max(std::abs(fine[i].near.at(4)), scale * kEllA);
      const double d1 = coarse[i].middle.at(dof) - coarse[i].near.at(dof),
                   d2 = fine[i].middle.at(dof) - fine[i].near.at(dof);
      std::printf("k %.1f dof %d: difference %.5f -> %.5f (ratio %.2f), tolerance %.5f [rho g]\n", ks[i], dof,
                  d1 / (kRho * kG), d2 / (kRho * kG), d2 / d1, tolerance / (kRho * kG));
      EXPECT_LT(std::abs(d2), tolerance) << "k " << ks[i] << " dof " << dof;
      EXPECT_LT(std::abs(d2), 0.7 * std::abs(d1)) << "k " << ks[i] << " dof " << dof;
    }
}

// Mesh convergence of the ellipsoid comparison (slow: HYDRA_LONG_TESTS):
// 1280 and 2880 panels (h ratio 0.67). The differences keep falling like h
// and their Richardson extrapolation (as for the hemisphere) is the
// difference of the converged values: claim 1.5% of S for Fz (measured
// <= 0.87%), 1% of the moment scale for My (measured <= 0.16%).
#ifdef HYDRA_LONG_TESTS  // cmake -DHYDRA_LONG_TESTS=ON (~40 s)
TEST(MiddleField, FloatingEllipsoidPitchConvergesWithNearField) {
  const std::vector<double> ks = {1.2, 1.8, 2.5};
  std::vector<Pair> coarse, fine;
  double scale = 0, r = 0;
  for (double k : ks) {
    const FixedCase& c1 = floating_ellipsoid(64, 20, k);
    const FixedCase& c2 = floating_ellipsoid(96, 30, k);
    coarse.push_back(both(c1, 0));
    fine.push_back(both(c2, 0));
    print_floating("floating ellipsoid", panels_of(c2), k, c2, fine.back());
    scale = std::max({scale, std::abs(fine.back().near.at(2)), fine.back().horizontal()});
    r = std::sqrt(static_cast<double>(panels_of(c1)) / panels_of(c2));
  }
  for (std::size_t i = 0; i < ks.size(); ++i)
    for (int dof : {2, 4}) {
      const double d1 = coarse[i].middle.at(dof) - coarse[i].near.at(dof),
                   d2 = fine[i].middle.at(dof) - fine[i].near.at(dof);
      const double extrapolated = (d2 - r * d1) / (1 - r);
      const double s = dof == 2 ? scale : std::max(std::abs(fine[i].near.at(4)), scale * kEllA);
      std::printf("k %.1f dof %d: difference %.5f -> %.5f, extrapolated %.5f (%.2f%% of S)\n", ks[i], dof,
                  d1 / (kRho * kG), d2 / (kRho * kG), extrapolated / (kRho * kG), 100 * std::abs(extrapolated) / s);
      EXPECT_LT(std::abs(extrapolated), (dof == 2 ? 0.015 : 0.01) * s) << "k " << ks[i] << " dof " << dof;
    }
}
#endif

// Conservation of momentum between two control surfaces for rotating bodies:
// the body terms (eqs. 3-5) do not depend on the control surface, the flux
// and the free-surface weight between R1 and R2 balance, so two radii differ
// by the surface quadrature error only. Floating hemisphere (1500 panels) at
// ka = 1, 1.5, R = 2a, 3a; half-ellipsoid (1280 panels) at k = 1.2, where
// the body terms matter most, R = 4, 6 (the default is 3.75). Bound 1% of the
// scale S of the tests above (the hemisphere's at its own ka, the
// ellipsoid's the largest over the frequencies, from k = 2.5); measured
// <= 0.2%. (Relative to the ellipsoid's own |Fz| = 0.056 rho g at k = 1.2
// the difference is 1.5%: theta-quadrature error at the ellipse's tips, where
// r_wl(theta) turns fast; with 20 intervals per wavelength and 6.4 x 20 R
// points round the cylinder, 512 and 768, the radii agree to 0.1% of it.)
TEST(MiddleField, FloatingVerticalIndependentOfControlSurfaceRadius) {
  struct Case {
    const char* name;
    const FixedCase* c;
    double r1, r2, a, scale;  // scale: 0 for max(|Fz|, |F_h|) of this case
  };
  const auto ellipsoid_largest = totals(method()->compute(floating_ellipsoid(64, 20, 2.5).input(), 0));
  const double ellipsoid_scale =
      std::max(std::abs(ellipsoid_largest.at(2)), std::hypot(ellipsoid_largest.at(0), ellipsoid_largest.at(1)));
  const std::vector<Case> cases = {
      {"hemisphere ka 1", &floating_hemisphere(1500, 1.0), 2.0, 3.0, 1.0, 0.0},
      {"hemisphere ka 1.5", &floating_hemisphere(1500, 1.5), 2.0, 3.0, 1.0, 0.0},
      {"ellipsoid k 1.2", &floating_ellipsoid(64, 20, 1.2), 4.0, 6.0, kEllA, ellipsoid_scale}};
  for (const auto& c : cases) {
    const auto f1 = totals(method({{"radius", c.r1}})->compute(c.c->input(), 0));
    const auto f2 = totals(method({{"radius", c.r2}})->compute(c.c->input(), 0));
    const double s = c.scale > 0 ? c.scale : std::max(std::abs(f1.at(2)), std::hypot(f1.at(0), f1.at(1)));
    const double ms = std::max(std::abs(f1.at(4)), s * c.a);
    std::printf("%s: Fz R=%.0f %.5f R=%.0f %.5f (%.3f%% of S); My %.5f %.5f (%.3f%%)\n", c.name, c.r1,
                f1.at(2) / (kRho * kG), c.r2, f2.at(2) / (kRho * kG), 100 * std::abs(f2.at(2) - f1.at(2)) / s,
                f1.at(4) / (kRho * kG), f2.at(4) / (kRho * kG), 100 * std::abs(f2.at(4) - f1.at(4)) / ms);
    EXPECT_NEAR(f2.at(2), f1.at(2), 0.01 * s) << c.name;
    EXPECT_NEAR(f2.at(3), f1.at(3), 0.01 * ms) << c.name;
    EXPECT_NEAR(f2.at(4), f1.at(4), 0.01 * ms) << c.name;
  }
}

// Oblique seas at the roll resonance: the half-ellipsoid above at k = 1.2 in
// waves from 110 deg rolls 6.3 rad per m of amplitude (sway 1.07, heave 1.05,
// pitch 0.43, yaw 0.26), so every product of the rotations (roll x pitch,
// roll x yaw, roll squared in the second-order rotation) enters Fz, Mx, My.
// near_field reaches them by Newton's law with the mass matrix, this plugin
// by the fluid volume's change with the motions only. Measured on 1280 panels
// (rho g units, S = max(|Fz|, |F_h|) = 7.08, moment scale S a = 17.7): Fz
// 7.084 against 7.120 (0.5% of S), Mx -0.164 and -0.157, My -0.557 and
// -0.556 (0.04% and 0.005% of S a), while near_field's rotation terms IV + V
// give My -0.997 (Mx 0: I_y = I_z and the reference point is the CoG).
// Claims: Fz within 1.5% of S, Mx and My within 0.5% of S a (0.09: a 9%
// error in near_field's rotation terms of My fails).
TEST(MiddleField, FloatingEllipsoidAtRollResonanceAgreesWithNearField) {
  MassProperties mp;
  mp.mass = kRho * 2.0 / 3.0 * std::numbers::pi * kEllA * kEllB * kEllC;
  mp.cog = Vec3(0, 0, -0.15);
  mp.inertia =
      mp.mass / 5 *
      Vec3(kEllB * kEllB + kEllC * kEllC, kEllA * kEllA + kEllC * kEllC, kEllA * kEllA + kEllB * kEllB).asDiagonal();
  const double beta = 110.0 * std::numbers::pi / 180;
  const FixedCase c =
      floating_case(half_ellipsoid(kEllA, kEllB, kEllC, 64, 20), mp, mp.cog, std::sqrt(kG * 1.2), {beta});
  ASSERT_GT(std::abs(c.rao(3, 0)), 5.0) << "the ellipsoid must be at its roll resonance";
  const Pair p = both(c, 0);
  print_floating("oblique ellipsoid", panels_of(c), 1.2, c, p);
  const double s = std::max(std::abs(p.near.at(2)), p.horizontal());
  std::map<int, double> rotation;  // near_field's terms IV + V
  for (const auto& v : near_field()->compute(c.input(), 0))
    if (v.term == "rotation_inertia" || v.term == "second_order_rotation") rotation[v.dof] += v.value / (kRho * kG);
  std::printf("  Mx %.5f (near %.5f); near_field IV + V: Mx %.3f, My %.3f [rho g]\n", p.middle.at(3) / (kRho * kG),
              p.near.at(3) / (kRho * kG), rotation[3], rotation[4]);
  EXPECT_NEAR(p.middle.at(2), p.near.at(2), 0.015 * s);
  EXPECT_NEAR(p.middle.at(3), p.near.at(3), 0.005 * s * kEllA);
  EXPECT_NEAR(p.middle.at(4), p.near.at(4), 0.005 * s * kEllA);
}

// A slender hull's elliptic control surface (shape: ellipse, semi-axes 1.5 x
// its half length and half beam) against the default circle (radius 1.5 x
// its half length): momentum is conserved in the fluid between them, so
// surge, sway and yaw (all the ellipse gives) agree up to the two
// quadratures' error, bounded by 1%
// of the load scale (a for the moments) as in the radius tests above (the same rules:
// spectral in t, 2-point Gauss on intervals of at most lambda / 10). The
// fixed half-ellipsoid 2.5 x 0.5 x 0.5 (480 panels: the BEM solution is the
// same for both) in head (0 deg) and oblique (45 deg) seas at k = 1.2 and
// 2.5 (kL = 6, 12.5), where sway and yaw are not zero. Measured on 1280
// panels: Fx, Fy, Mz within 0.1 % of each; on these 480 within 0.2 % of each (0.05 % of the scale).
TEST(MiddleField, EllipticControlSurfaceOfASlenderHullAgreesWithTheCircle) {
  const Mesh mesh = half_ellipsoid(kEllA, kEllB, kEllC, 40, 12);
  for (double k : {1.2, 2.5}) {
    const FixedCase c = fixed_case(mesh, Vec3::Zero(), std::sqrt(kG * k), {0.0, std::numbers::pi / 4});
    for (int heading : {0, 1}) {
      const auto circle = totals(method()->compute(c.input(), heading));
      const auto ellipse = totals(method({{"shape", std::string("ellipse")}})->compute(c.input(), heading));
      // The load scale: the largest force (Fz in head seas, 4 |F_h| here).
      const double scale = std::max(std::hypot(circle.at(0), circle.at(1)), std::abs(circle.at(2)));
      std::printf("k %.1f heading %d: circle Fx %.5f Fy %.5f Mz %.5f; ellipse %.5f %.5f %.5f\n", k, heading,
                  circle.at(0) / (kRho * kG), circle.at(1) / (kRho * kG), circle.at(5) / (kRho * kG),
                  ellipse.at(0) / (kRho * kG), ellipse.at(1) / (kRho * kG), ellipse.at(5) / (kRho * kG));
      for (int d : {0, 1, 5})
        EXPECT_NEAR(ellipse.at(d), circle.at(d), 0.01 * scale * (d < 3 ? 1.0 : kEllA))
            << "k " << k << " heading " << heading << " dof " << d;
      // Surge, sway and yaw only (middle_field.cpp: its vertical ones were unresolved on the KCS).
      for (int d : {2, 3, 4}) EXPECT_EQ(ellipse.count(d), 0u) << "dof " << d;
    }
  }
}

// shape: ellipse takes its semi-axes from the body: a radius with it is an input error.
TEST(MiddleField, EllipseWithARadiusIsAnInputError) {
  hydra::testing::expect_input_error(
      [] {
        method({{"shape", std::string("ellipse")}, {"radius", 3.0}});
      },
      {"'radius' is the circle's"});
}

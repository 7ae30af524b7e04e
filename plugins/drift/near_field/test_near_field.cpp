// Tests of the near_field drift plugin (direct pressure integration, Pinkster 1980).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <numbers>

#include "bem/motions.hpp"
#include "hydra/drift/drift_method.hpp"
#include "hydra/hydrostatics/hydrostatics.hpp"
#include "hydra/testing/errors.hpp"
#include "hydra/testing/first_order.hpp"
#include "hydra/testing/meshes.hpp"
#include "hydra/testing/plugins.hpp"
#include "hydra/util/log.hpp"

using namespace hydra;
using namespace hydra::testing;

namespace {

constexpr double kRho = 1000.0, kG = 9.81, kPi = std::numbers::pi;

std::shared_ptr<DriftMethod> near_field() { return drift_method("near_field"); }

// Havelock (1940) deep-water mean drift of a fixed vertical cylinder of
// infinite draft, heading 0 (formulas.md sec. 2, kh -> infinity):
//   Fx / (rho g A^2) = (1/k) sum_m |d_m - d_{m+1}|^2, d_m = J_m'(ka) / H_m'(ka).
// H^(2) = J - iY (outgoing for e^{+i omega t}) is the conjugate of H^(1) for a
// real argument, so d_m^(2) = conj(d_m^(1)) and the moduli agree.
double havelock_fx(double k, double a) {
  const double ka = k * a;
  auto dj = [&](int m) { return 0.5 * (std::cyl_bessel_j(m - 1, ka) - std::cyl_bessel_j(m + 1, ka)); };
  auto dy = [&](int m) { return 0.5 * (std::cyl_neumann(m - 1, ka) - std::cyl_neumann(m + 1, ka)); };
  // m = 0: J_0' = -J_1, Y_0' = -Y_1 (std's orders must be >= 0).
  auto d = [&](int m) {
    const double jp = m == 0 ? -std::cyl_bessel_j(1, ka) : dj(m);
    const double yp = m == 0 ? -std::cyl_neumann(1, ka) : dy(m);
    return std::complex<double>(jp, 0.0) / std::complex<double>(jp, -yp);
  };
  double sum = 0.0;
  for (int m = 0; m < static_cast<int>(ka) + 25; ++m) sum += std::norm(d(m) - d(m + 1));
  return kRho * kG * sum / k;
}

// Truncated vertical cylinder (radius a, draft T) meshed for drift: n_theta
// panels around, n_z rows on the side whose heights grow geometrically from
// h0 at the waterline (the drift integrands decay like e^{2kz}, so the panels
// belong near z = 0), n_r rings on the bottom (a triangle fan at the centre).
// Vertices anticlockwise seen from the fluid (mesh.hpp).
Mesh graded_cylinder(double a, double T, int n_theta, int n_z, double h0, int n_r) {
  double lo = 1.0, hi = 2.0;  // growth ratio q with h0 (q^n_z - 1) / (q - 1) = T, by bisection
  for (int it = 0; it < 200; ++it) {
    const double q = 0.5 * (lo + hi);
    (h0 * (std::pow(q, n_z) - 1) / (q - 1) > T ? hi : lo) = q;
  }
  std::vector<double> z = {0.0};
  for (int j = 0; j < n_z; ++j) z.push_back(z.back() - h0 * std::pow(lo, j));
  z.back() = -T;
  auto at = [&](double r, int i, double zz) {
    const double t = 2 * kPi * i / n_theta;
    return Vec3(r * std::cos(t), r * std::sin(t), zz);
  };
  std::vector<std::array<Vec3, 4>> quads;
  for (int i = 0; i < n_theta; ++i)
    for (int j = 0; j < n_z; ++j)
      quads.push_back({at(a, i, z[j]), at(a, i, z[j + 1]), at(a, i + 1, z[j + 1]), at(a, i + 1, z[j])});
  for (int i = 0; i < n_theta; ++i)
    for (int k = 0; k < n_r; ++k) {
      const double r0 = a * k / n_r, r1 = a * (k + 1) / n_r;
      if (k == 0)
        quads.push_back({Vec3(0, 0, -T), at(r1, i + 1, -T), at(r1, i, -T), at(r1, i, -T)});
      else
        quads.push_back({at(r0, i, -T), at(r0, i + 1, -T), at(r1, i + 1, -T), at(r1, i, -T)});
    }
  return Mesh::from_quads(quads);
}

using DriftTable = std::map<std::pair<std::string, int>, double>;  // (term, dof) -> value, body 0

DriftTable tabulate(const std::vector<DriftValue>& values, int body = 0) {
  DriftTable t;
  for (const auto& v : values)
    if (v.body == body) t[{v.term, v.dof}] = v.value;
  return t;
}

// Near-field drift of fixed bodies (zero RAO) at one frequency and heading.
DriftTable fixed_drift(const FirstOrderFixture& solver, double omega, double heading_rad) {
  const auto sol = solver.solve(omega, {heading_rad});
  const Eigen::MatrixXcd rao = Eigen::MatrixXcd::Zero(sol.radiation_count(), 1);
  const std::vector<MassProperties> mass(static_cast<std::size_t>(sol.body_count()));
  const std::vector<Hydrostatics> statics(static_cast<std::size_t>(sol.body_count()));
  return tabulate(near_field()->compute(DriftInput{sol, rao, mass, statics}, 0));
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

// Maruo (1960) far-field mean surge drift from the Kochin function of the
// total disturbance (no absorbed power): the scattered power per radian is
// (rho omega K / (8 pi)) |H|^2 (first_order.hpp), and Fx = (1/C) ∫ (cos b - cos t) dP
// (formulas.md sec. 3, C = omega / K), so Fx = (rho K^2 / (8 pi)) ∫ |H|^2 (cos b - cos t) dt.
double maruo_fx(const FirstOrderSolution& sol, const Eigen::MatrixXcd& rao, int h) {
  const int nt = 360;
  std::vector<double> th;
  for (int t = 0; t < nt; ++t) th.push_back(2 * kPi * t / nt);
  const Eigen::VectorXcd w = sol.total_weights(rao, h);
  Eigen::VectorXcd H = Eigen::VectorXcd::Zero(nt);
  for (int p = 0; p < sol.problem_count(); ++p)
    if (w[p] != 0.0) H += w[p] * sol.kochin(p, th);
  double sum = 0.0;
  for (int t = 0; t < nt; ++t) sum += std::norm(H[t]) * (std::cos(sol.headings()[h]) - std::cos(th[t]));
  const double K = sol.wavenumber();
  return kRho * K * K / (8 * kPi) * sum * 2 * kPi / nt;
}

struct Floating {
  Mesh mesh;
  MassProperties mass;
  Hydrostatics statics;
};

// Freely floating hemisphere a = 1: displaced mass, CoG at the centre of
// buoyancy (0, 0, -3a/8), solid-hemisphere inertia about the CoG (83/320 m a^2
// horizontal, 2/5 m a^2 vertical); GM = I_wp / V = 3/8 m > 0.
Floating hemisphere(long long panels) {
  Floating f;
  f.mesh = generate_mesh("hemisphere", {{"radius", 1.0}, {"panels", panels}});
  f.mass.mass = kRho * 2.0 / 3.0 * kPi;
  f.mass.cog = Vec3(0, 0, -0.375);
  f.mass.inertia = f.mass.mass * Vec3(83.0 / 320, 83.0 / 320, 0.4).asDiagonal();
  f.statics = compute_hydrostatics(f.mesh, f.mass, kRho, kG, f.mass.cog);
  return f;
}

// 1. Shared validation case: fixed cylinder a = 1, T = 6 (e^{-2kT} <= e^{-6}
// at ka >= 0.5: the bottom sees < 0.3% of the surface motion) against
// Havelock (1940). Near-field drift converges slowly (Pinkster 1980 ch. 4):
// the waterline potential is extrapolated from the first panel row and the
// velocity-squared term uses centroid velocities of the low-order source
// formulation, whose error is largest where the integrand lives (within
// 1/(2k) of z = 0). Graded meshes (graded_cylinder) put the panels there.
// Measured (1472 / 480 panels): ka 0.5: -0.94% / -2.09%; ka 1: -0.80% / -1.52%;
// ka 2: -4.47% / -7.78%, i.e. error ~ h^0.9 with the panel size h; the
// velocity-squared term carries it. Tolerances: 1.5% for ka <= 1 and 6% at
// ka = 2 on 1472 panels (the measured error plus the same margin as the
// decrease from 912 panels), and the error must shrink with the mesh.
TEST(NearField, FixedCylinderMatchesHavelock) {
  const std::vector<double> kas = {0.5, 1.0, 2.0}, tolerance = {0.015, 0.015, 0.06};
  struct Grid {
    int n_theta, n_z;
    double h0;
  };
  std::vector<std::vector<double>> errors;
  for (const Grid& grid : {Grid{32, 12, 0.12}, Grid{64, 20, 0.06}}) {
    const auto t0 = std::chrono::steady_clock::now();
    const Mesh m = graded_cylinder(1.0, 6.0, grid.n_theta, grid.n_z, grid.h0, 3);
    const FirstOrderFixture solver({body("cyl", m)}, water(), green_function("deep_water"), FirstOrderOptions{true});
    errors.emplace_back();
    for (double ka : kas) {
      const DriftTable t = fixed_drift(solver, std::sqrt(ka * kG), 0.0);
      const double ref = havelock_fx(ka, 1.0), e = t.at({"total", 0}) / ref - 1.0;
      errors.back().push_back(e);
      std::printf(
          "panels %4zu ka %.1f: Fx %.1f, Havelock %.1f N/m^2, error %+.2f%% (waterline %.1f, velocity^2 %.1f)\n",
          m.size(), ka, t.at({"total", 0}), ref, 100 * e, t.at({"waterline", 0}), t.at({"velocity_squared", 0}));
    }
    std::printf("  %zu panels: %.1f s for %zu frequencies\n", m.size(), seconds_since(t0), kas.size());
  }
  for (std::size_t i = 0; i < kas.size(); ++i) {
    EXPECT_LT(std::abs(errors[1][i]), tolerance[i]) << "ka " << kas[i];
    EXPECT_LT(std::abs(errors[1][i]), std::abs(errors[0][i])) << "ka " << kas[i] << ": no convergence";
  }
}

// 2. Fixed body: with a zero RAO the motion terms III-V vanish identically
// (every one is a product with xi or alpha); the cylinder's symmetry about
// y = 0 makes Fy, Mx and Mz zero to round-off (1e-9 of Fx); Fz is the finite
// mean (suction) force on the bottom and the waterline flare of the mesh.
TEST(NearField, FixedBodyHasOnlyWaterlineAndVelocityTerms) {
  const FirstOrderFixture solver({body("cyl", graded_cylinder(1.0, 2.0, 32, 12, 0.08, 3))}, water(),
                                 green_function("deep_water"), FirstOrderOptions{true});
  const DriftTable t = fixed_drift(solver, std::sqrt(kG), 0.0);
  for (int d = 0; d < 6; ++d)
    for (const char* term : {"motion_pressure_gradient", "rotation_inertia", "second_order_rotation"})
      EXPECT_EQ(t.at({term, d}), 0.0) << term << " dof " << d;
  const double fx = t.at({"total", 0});
  for (int d : {1, 3, 5}) EXPECT_LT(std::abs(t.at({"total", d})), 1e-9 * fx) << "dof " << d;
  EXPECT_TRUE(std::isfinite(t.at({"total", 2})));
  EXPECT_GT(std::abs(t.at({"total", 2})), 1e-3 * fx);
  for (int d = 0; d < 6; ++d)
    EXPECT_NEAR(t.at({"total", d}), t.at({"waterline", d}) + t.at({"velocity_squared", d}), 1e-9 * fx);
}

// 3. Short waves on a long wall-sided fixed barge (L 10, B 2, T 2) in beam
// seas (heading 90 deg onto the 10 m side): total reflection from a wall of
// projected breadth L gives Fy -> (1/2) rho g A^2 L (geometric optics;
// Faltinsen 1990, Sea Loads, eq. 5.40 with the reflected amplitude = A).
// At k = 4 (lambda = 1.57 m, 7.5 panels of 0.21 m per wavelength on 1496
// panels; e^{-2kT} = 1e-7) the finite length diffracts at the two ends, an
// O(1/sqrt(kL)) correction; 10% is the brief's claim. Fx and Mz vanish by symmetry
// about x = 0 up to the discretisation (the generator's mesh is symmetric).
// k ~ 3 is avoided: it lies on the barge's first irregular frequencies
// (interior Dirichlet modes k = pi sqrt((m/L)^2 + (n/B)^2) with n = 2), which a
// solver without a lid does not remove.
TEST(NearField, BargeInShortBeamWavesApproachesTotalReflection) {
  const Mesh m = generate_mesh("barge", {{"length", 10.0}, {"beam", 2.0}, {"draft", 2.0}, {"panels", 1500LL}});
  const FirstOrderFixture solver({body("barge", m)}, water(), green_function("deep_water"), FirstOrderOptions{true});
  const double k = 4.0, full = 0.5 * kRho * kG * 10.0;
  const DriftTable t = fixed_drift(solver, std::sqrt(k * kG), kPi / 2);
  std::printf("barge %zu panels k %.1f: Fy / (rho g L / 2) = %.3f\n", m.size(), k, t.at({"total", 1}) / full);
  EXPECT_NEAR(t.at({"total", 1}), full, 0.10 * full);
  EXPECT_LT(std::abs(t.at({"total", 0})), 1e-3 * full);
  EXPECT_LT(std::abs(t.at({"total", 5})), 1e-3 * full * 10.0);
}

// 4. Floating hemisphere in long waves (ka = 0.05), free in surge and heave
// (rotations held by stiff springs; the free hemisphere is test 6):
// the body follows the wave (heave RAO -> 1), nothing is reflected, and the
// mean drift vanishes like (ka)^3 or faster (Maruo's integral of the
// scattered power, formulas.md sec. 3): |Fx| < 1e-3 rho g a A^2 is the
// brief's bound, and each term (not only the sum) must be that small too.
TEST(NearField, FloatingHemisphereDriftVanishesInLongWaves) {
  const Floating f = hemisphere(800);
  const FirstOrderFixture solver({body("hemi", f.mesh, f.mass.cog)}, water(), green_function("deep_water"),
                                 FirstOrderOptions{true});
  const double omega = std::sqrt(0.05 * kG);
  const auto sol = solver.solve(omega, {0.0});
  Mat6 springs = Mat6::Zero();
  springs.diagonal() << 0, 1e12, 0, 1e12, 1e12, 1e12;
  const auto rao =
      solve_motions(omega, {BodyDynamics{f.statics.mass_matrix, f.statics.restoring, springs, Mat6::Zero(), false}},
                    sol.added_mass(), sol.damping(), sol.excitation());
  const DriftTable t = tabulate(near_field()->compute(DriftInput{sol, rao, {f.mass}, {f.statics}}, 0));
  std::printf("hemisphere ka 0.05: Fx %.2e N/m^2, heave RAO %.4f\n", t.at({"total", 0}), std::abs(rao(2, 0)));
  EXPECT_LT(std::abs(t.at({"total", 0})), 1e-3 * kRho * kG);
  for (const char* term : {"waterline", "velocity_squared", "motion_pressure_gradient", "rotation_inertia"})
    EXPECT_LT(std::abs(t.at({term, 0})), 1e-3 * kRho * kG) << term;
}

// 5. Moving body against the far field: the hemisphere free in surge and heave
// only (stiff springs, no damping, on sway, roll, pitch, yaw: no power is
// absorbed, so Maruo's formula holds). This fixes the sign of term III (the
// opposite sign misses by a factor 4) and tests the waterline term with
// relative motion. The terms cancel to 1/3 of the largest, so the 400-panel
// discretisation error of each (~2%) becomes ~7% of the sum (measured 1.6%
// at ka = 0.5, 7% at 0.92): 10%.
TEST(NearField, SurgeHeaveHemisphereMatchesFarField) {
  const Floating f = hemisphere(400);
  const FirstOrderFixture solver({body("hemi", f.mesh, f.mass.cog)}, water(), green_function("deep_water"),
                                 FirstOrderOptions{true});
  Mat6 springs = Mat6::Zero();
  springs.diagonal() << 0, 1e12, 0, 1e12, 1e12, 1e12;
  for (double ka : {0.5, 0.92}) {
    const double omega = std::sqrt(ka * kG);
    const auto sol = solver.solve(omega, {0.0});
    const auto rao =
        solve_motions(omega, {BodyDynamics{f.statics.mass_matrix, f.statics.restoring, springs, Mat6::Zero(), false}},
                      sol.added_mass(), sol.damping(), sol.excitation());
    const DriftTable t = tabulate(near_field()->compute(DriftInput{sol, rao, {f.mass}, {f.statics}}, 0));
    const double far = maruo_fx(sol, rao, 0);
    std::printf("surge+heave hemisphere ka %.2f: near %.2f, far %.2f N/m^2\n", ka, t.at({"total", 0}), far);
    EXPECT_NEAR(t.at({"total", 0}), far, 0.10 * std::abs(far)) << "ka " << ka;
  }
}

// The far-field constant of maruo_fx (used above) against Havelock: the
// Kochin route is independent of the near-field terms; 3% on 480 panels.
TEST(NearField, MaruoReferenceMatchesHavelock) {
  const FirstOrderFixture solver({body("cyl", graded_cylinder(1.0, 6.0, 32, 12, 0.12, 3))}, water(),
                                 green_function("deep_water"));
  const auto sol = solver.solve(std::sqrt(kG), {0.0});
  EXPECT_NEAR(maruo_fx(sol, Eigen::MatrixXcd::Zero(6, 1), 0), havelock_fx(1.0, 1.0), 0.03 * havelock_fx(1.0, 1.0));
}

// 6. Freely floating hemisphere (all six dofs free, no external forces, so no
// power is absorbed and Maruo's far-field formula holds) against the far field
// (maruo_fx, test above). The body pitches (0.64 rad/m at ka 0.5, 2 rad/m at
// 0.9 and 1.5), so every rotation term is exercised. While the rotating
// displacement alpha x x was formed with Eigen's cross(), which returns
// conj(a x b) for complex scalars, near_field gave 128 N/m^2 against 2.6 at
// ka 0.5. The terms cancel: at ka 0.5 the drift is 1/16 of its largest term
// (III, -43 N/m^2, against IV, +41), so there the error is measured against
// that cancellation scale S = max_t |term_t|, elsewhere against |far|.
// Measured (400 / 800 panels; far_field plugin 1600 / 3200 in brackets):
//   ka 0.5: 2.2 / 1.9% of S (1.1 / 0.9%);
//   ka 0.9: 1.4 / 2.4% of far (1.9 / 1.8%: here far's own mesh error, 4% from
//           400 to 3200 panels, is as large: both converge to ~805 N/m^2 by
//           Richardson extrapolation in the panel size h);
//   ka 1.5: 7.5 / 4.9% of far (2.8 / 1.8%), error ~ h as for the fixed
//           cylinder (test 1), extrapolating to 0.7%.
// Tolerances on 800 panels: the measured error plus about the 400 -> 800
// decrease as margin: 3% of S, 4% and 7% of far; and at ka 0.5 and 1.5 the
// error must shrink from 400 panels.
TEST(NearField, FreelyFloatingHemisphereMatchesFarField) {
  struct Case {
    double ka, tolerance;
    bool against_terms;  // error relative to S (cancellation) instead of |far|
    bool must_shrink;
  };
  const std::vector<Case> cases = {{0.5, 0.03, true, true}, {0.9, 0.04, false, false}, {1.5, 0.07, false, true}};
  std::vector<std::vector<double>> errors;
  for (long long panels : {400LL, 800LL}) {
    const Floating f = hemisphere(panels);
    const FirstOrderFixture solver({body("hemi", f.mesh, f.mass.cog)}, water(), green_function("deep_water"),
                                   FirstOrderOptions{true});
    errors.emplace_back();
    for (const Case& c : cases) {
      const double omega = std::sqrt(c.ka * kG);
      const auto sol = solver.solve(omega, {0.0});
      const auto rao = solve_motions(
          omega, {BodyDynamics{f.statics.mass_matrix, f.statics.restoring, Mat6::Zero(), Mat6::Zero(), false}},
          sol.added_mass(), sol.damping(), sol.excitation());
      ASSERT_GT(std::abs(rao(4, 0)), 0.5) << "the hemisphere must pitch";
      const DriftTable t = tabulate(near_field()->compute(DriftInput{sol, rao, {f.mass}, {f.statics}}, 0));
      const double far = maruo_fx(sol, rao, 0), near = t.at({"total", 0});
      double terms = 0.0;
      for (const char* term :
           {"waterline", "velocity_squared", "motion_pressure_gradient", "rotation_inertia", "second_order_rotation"})
        terms = std::max(terms, std::abs(t.at({term, 0})));
      errors.back().push_back((near - far) / (c.against_terms ? terms : std::abs(far)));
      std::printf(
          "floating hemisphere %lld panels ka %.1f: pitch %.2f rad/m, near %.2f, far %.2f N/m^2, "
          "error %+.2f%% of %s (waterline %.1f, v^2 %.1f, III %.1f, IV %.1f, V %.1f)\n",
          panels, c.ka, std::abs(rao(4, 0)), near, far, 100 * errors.back().back(), c.against_terms ? "S" : "far",
          t.at({"waterline", 0}), t.at({"velocity_squared", 0}), t.at({"motion_pressure_gradient", 0}),
          t.at({"rotation_inertia", 0}), t.at({"second_order_rotation", 0}));
    }
  }
  for (std::size_t i = 0; i < cases.size(); ++i) {
    EXPECT_LT(std::abs(errors[1][i]), cases[i].tolerance) << "ka " << cases[i].ka;
    if (cases[i].must_shrink) {
      EXPECT_LT(std::abs(errors[1][i]), std::abs(errors[0][i])) << "ka " << cases[i].ka << ": no convergence";
    }
  }
}

// A moored hemisphere: the hemisphere above on a horizontal spring k = 2e4
// N/m attached 0.5 a below its CoG (K11 = k, K15 = K51 = -0.5 k, K55 =
// 0.25 k about the CoG) with dampers in surge, heave and pitch (B11 = 3e3,
// B33 = 5e3 N s/m, B55 = 500 N m s): the external forces are as large as the
// hydrodynamic ones (at ka 0.9, omega B33 = 1.5e4 N/m against rho g A_wp =
// 3.1e4), and the dampers absorb power, which dominates the drift (4255 N/m^2
// at ka 0.5 against 2.6 for the free body). Newton's law gives the fluid
// force as the inertia force minus the external one, which term VI
// (rotation_external) books; the far-field surge drift knows nothing of the
// mass or the moorings, only of the motions, and middle_field's Fz and My
// only of the motions and the fluid volume. Measured on 800 panels (ka 0.5,
// 0.9, 1.5): near - far = +1.4%, +2.6%, +2.5% of |far| (without term VI,
// -1571, -292, +262 N/m^2, it would be +38%, +8.9%, -2.5%); near - middle:
// Fz 2.0, 3.0, 2.4% of S = max(|Fz|, |F_h|), My 0.9, 1.0, 2.2% of max(|My|,
// S a) (term VI: Fz -6245, -2078, -760, My 7026, 2789, 547). Tolerance 4%
// of those scales: the free hemisphere's at ka 0.9 on this mesh (its
// near - middle differences on 1500 panels, <= 1.7%, grow like h).
// Another drift plugin's "total" values by dof, heading 0.
std::map<int, double> drift_of(const char* name, const DriftInput& input) {
  const auto method = drift_method(name);
  std::map<int, double> out;
  for (const DriftValue& v : method->compute(input, 0))
    if (v.term == "total") out[v.dof] = v.value;
  return out;
}

TEST(NearField, MooredHemisphereAgreesWithFarAndMiddleField) {
  const Floating f = hemisphere(800);
  const FirstOrderFixture solver({body("hemi", f.mesh, f.mass.cog)}, water(), green_function("deep_water"),
                                 FirstOrderOptions{true});
  const double k = 2e4, zp = -0.5;
  ExternalForces moorings;
  moorings.stiffness(0, 0) = k;
  moorings.stiffness(0, 4) = moorings.stiffness(4, 0) = k * zp;
  moorings.stiffness(4, 4) = k * zp * zp;
  moorings.damping.diagonal() << 3e3, 0, 5e3, 0, 500, 0;
  for (double ka : {0.5, 0.9, 1.5}) {
    const double omega = std::sqrt(ka * kG);
    const auto sol = solver.solve(omega, {0.0});
    const auto rao = solve_motions(
        omega, {BodyDynamics{f.statics.mass_matrix, f.statics.restoring, moorings.stiffness, moorings.damping, false}},
        sol.added_mass(), sol.damping(), sol.excitation());
    const DriftTable t = tabulate(near_field()->compute(DriftInput{sol, rao, {f.mass}, {f.statics}, {moorings}}, 0));
    // far_field keeps the interference term (Re H(beta)), unlike maruo_fx: it
    // holds when the dampers absorb power.
    const DriftInput input{sol, rao, {f.mass}, {f.statics}, {moorings}};
    const double far = drift_of("far_field", input).at(0), near = t.at({"total", 0});
    const auto middle = drift_of("middle_field", input);
    std::printf("  Fz near %.2f middle %.2f, My near %.2f middle %.2f; rotation_external Fz %.2f My %.2f\n",
                t.at({"total", 2}), middle.at(2), t.at({"total", 4}), middle.at(4), t.at({"rotation_external", 2}),
                t.at({"rotation_external", 4}));
    std::printf(
        "moored hemisphere ka %.1f: surge %.3f heave %.3f pitch %.3f, near %.2f, far %.2f N/m^2, "
        "error %+.2f%%, rotation_external %.2f\n",
        ka, std::abs(rao(0, 0)), std::abs(rao(2, 0)), std::abs(rao(4, 0)), near, far,
        100 * (near - far) / std::abs(far), t.at({"rotation_external", 0}));
    EXPECT_LT(std::abs(near - far), 0.04 * std::abs(far)) << "ka " << ka;
    const double force_scale = std::max(std::abs(t.at({"total", 2})), std::hypot(near, t.at({"total", 1})));
    const double moment_scale = std::max(std::abs(t.at({"total", 4})), force_scale * 1.0);  // a = 1
    EXPECT_NEAR(t.at({"total", 2}), middle.at(2), 0.04 * force_scale) << "ka " << ka;
    EXPECT_NEAR(t.at({"total", 4}), middle.at(4), 0.04 * moment_scale) << "ka " << ka;
  }
}

// 7. The reference point only fixes the mean position. The same first-order
// motion described about the CoG r and about r' = (0.3, 0, 0) (xi' = xi +
// alpha x (r' - r), same alpha; the radiation potentials about r' are exact
// linear combinations of those about r) gives bodies whose mean positions
// differ by the uniform translation d = <H> (r' - r) of the quadratic rotation
// H x = (1/2) alpha x (alpha x x). So F_x and F_y must agree to round-off, and
// F_z(r) - F_z(r') = -rho g A_wp d_3, the hydrostatic force of that mean
// heave, with <H> y = (1/4) Re{conj(alpha) (alpha . y) - |alpha|^2 y}
// (a x (b x c) = b (a . c) - c (a . b)), A_wp = -∫ n_z dS over the mesh; and
// the moments about a common point O = 0 differ by d x F0, the buoyancy
// F0 = rho g ∫ z n dS moved by d (the force -rho g A_wp d_3 at the
// waterplane centroid, here O, has no moment about O). This
// is sharp against phase errors in the rotation terms: with the former
// conjugated alpha x x the two F_x were 29283 and 72731 N/m^2. Tolerance 1e-8
// of |F_z|: round-off of the two LU solves and of the panel sums.
TEST(NearField, ReferencePointOnlyShiftsTheMeanPosition) {
  const Floating f = hemisphere(400);
  const Vec3 r = f.mass.cog, r2(0.3, 0.0, 0.0);
  const double omega = std::sqrt(0.9 * kG);
  const FirstOrderFixture s1({body("hemi", f.mesh, r)}, water(), green_function("deep_water"), FirstOrderOptions{true});
  const FirstOrderFixture s2({body("hemi", f.mesh, r2)}, water(), green_function("deep_water"),
                             FirstOrderOptions{true});
  const auto sol1 = s1.solve(omega, {0.0}), sol2 = s2.solve(omega, {0.0});
  const Eigen::MatrixXcd rao1 = solve_motions(
      omega, {BodyDynamics{f.statics.mass_matrix, f.statics.restoring, Mat6::Zero(), Mat6::Zero(), false}},
      sol1.added_mass(), sol1.damping(), sol1.excitation());
  const Eigen::Vector3cd xi = rao1.block(0, 0, 3, 1), alpha = rao1.block(3, 0, 3, 1);
  const Eigen::Vector3cd delta = (r2 - r).cast<std::complex<double>>();
  const Eigen::Vector3cd shift(alpha.y() * delta.z() - alpha.z() * delta.y(),
                               alpha.z() * delta.x() - alpha.x() * delta.z(),
                               alpha.x() * delta.y() - alpha.y() * delta.x());  // alpha x (r' - r), bilinear
  Eigen::MatrixXcd rao2 = rao1;
  rao2.block(0, 0, 3, 1) = xi + shift;
  const Hydrostatics statics2 = compute_hydrostatics(f.mesh, f.mass, kRho, kG, r2);
  const DriftTable t1 = tabulate(near_field()->compute(DriftInput{sol1, rao1, {f.mass}, {f.statics}}, 0));
  const DriftTable t2 = tabulate(near_field()->compute(DriftInput{sol2, rao2, {f.mass}, {statics2}}, 0));
  const Vec3 d = 0.25 * (alpha.conjugate() * (alpha.transpose() * delta)(0) - alpha.squaredNorm() * delta).real();
  double a_wp = 0.0;
  Vec3 f0 = Vec3::Zero();
  for (const auto& p : sol1.geometry().panels) {
    a_wp -= p.normal.z() * p.area;
    f0 += kRho * kG * p.centroid.z() * p.normal * p.area;
  }
  const double fz_shift = -kRho * kG * a_wp * d.z(), fz = std::abs(t1.at({"total", 2}));
  auto moment_about_origin = [](const DriftTable& t, const Vec3& ref) {
    const Vec3 F(t.at({"total", 0}), t.at({"total", 1}), t.at({"total", 2}));
    return Vec3(Vec3(t.at({"total", 3}), t.at({"total", 4}), t.at({"total", 5})) + ref.cross(F));
  };
  const Vec3 moment_shift = moment_about_origin(t1, r) - moment_about_origin(t2, r2), predicted = d.cross(f0);
  std::printf("reference point: Fx %.4f / %.4f, Fz %.2f / %.2f N/m^2, predicted Fz shift %.2f (A_wp %.4f)\n",
              t1.at({"total", 0}), t2.at({"total", 0}), t1.at({"total", 2}), t2.at({"total", 2}), fz_shift, a_wp);
  EXPECT_NEAR(t1.at({"total", 0}), t2.at({"total", 0}), 1e-8 * fz);
  EXPECT_NEAR(t1.at({"total", 1}), t2.at({"total", 1}), 1e-8 * fz);
  EXPECT_NEAR(t1.at({"total", 2}) - t2.at({"total", 2}), fz_shift, 1e-8 * fz);
  std::printf("  moment about O: shift My %.2f N m/m^2, predicted d x F0 %.2f\n", moment_shift.y(), predicted.y());
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(moment_shift[c], predicted[c], 1e-8 * fz) << "moment " << c;
}

// 9. Sharp convex edges (where the velocity-squared term converges very
// slowly) are reported once per geometry, naming the body; smooth hulls and
// the concave-free hemisphere are not. The barge's 8 edge lines (4 at the
// bottom, 4 vertical corners) are reported, its free waterline edges are not.
TEST(NearField, WarnsOnceAboutSharpEdges) {
  std::vector<std::string> warnings;
  const auto previous = log::set_sink([&](log::Level level, const std::string& m) {
    if (level == log::Level::warning) warnings.push_back(m);
  });
  const Mesh barge = generate_mesh("barge", {{"length", 2.0}, {"beam", 1.0}, {"draft", 0.5}, {"panels", 200LL}});
  const FirstOrderFixture sharp({body("pontoon", barge)}, water(), green_function("deep_water"),
                                FirstOrderOptions{true});
  const auto method = near_field();
  for (double omega : {2.0, 3.0}) {
    const auto sol = sharp.solve(omega, {0.0});
    const Eigen::MatrixXcd rao = Eigen::MatrixXcd::Zero(sol.radiation_count(), 1);
    const std::vector<MassProperties> mass(1);
    const std::vector<Hydrostatics> statics(1);
    method->compute(DriftInput{sol, rao, mass, statics}, 0);
  }
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("'pontoon'"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("90 deg"), std::string::npos) << warnings[0];
  // Every panel edge on the 8 lines: count them from the generator's grid.
  std::size_t edge_count = 0;
  for (const auto& p : barge.panels())
    for (int k = 0; k < p.vertex_count; ++k) {
      const Vec3 &a = p.vertices[k], &b = p.vertices[(k + 1) % p.vertex_count];
      const bool bottom_edge =
          a.z() == -0.5 && b.z() == -0.5 &&
          ((std::abs(a.x()) == 1.0 && std::abs(b.x()) == 1.0) || (std::abs(a.y()) == 0.5 && std::abs(b.y()) == 0.5));
      const bool corner = std::abs(a.x()) == 1.0 && std::abs(b.x()) == 1.0 && std::abs(a.y()) == 0.5 &&
                          std::abs(b.y()) == 0.5 && a.x() == b.x() && a.y() == b.y();
      if (bottom_edge || corner) ++edge_count;
    }
  EXPECT_NE(warnings[0].find(" " + std::to_string(edge_count / 2) + " panel edges"), std::string::npos)
      << warnings[0] << " (expected " << edge_count / 2 << ")";

  warnings.clear();
  for (const char* smooth : {"hemisphere", "ellipsoid"}) {
    const FirstOrderFixture solver({body(smooth, generate_mesh(smooth, {{"panels", 300LL}}))}, water(),
                                   green_function("deep_water"), FirstOrderOptions{true});
    const auto sol = solver.solve(2.0, {0.0});
    const Eigen::MatrixXcd rao = Eigen::MatrixXcd::Zero(sol.radiation_count(), 1);
    const std::vector<MassProperties> mass(1);
    const std::vector<Hydrostatics> statics(1);
    near_field()->compute(DriftInput{sol, rao, mass, statics}, 0);
  }
  EXPECT_TRUE(warnings.empty()) << warnings.front();
  log::set_sink(previous);
}

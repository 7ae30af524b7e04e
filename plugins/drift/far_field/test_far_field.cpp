// Tests of the far_field drift plugin (Maruo 1960 / Newman 1967 far-field
// momentum balance, far_field.cpp eqs. 4-6), loaded through the registry.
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

using namespace hydra;
using namespace hydra::testing;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRho = 1000.0, kG = 9.81;

// directions = 0: automatic (the default).
std::shared_ptr<DriftMethod> far_field(long long directions = 0) {
  return drift_method("far_field", {{"directions", directions}});
}

struct Drift {
  double fx = 0, fy = 0, mz = 0;
};

Drift drift(const FirstOrderSolution& s, const Eigen::MatrixXcd& rao, int heading, long long directions = 0) {
  const std::vector<MassProperties> mass;
  const std::vector<Hydrostatics> statics;
  Drift d;
  for (const DriftValue& v : far_field(directions)->compute(DriftInput{s, rao, mass, statics}, heading)) {
    EXPECT_EQ(v.term, "total");
    EXPECT_EQ(v.body, 0);
    (v.dof == 0 ? d.fx : v.dof == 1 ? d.fy : d.mz) = v.value;
  }
  return d;
}

Eigen::MatrixXcd fixed(const FirstOrderSolution& s) {
  return Eigen::MatrixXcd::Zero(s.radiation_count(), static_cast<Eigen::Index>(s.headings().size()));
}

double omega_for(double ka, double a = 1.0) { return std::sqrt(ka / a * kG); }

// Havelock (1940): deep-water mean drift on a fixed vertical cylinder of
// infinite draft, per unit amplitude squared (formulas.md Sec. 2, kh -> inf):
//   Fx = (rho g / k) sum_{m>=0} |d_m - d_{m+1}|^2,  d_m = J_m'(ka) / H_m'(ka).
// |d_m - d_{m+1}| is the same for H^(1) and H^(2) = conj(H^(1)) (d -> conj d).
double havelock(double ka, double a = 1.0) {
  auto d = [ka](int m) {
    auto jp = [ka](int n) {
      return n == 0 ? -std::cyl_bessel_j(1.0, ka)
                    : 0.5 * (std::cyl_bessel_j(n - 1.0, ka) - std::cyl_bessel_j(n + 1.0, ka));
    };
    auto yp = [ka](int n) {
      return n == 0 ? -std::cyl_neumann(1.0, ka)
                    : 0.5 * (std::cyl_neumann(n - 1.0, ka) - std::cyl_neumann(n + 1.0, ka));
    };
    return jp(m) / std::complex<double>(jp(m), -yp(m));
  };
  double sum = 0.0;
  for (int m = 0; m < static_cast<int>(ka) + 30; ++m) sum += std::norm(d(m) - d(m + 1));
  return kRho * kG / (ka / a) * sum;
}

// Energy form of the far-field drift (formulas.md Sec. 3, n = 1/2), from the
// Kochin function H of the total disturbance: dP/dtheta = (rho omega K / (8 pi)) |H|^2
// (first_order.hpp), F = (1/C) ∫ (k_beta - k_theta) dP, C = omega / K.
struct EnergyForm {
  double fx, fy, scattered_power;
};
EnergyForm energy_form(const FirstOrderSolution& s, const Eigen::MatrixXcd& rao, int h) {
  const int n = 360;
  std::vector<double> t;
  for (int j = 0; j < n; ++j) t.push_back(2 * kPi * j / n);
  const Eigen::VectorXcd w = s.total_weights(rao, h);
  Eigen::VectorXcd H = Eigen::VectorXcd::Zero(n);
  for (int p = 0; p < s.problem_count(); ++p) H += w[p] * s.kochin(p, t);
  const double beta = s.headings()[static_cast<std::size_t>(h)], K = s.wavenumber(), omega = s.omega();
  double fx = 0, fy = 0, power = 0;
  for (int j = 0; j < n; ++j) {
    const double dp = kRho * omega * K / (8 * kPi) * std::norm(H[j]) * 2 * kPi / n;
    power += dp;
    fx += (std::cos(beta) - std::cos(t[j])) * dp * K / omega;
    fy += (std::sin(beta) - std::sin(t[j])) * dp * K / omega;
  }
  return {fx, fy, power};
}

Mesh deep_cylinder(long long panels) {
  return generate_mesh("cylinder", {{"radius", 1.0}, {"draft", 6.0}, {"panels", panels}});
}

}  // namespace

TEST(FarField, DescribesItself) {
  const struct { const PluginDescriptor& descriptor; } p{plugin_descriptor("far_field")};
  EXPECT_EQ(p.descriptor.version, "1.1.0");
  ASSERT_EQ(p.descriptor.params.size(), 2u);
  EXPECT_EQ(p.descriptor.params[0].name, "directions");
  EXPECT_EQ(p.descriptor.params[1].name, "kochin");
  // The source solution only for the sources' Kochin function.
  EXPECT_FALSE(far_field()->needs_velocities());
  EXPECT_TRUE(drift_method("far_field", {{"kochin", std::string("sources")}})->needs_velocities());
}

// 1. Shared validation case: fixed cylinder a = 1, T = 6 (e^{-2kT} <= e^{-6}
// makes the finite draft invisible for ka >= 0.5), heading 0, against
// Havelock's infinite-draft result. The error is the panel discretisation and
// falls like 1/N (measured: 600 -> 1500 panels divides it by 2.2-2.4, against
// 2.5 for 1/N): -1.8, -1.6, -6.6% on 600 and -0.9, -0.7, -2.8% on 1500 panels
// at ka = 0.5, 1, 2, so 3% on 1500 panels. The Richardson extrapolation
// N -> infinity of the two meshes removes the 1/N term and agrees with
// Havelock within 0.35%: 1% bounds what is left (higher orders in 1/N).
// Fy = Mz = 0 by the mirror symmetry about y = 0 (1e-6 of Fx: round-off).
TEST(FarField, FixedDeepCylinderMatchesHavelock) {
  const std::vector<double> kas = {0.5, 1.0, 2.0};
  std::map<long long, std::vector<double>> fx;
  for (long long panels : {600LL, 1500LL}) {
    const FirstOrderFixture solver({body("cyl", deep_cylinder(panels))}, water(), green_function("deep_water"));
    for (double ka : kas) {
      const auto s = solver.solve(omega_for(ka), {0.0});
      const Drift d = drift(s, fixed(s), 0);
      const double ref = havelock(ka);
      std::printf("panels %lld ka %.1f: Fx/(rho g a) %.5f Havelock %.5f error %+.3f%%  Fy/Fx %.1e Mz/Fx %.1e\n", panels,
                  ka, d.fx / (kRho * kG), ref / (kRho * kG), 100 * (d.fx / ref - 1), d.fy / ref, d.mz / ref);
      fx[panels].push_back(d.fx);
      EXPECT_LT(std::abs(d.fy), 1e-6 * ref);
      EXPECT_LT(std::abs(d.mz), 1e-6 * ref);
    }
  }
  for (std::size_t i = 0; i < kas.size(); ++i) {
    const double ref = havelock(kas[i]), coarse = fx[600][i], fine = fx[1500][i];
    const double extrapolated = (2.5 * fine - coarse) / 1.5;  // error ~ c / N
    std::printf("ka %.1f: Richardson-extrapolated error %+.3f%%\n", kas[i], 100 * (extrapolated / ref - 1));
    EXPECT_LT(std::abs(fine / ref - 1), 0.03) << "ka " << kas[i];
    EXPECT_LT(std::abs(fine - ref), std::abs(coarse - ref)) << "ka " << kas[i];
    EXPECT_LT(std::abs(extrapolated / ref - 1), 0.01) << "ka " << kas[i];
  }
}

// 2. The interference term's constant, through the optical theorem: a fixed
// body absorbs no power, so the full formula (eq. 4-5 with the incident x
// disturbance term (rho omega / 2) Re H(beta)) must equal the energy form
// (1/C) ∫ (cos beta - cos theta) dP (formulas.md Sec. 3), computed here
// independently from the Kochin functions. The two differ only by how well the
// discrete solution conserves energy, the same discretisation error as
// damping vs radiated flux (1% in tests/physics/test_identities.cpp): within
// 1% of the scattered-power force scale P/C. A wrong constant (factor 2, sign)
// would be off by 100%.
TEST(FarField, InterferenceTermSatisfiesTheOpticalTheoremForAFixedBody) {
  const Mesh barge = generate_mesh("barge", {{"length", 2.0}, {"beam", 1.0}, {"draft", 0.5}, {"panels", 800LL}});
  const FirstOrderFixture solver({body("barge", barge)}, water(), green_function("deep_water"));
  for (double omega : {2.0, 3.5, 5.0}) {
    const auto s = solver.solve(omega, {0.0, kPi / 6, kPi / 2});
    for (int h = 0; h < 3; ++h) {
      const Drift d = drift(s, fixed(s), h);
      const EnergyForm e = energy_form(s, fixed(s), h);
      const double scale = e.scattered_power * s.wavenumber() / omega;
      std::printf("omega %.1f beta %3.0f: Fx %.4f energy form %.4f  Fy %.4f energy form %.4f [rho g]\n", omega,
                  s.headings()[h] * 180 / kPi, d.fx / (kRho * kG), e.fx / (kRho * kG), d.fy / (kRho * kG),
                  e.fy / (kRho * kG));
      EXPECT_NEAR(d.fx, e.fx, 0.01 * scale) << "omega " << omega << " heading " << h;
      EXPECT_NEAR(d.fy, e.fy, 0.01 * scale) << "omega " << omega << " heading " << h;
    }
  }
}

// 2b. With absorption the optical theorem no longer holds and only the
// interference term keeps the balance: a floating hemisphere with an external
// heave damper b extracts P_abs = (1/2) b omega^2 |xi_3|^2, and momentum
// conservation gives F_full - F_energy = cos(beta) P_abs / C, C = omega / K
// (the incident wave loses P_s + P_abs, not P_s). Discretisation as in test 2:
// 1% of (P_s + P_abs) / C.
TEST(FarField, InterferenceTermAccountsForAbsorbedPower) {
  const double a = 1.0, V = 2.0 / 3.0 * kPi;
  const Mesh m = generate_mesh("hemisphere", {{"radius", a}, {"panels", 800LL}});
  MassProperties mp;
  mp.mass = kRho * V;
  mp.cog = Vec3(0, 0, -0.2);
  mp.inertia = mp.mass * Vec3(0.26, 0.26, 0.4).asDiagonal();
  const Hydrostatics hs = compute_hydrostatics(m, mp, kRho, kG, mp.cog);
  const FirstOrderFixture solver({body("hemi", m, mp.cog)}, water(), green_function("deep_water"));
  for (double omega : {2.5, 3.5}) {
    const double beta = kPi / 6;
    const auto s = solver.solve(omega, {beta});
    Mat6 damper = Mat6::Zero();
    damper(2, 2) = s.damping()(2, 2);  // matched to the radiation damping: absorbs a large share
    const Eigen::MatrixXcd rao =
        solve_motions(omega, {BodyDynamics{hs.mass_matrix, hs.restoring, Mat6::Zero(), damper, false}}, s.added_mass(),
                      s.damping(), s.excitation());
    const double absorbed = 0.5 * damper(2, 2) * omega * omega * std::norm(rao(2, 0));
    const Drift d = drift(s, rao, 0);
    const EnergyForm e = energy_form(s, rao, 0);
    const double K = s.wavenumber(), scale = (e.scattered_power + absorbed) * K / omega;
    std::printf("omega %.1f: P_abs/P_s %.3f  Fx %.4f energy form %.4f + absorbed %.4f [rho g]\n", omega,
                absorbed / e.scattered_power, d.fx / (kRho * kG), e.fx / (kRho * kG),
                std::cos(beta) * absorbed * K / omega / (kRho * kG));
    EXPECT_GT(absorbed, 0.2 * e.scattered_power);  // the check has teeth
    EXPECT_NEAR(d.fx, e.fx + std::cos(beta) * absorbed * K / omega, 0.01 * scale) << omega;
    EXPECT_NEAR(d.fy, e.fy + std::sin(beta) * absorbed * K / omega, 0.01 * scale) << omega;
  }
}

// 3. Yaw moment. (a) Reference point: the same fixed barge (no symmetry about
// the wave direction at beta = 30 deg) with its reference point at the origin
// and at r = (0.7, -0.4, -0.2): the forces are the same and
// Mz(r) = Mz(0) - (x_r Fy - y_r Fx), to round-off (1e-9 of Fx times the length).
TEST(FarField, YawMomentMovesWithTheReferencePoint) {
  const Mesh barge = generate_mesh("barge", {{"length", 2.0}, {"beam", 1.0}, {"draft", 0.5}, {"panels", 800LL}});
  const Vec3 r(0.7, -0.4, -0.2);
  const FirstOrderFixture at_origin({body("barge", barge)}, water(), green_function("deep_water"));
  const FirstOrderFixture shifted({body("barge", barge, r)}, water(), green_function("deep_water"));
  const double omega = 3.5;
  const auto s0 = at_origin.solve(omega, {kPi / 6});
  const auto s1 = shifted.solve(omega, {kPi / 6});
  const Drift d0 = drift(s0, fixed(s0), 0), d1 = drift(s1, fixed(s1), 0);
  const double scale = std::hypot(d0.fx, d0.fy);
  std::printf("barge beta 30: Fx %.4f Fy %.4f [rho g]  Mz(0) %.4f Mz(r) %.4f [rho g m]\n", d0.fx / (kRho * kG),
              d0.fy / (kRho * kG), d0.mz / (kRho * kG), d1.mz / (kRho * kG));
  EXPECT_GT(std::abs(d0.mz), 0.01 * scale);  // a barge in oblique waves feels a yaw moment
  EXPECT_NEAR(d1.fx, d0.fx, 1e-9 * scale);
  EXPECT_NEAR(d1.fy, d0.fy, 1e-9 * scale);
  EXPECT_NEAR(d1.mz, d0.mz - (r.x() * d0.fy - r.y() * d0.fx), 1e-9 * scale * 2.0);
}

// 3b. Newman's yaw formula against a result that needs no near field: a fixed
// vertical cylinder has no yaw moment about its own axis, so moved to
// (x0, y0) its moment about the origin is x0 Fy - y0 Fx. The translated mesh
// gives the translated solution to round-off (the Green function depends on
// horizontal differences only), and H picks up the phase
// exp(i K (x0 (cos theta - cos beta) + y0 (sin theta - sin beta))); the check
// ties the moment's interference term -(rho omega/(2K)) Im H'(beta) and its
// |H|^2 term to the force's: 1e-7 of |F| x0 (round-off in the BEM).
// About its own axis at beta = 30 deg the moment is zero up to the faceting
// of the polygonal mesh, whose symmetry group does not contain the reflection
// about the 30 deg line: 1e-3 of |F| a.
TEST(FarField, YawMomentOfAnOffsetCylinderIsTheMomentOfItsForce) {
  const Mesh m = generate_mesh("cylinder", {{"radius", 1.0}, {"draft", 1.0}, {"panels", 600LL}});
  const double x0 = 1.5, y0 = -0.8, omega = 3.0;
  const FirstOrderFixture centred({body("cyl", m)}, water(), green_function("deep_water"));
  const FirstOrderFixture offset({body("cyl", m.translated(Vec3(x0, y0, 0)))}, water(), green_function("deep_water"));
  for (double beta : {0.0, kPi / 6, 2.0}) {
    const auto sc = centred.solve(omega, {beta});
    const auto so = offset.solve(omega, {beta});
    const Drift c = drift(sc, fixed(sc), 0), o = drift(so, fixed(so), 0);
    const double scale = std::hypot(c.fx, c.fy);
    std::printf("beta %.2f: centred Fx %.5f Fy %.5f Mz %.2e; offset Mz %.5f, x0 Fy - y0 Fx %.5f [rho g]\n", beta,
                c.fx / (kRho * kG), c.fy / (kRho * kG), c.mz / (kRho * kG), o.mz / (kRho * kG),
                (x0 * o.fy - y0 * o.fx) / (kRho * kG));
    EXPECT_LT(std::abs(c.mz), 1e-3 * scale);
    EXPECT_NEAR(o.fx, c.fx, 1e-7 * scale);
    EXPECT_NEAR(o.fy, c.fy, 1e-7 * scale);
    EXPECT_NEAR(o.mz, x0 * o.fy - y0 * o.fx + c.mz, 1e-7 * scale * std::hypot(x0, y0));
    EXPECT_GT(std::abs(o.mz), 0.1 * scale);  // the offset really produces a moment
  }
}

// 4. Long waves: the drift of a fixed body vanishes as omega -> 0 (the
// scattered wave is O((ka)^2) for a fixed body, its power O((ka)^4)). Fixed
// hemisphere a = 1 at ka = 0.05: |Fx| < 1e-3 rho g a.
TEST(FarField, DriftVanishesInLongWaves) {
  const FirstOrderFixture solver({body("hemi", generate_mesh("hemisphere", {{"panels", 512LL}}))}, water(),
                                 green_function("deep_water"));
  const auto s = solver.solve(omega_for(0.05), {0.0});
  const Drift d = drift(s, fixed(s), 0);
  std::printf("ka 0.05: Fx/(rho g a) %.2e\n", d.fx / (kRho * kG));
  EXPECT_LT(std::abs(d.fx), 1e-3 * kRho * kG);
  EXPECT_LT(std::abs(d.fy), 1e-6 * kRho * kG);
}

// Several bodies: the far field sees only their total drift; refused.
TEST(FarField, RefusesSeveralBodies) {
  const Mesh m = generate_mesh("hemisphere", {{"panels", 128LL}});
  const FirstOrderFixture solver({body("a", m), body("b", m.translated(Vec3(5, 0, 0)), Vec3(5, 0, 0))}, water(),
                                 green_function("deep_water"));
  const auto s = solver.solve(2.0, {0.0});
  try {
    drift(s, fixed(s), 0);
    ADD_FAILURE() << "expected hydra::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("total drift on all bodies"), std::string::npos) << e.what();
  }
}

// Finite depth: the Kochin function (vertical factor cosh k(z+h)/cosh kh)
// and equations (4')-(6') reduce to the deep-water ones when kh is large: the
// same panel solution placed in h with kh = 15 (corrections e^{-2kh} ~ 1e-13)
// gives the deep-water drift to 1e-9. (The physics in intermediate depth is
// checked against MacCamy-Fuchs with the finite_depth Green function.)
TEST(FarField, FiniteDepthFormulasTendToDeepWater) {
  const FirstOrderFixture solver({body("a", generate_mesh("hemisphere", {{"panels", 128LL}}))}, water(),
                                 green_function("deep_water"));
  const double omega = 2.0, K = omega * omega / kG;
  const auto deep = solver.solve(omega, {0.3});
  Environment depth = water();
  depth.depth = 15.0 / K;
  auto geometry = std::make_shared<const BemGeometry>(deep.geometry());
  const FirstOrderSolution s(geometry, depth, omega, deep.headings(), deep.panel_potential(),
                             deep.panel_normal_velocity());
  EXPECT_NEAR(s.kochin_factor() / K, 1.0, 1e-11);
  const auto a = drift(deep, fixed(deep), 0), b = drift(s, fixed(s), 0);
  EXPECT_NEAR(b.fx, a.fx, 1e-9 * std::abs(a.fx));
  EXPECT_NEAR(b.fy, a.fy, 1e-9 * std::abs(a.fx));
  EXPECT_NEAR(b.mz, a.mz, 1e-9 * std::abs(a.fx));
  EXPECT_GT(std::abs(a.fx), 1.0);
}

// A body far from the origin needs more directions than a given count:
// refused with advice instead of a silently aliased quadrature
// (K r = 4 x 100 > 360/4). The automatic count resolves it, and agrees with a
// generous fixed grid (the trapezoidal rule is spectrally accurate: round-off).
TEST(FarField, RefusesAnUnresolvedKochinFunction) {
  const Mesh m = generate_mesh("hemisphere", {{"panels", 128LL}}).translated(Vec3(100, 0, 0));
  const FirstOrderFixture solver({body("a", m, Vec3(100, 0, 0))}, water(), green_function("deep_water"));
  const auto s = solver.solve(std::sqrt(4 * kG), {0.0});
  const Drift automatic = drift(s, fixed(s), 0), generous = drift(s, fixed(s), 0, 4096);
  EXPECT_GT(std::abs(generous.fx), 0.0);
  EXPECT_NEAR(automatic.fx, generous.fx, 1e-9 * std::abs(generous.fx));
  EXPECT_NEAR(automatic.fy, generous.fy, 1e-9 * std::abs(generous.fx));
  EXPECT_NEAR(automatic.mz, generous.mz, 1e-9 * std::abs(generous.fx) * 100.0);
  try {
    drift(s, fixed(s), 0, 360);
    ADD_FAILURE() << "expected hydra::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("increase `directions`"), std::string::npos) << e.what();
  }
}

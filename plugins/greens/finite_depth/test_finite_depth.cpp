// The finite_depth plugin against an independent evaluation of the integral
// representation (Wehausen & Laitone 1960 eq. 13.18, written out below: no
// series, no deep-water kernel), against deep_water in deep water, and its
// panel influences, input checks and an end-to-end solver trend.
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <numeric>

#include <gtest/gtest.h>
#include <boost/math/quadrature/gauss.hpp>
#include <boost/math/special_functions/bessel.hpp>

#include "bem/influence_pairs.hpp"

#include "hydra/bem/rankine.hpp"
#include "hydra/greens/green_function.hpp"
#include "hydra/testing/errors.hpp"
#include "hydra/testing/first_order.hpp"
#include "hydra/testing/meshes.hpp"
#include "hydra/testing/plugins.hpp"

using hydra::Vec3;

namespace {

constexpr double kG = 9.81;

std::shared_ptr<hydra::GreenFunction> load(const std::string& name) { return hydra::testing::green_function(name); }

hydra::Environment depth(double h) {
  hydra::Environment e;
  e.g = kG;
  e.depth = h;
  return e;
}

// ---------------------------------------------------------------------------
// Reference: G - 1/r - 1/r2 = PV∫_0^∞ (k+K) N(k)/Dn(k) J0(kR) dk - iπ Res_{k0},
// the integrand of eq. 13.18 scaled by 2 e^{-kh} (no overflow):
//   N  = e^{kZ} + e^{-k(Z+4h)} + e^{k(d-2h)} + e^{-k(d+2h)},  Z = z+ζ, d = z-ζ,
//   Dn = (k - K) - (k + K) e^{-2kh}.
// e^{kZ} J0(kR) (whose integral is 1/r') is subtracted for convergence; the PV
// at k0 is taken symmetrically, ∫_0^{k0} [g(k0+t) + g(k0-t)] dt, then
// composite 20-point Gauss-Legendre on [2 k0, ∞) in steps resolving J0(kR),
// up to where the integrand is below 1e-16 of its scale. long double sums.
struct Reference {
  std::complex<double> G, dG_dR, dG_dz;
};

Reference reference(double R, double z, double zeta, double h, double K) {
  using LD = long double;
  const LD Z = z + zeta, d = z - zeta;
  auto integrand = [&](LD k, LD out[3]) {
    const LD e1 = std::exp(k * Z), e2 = std::exp(-k * (Z + 4 * h)), e3 = std::exp(k * (d - 2 * h)),
             e4 = std::exp(-k * (d + 2 * h));
    const LD Dn = (k - K) - (k + K) * std::exp(-2 * k * h);
    const LD N = e1 + e2 + e3 + e4, Nz = k * (e1 - e2 + e3 - e4);
    const LD j0 = boost::math::cyl_bessel_j(0, k * R), j1 = boost::math::cyl_bessel_j(1, k * R);
    out[0] = ((k + K) * N / Dn - e1) * j0;
    out[1] = -k * j1 * ((k + K) * N / Dn - e1);
    out[2] = ((k + K) * Nz / Dn - k * e1) * j0;
  };
  const auto& x = boost::math::quadrature::gauss<LD, 20>::abscissa();
  const auto& w = boost::math::quadrature::gauss<LD, 20>::weights();
  LD sum[3] = {0, 0, 0};
  auto panel = [&](LD a, LD b, bool symmetric_about, LD k0) {
    for (std::size_t i = 0; i < x.size(); ++i)
      for (int s : {-1, 1}) {
        if (i == 0 && s == -1 && x[0] == 0) continue;
        const LD t = 0.5 * (a + b) + s * 0.5 * (b - a) * x[i], wt = 0.5 * (b - a) * w[i];
        LD f[3], g[3];
        if (symmetric_about) {
          integrand(k0 + t, f), integrand(k0 - t, g);
          for (int c = 0; c < 3; ++c) sum[c] += wt * (f[c] + g[c]);
        } else {
          integrand(t, f);
          for (int c = 0; c < 3; ++c) sum[c] += wt * f[c];
        }
      }
  };
  double k0 = 0;
  {  // k0 tanh k0h = K by bisection (independent of the plugin's Newton)
    double lo = 0, hi = K + 1.0 / h + std::sqrt(K / h);
    for (int i = 0; i < 200; ++i) {
      const double m = 0.5 * (lo + hi);
      (m * std::tanh(m * h) > K ? hi : lo) = m;
    }
    k0 = 0.5 * (lo + hi);
  }
  const double decay = std::max(-static_cast<double>(Z), 0.0) > 0 ? std::min(-static_cast<double>(Z), h) : h;
  const double step = std::min({std::numbers::pi / std::max(R, 1e-300), 1.0 / h, 2.0 / decay, std::max(k0, 1.0 / h)});
  const int m0 = std::max(16, static_cast<int>(std::ceil(k0 / step)));
  for (int j = 0; j < m0; ++j) panel(k0 * j / m0, k0 * (j + 1) / m0, true, k0);
  const double kmax = 2 * k0 + 40.0 / decay + 40.0 * K / (1.0 + K * decay);
  for (double a = 2 * k0; a < kmax; a += step) panel(a, a + step, false, 0);
  // Residue at k0: Dn'(k) = 1 - e^{-2kh} + 2h (k+K) e^{-2kh}.
  const double e1 = std::exp(k0 * Z), e2 = std::exp(-k0 * (Z + 4 * h)), e3 = std::exp(k0 * (d - 2 * h)),
               e4 = std::exp(-k0 * (d + 2 * h));
  const double dDn = 1 - std::exp(-2 * k0 * h) + 2 * h * (k0 + K) * std::exp(-2 * k0 * h);
  const double res = (k0 + K) * (e1 + e2 + e3 + e4) / dDn, res_z = (k0 + K) * k0 * (e1 - e2 + e3 - e4) / dDn;
  const double J0 = std::cyl_bessel_j(0, k0 * R), J1 = std::cyl_bessel_j(1, k0 * R);
  const std::complex<double> I(0, 1);
  const double r = std::hypot(R, z - zeta), rp = std::hypot(R, z + zeta), r2 = std::hypot(R, z + zeta + 2 * h);
  Reference ref;
  ref.G = 1 / r + 1 / rp + 1 / r2 + static_cast<double>(sum[0]) - I * std::numbers::pi * res * J0;
  ref.dG_dR = -R / (r * r * r) - R / (rp * rp * rp) - R / (r2 * r2 * r2) + static_cast<double>(sum[1]) +
              I * std::numbers::pi * res * k0 * J1;
  ref.dG_dz = -(z - zeta) / (r * r * r) - (z + zeta) / (rp * rp * rp) - (z + zeta + 2 * h) / (r2 * r2 * r2) +
              static_cast<double>(sum[2]) - I * std::numbers::pi * res_z * J0;
  return ref;
}

struct Errors {
  double G = 0, grad = 0, G_scale = 0, grad_scale = 0;
};

Errors compare(const hydra::GreenKernel& green, double R, double z, double zeta, double h, double K) {
  const Reference ref = reference(R, z, zeta, h, K);
  const Vec3 xi(0.3, -0.2, zeta), x(0.3 + 0.6 * R, -0.2 + 0.8 * R, z);
  const auto v = green.evaluate(x, xi, std::sqrt(K * kG));
  const Eigen::Vector3cd g(0.6 * ref.dG_dR, 0.8 * ref.dG_dR, ref.dG_dz);
  // Relative errors, with a floor: where the terms of the integral (O(1/h))
  // cancel to |G| < 1e-8/h (both points deep, Kh >= 12, R = 50h: the wave
  // amplitude carries e^{-K(2h - |z - ζ|)}) the reference itself is only
  // good to ~1e-14/h (rounding over ~1e4 Gauss panels), so the error there is taken relative to 1e-8/h. The
  // gradient vanishes at R = 0 on the sea bed: relative to |G|/h there too.
  const double floor = 1e-8 / h;
  Errors e;
  e.G = std::abs(v.value - ref.G) / std::max(std::abs(ref.G), floor);
  e.grad = (v.gradient - g).norm() / std::max({g.norm(), std::abs(ref.G) / h, floor / h});
  e.G_scale = std::abs(ref.G), e.grad_scale = g.norm();
  return e;
}

}  // namespace

// Requirement 1: G and grad G to 1e-6 relative over R/h in [0, 50], field and
// source depths from near z = 0 to the sea bed, Kh in [0.01, 50]. The
// reference's own accuracy (checked by halving its steps) is ~1e-10.
TEST(FiniteDepth, PointValuesMatchIntegralRepresentation) {
  auto green = load("finite_depth");
  const double h = 1.0;
  const bool long_run = std::getenv("HYDRA_LONG_TESTS") != nullptr;
  const auto kernel = green->bind({}, depth(h));
  const std::vector<double> Khs = long_run ? std::vector<double>{0.01, 0.03, 0.1, 0.3, 1, 2, 3, 5, 8, 12, 20, 35, 50}
                                           : std::vector<double>{0.01, 0.3, 2, 5, 12, 50};
  const std::vector<double> Rs =
      long_run ? std::vector<double>{0, 0.02, 0.1, 0.3, 0.6, 0.9, 0.999, 1.001, 1.5, 3, 8, 20, 35, 50}
               : std::vector<double>{0, 0.05, 0.5, 0.999, 1.001, 3, 50};
  const std::vector<std::pair<double, double>> depths = {{-0.02, -0.03}, {-0.02, -1.0}, {-1.0, -0.02}, {-0.5, -0.3},
                                                         {-0.98, -1.0},  {-1.0, -1.0},  {-0.3, -0.97}, {-0.05, -0.6}};
  double worst_near = 0, worst_far = 0, worst_near_grad = 0, worst_far_grad = 0;
  for (double Kh : Khs)
    for (double R : Rs)
      for (auto [z, zeta] : depths) {
        if (R == 0 && z == zeta) continue;
        const auto e = compare(*kernel, R, z, zeta, h, Kh / h);
        EXPECT_LT(e.G, 1e-6) << "Kh " << Kh << " R " << R << " z " << z << " zeta " << zeta;
        EXPECT_LT(e.grad, 1e-6) << "Kh " << Kh << " R " << R << " z " << z << " zeta " << zeta;
        (R < h ? worst_near : worst_far) = std::max(R < h ? worst_near : worst_far, e.G);
        (R < h ? worst_near_grad : worst_far_grad) = std::max(R < h ? worst_near_grad : worst_far_grad, e.grad);
        if (e.grad > 1e-7 || e.G > 1e-8)
          std::printf("  Kh %5.2f R %6.3f z %5.2f zeta %5.2f: G %.1e grad %.1e (|G| %.1e, |grad G| %.1e)\n", Kh, R, z,
                      zeta, e.G, e.grad, e.G_scale, e.grad_scale);
      }
  std::printf("worst relative error: R < h (tables) G %.1e grad %.1e; R >= h (series) G %.1e grad %.1e\n", worst_near,
              worst_near_grad, worst_far, worst_far_grad);
}

namespace {

// Composite 8x8-subpanel, 8-point Gauss rule of the wave part of a plugin over
// a flat quadrilateral: G - rankine from evaluate(), grad_ξ G from the
// reciprocity G(x, ξ) = G(ξ, x) (evaluate with the points swapped), so that
// the double layer is checked independently of the plugin's dG/dζ.
hydra::PanelInfluence fine_wave(const hydra::GreenKernel& green, const hydra::Panel& p, const Vec3& x, double omega,
                                double h) {
  static const double gx[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
                               0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
  static const double gw[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
                               0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
  const auto& v = p.vertices;
  hydra::PanelInfluence f;
  const int sub = 8;
  auto rankine = [&](const Vec3& a, const Vec3& b, Eigen::Vector3d& grad) {
    double G = 0;
    grad.setZero();
    for (const Vec3& img : {b, Vec3(b.x(), b.y(), -b.z()), Vec3(b.x(), b.y(), -2 * h - b.z())}) {
      if (!std::isfinite(h) && img.z() < -1e10) continue;
      const Vec3 r = a - img;
      G += 1 / r.norm();
      grad -= r / std::pow(r.norm(), 3);
    }
    return G;
  };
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
          const auto g = green.evaluate(x, xi, omega);
          const auto back = green.evaluate(xi, x, omega);  // its gradient is grad_ξ G(x, ξ)
          Eigen::Vector3d rx, rxi;
          const double r0 = rankine(x, xi, rx);
          rankine(xi, x, rxi);
          f.single_layer += w * (g.value - r0);
          f.double_layer += w * (back.gradient - rxi.cast<std::complex<double>>())
                                    .cwiseProduct(p.normal.cast<std::complex<double>>())
                                    .sum();  // no conjugate
          f.gradient += w * (g.gradient - rx.cast<std::complex<double>>());
        }
  return f;
}

double relative_error(const hydra::PanelInfluence& a, const hydra::PanelInfluence& b) {
  const double scale = std::abs(b.single_layer) + b.gradient.norm();
  return (std::abs(a.single_layer - b.single_layer) + std::abs(a.double_layer - b.double_layer) +
          (a.gradient - b.gradient).norm()) /
         scale;
}

const hydra::Mesh& two_panels() {
  static const hydra::Mesh mesh = hydra::Mesh::from_quads(
      {{Vec3(0, -0.1, -0.25), Vec3(0, 0.1, -0.25), Vec3(0, 0.1, -0.05), Vec3(0, -0.1, -0.05)},
       {Vec3(-0.1, -0.1, -0.6), Vec3(-0.1, 0.1, -0.6), Vec3(0.1, 0.1, -0.6), Vec3(0.1, -0.1, -0.6)}});
  return mesh;
}

}  // namespace

// Requirement 2: with h many wavelengths deep (Kh = 20, 50) the finite-depth
// G, grad G and panel influences equal deep_water's. The propagating and
// evanescent differences are O(e^{-Kh}); what remains is the sea-bed image and
// its own (negative, K >> 1/h) image in the free surface, 1/r2 - 1/r2'
// ~ -z/(2h²) + O(R²/h³): an O(1/h²) depth effect, not an error, below 1e-4 of
// G only for |z| <= 0.6 m, R <= 1 m and h >= 100 m, which is what is compared.
TEST(FiniteDepth, DeepWaterLimit) {
  auto fd = load("finite_depth"), deep = load("deep_water");
  double worst_point = 0, worst_panel = 0;
  for (auto [K, h] : std::vector<std::pair<double, double>>{{0.2, 100.0}, {0.5, 100.0}, {0.2, 250.0}}) {
    const double omega = std::sqrt(K * kG);
    const auto fd_kernel = fd->bind(two_panels().panels(), depth(h));
    const auto deep_kernel = deep->bind(two_panels().panels(), hydra::Environment{});
    for (double R : {0.0, 0.1, 0.5, 1.0})
      for (auto [z, zeta] : std::vector<std::pair<double, double>>{{-0.05, -0.1}, {-0.5, -0.2}, {-0.6, -0.3}}) {
        const Vec3 x(R, 0.3 * R, z), xi(0, 0, zeta);
        const auto a = fd_kernel->evaluate(x, xi, omega), b = deep_kernel->evaluate(x, xi, omega);
        const double e = std::max(std::abs(a.value - b.value) / std::abs(b.value),
                                  (a.gradient - b.gradient).norm() / b.gradient.norm());
        worst_point = std::max(worst_point, e);
        EXPECT_LT(e, 1e-4) << "K " << K << " h " << h << " R " << R << " z " << z;
      }
    for (int j = 0; j < 2; ++j)
      for (const Vec3& x : {Vec3(0.3, 0.1, -0.2), Vec3(0.8, -0.5, -0.4), Vec3(0.05, 0.0, -0.15)}) {
        auto a = fd_kernel->rankine_influence(j, x), b = deep_kernel->rankine_influence(j, x);
        a += fd_kernel->wave_influence(j, x, omega);
        b += deep_kernel->wave_influence(j, x, omega);
        const double scale = std::abs(b.single_layer);
        const double e = std::max({std::abs(a.single_layer - b.single_layer) / scale,
                                   (a.gradient - b.gradient).norm() / b.gradient.norm(),
                                   std::abs(a.double_layer - b.double_layer) / b.gradient.norm()});
        worst_panel = std::max(worst_panel, e);
        EXPECT_LT(e, 1e-4) << "K " << K << " h " << h << " panel " << j;
      }
  }
  std::printf("deep-water limit: worst relative difference, points %.1e, panel influences %.1e\n", worst_point,
              worst_panel);
}

// Requirement 3: the wave influences against the fine quadrature of
// evaluate() (8x8 subpanels x 8x8 Gauss) for the deep_water test's panels and
// distances, in h = 1 and 3 m, Kh = 0.5 .. 10. Same claims as deep_water's
// test: beyond 3 D with κ D <= 0.5 the midpoint rule errs by
// ((D/R)^2 + (κ D)^2)/24 (twice that allowed); the Gauss rules < 1e-3.
TEST(FiniteDepth, WaveInfluenceMatchesFineQuadrature) {
  auto green = load("finite_depth");
  double worst = 0;
  for (double h : {1.0, 3.0}) {
    const auto kernel = green->bind(two_panels().panels(), depth(h));
    for (double K : {0.5, 5.0}) {
      const double omega = std::sqrt(K * kG), k0 = K / std::tanh(K * h);  // k0 >= K: a bound is enough below
      for (int j = 0; j < 2; ++j)
        for (double diameters : {0.5, 1.5, 2.9, 3.1, 10.0})
          for (const Vec3& dir : {Vec3(1, 0, 0), Vec3(0.6, 0.64, -0.48), Vec3(0, 0, -1)}) {
            const hydra::Panel& p = two_panels().panels()[j];
            const double D = 0.2 * std::sqrt(2.0), R = diameters * D;
            const Vec3 x = p.centroid + R * dir.normalized();
            if (x.z() > -0.01 || x.z() < -h) continue;
            const auto pa = kernel->wave_influence(j, x, omega), pb = fine_wave(*kernel, p, x, omega, h);
            const double e = relative_error(pa, pb);
            if (std::getenv("FD_DEBUG"))
              std::printf("S %g %g / %g %g  D %g %g / %g %g  gz %g / %g\n", pa.single_layer.real(),
                          pa.single_layer.imag(), pb.single_layer.real(), pb.single_layer.imag(),
                          pa.double_layer.real(), pa.double_layer.imag(), pb.double_layer.real(),
                          pb.double_layer.imag(), pa.gradient.z().real(), pb.gradient.z().real());
            worst = std::max(worst, e);
            const double kappa = std::max(k0, std::numbers::pi / h);
            const bool single_point = diameters >= 3.0 && kappa * D <= 0.5;
            const double bound = single_point ? ((D / R) * (D / R) + (kappa * D) * (kappa * D)) / 12.0 : 1e-3;
            EXPECT_LT(e, bound) << "h " << h << " panel " << j << " K " << K << " at " << diameters << " D";
          }
    }
  }
  std::printf("worst relative error of the wave influence: %.2e\n", worst);
}

// Requirement 4: vertices below the sea bed are refused with the panel's
// index and input line; panels touching it (bottom-mounted bodies) work, the
// bed image of such a panel lying next to it.
TEST(FiniteDepth, SeaBedChecksAndBottomMountedPanels) {
  auto green = load("finite_depth");
  std::vector<hydra::Panel> panels = two_panels().panels();
  panels[1] =
      hydra::make_panel({Vec3(0, -0.1, -1.2), Vec3(0, 0.1, -1.2), Vec3(0, 0.1, -1.0), Vec3(0, -0.1, -1.0)}, 4, 17);
  const auto refusals = green->validate(depth(1.1), panels, {});
  ASSERT_EQ(refusals.size(), 1u);
  for (const char* fragment : {"panel 1", "line 17", "deepen environment.depth or fix the mesh"})
    EXPECT_NE(refusals[0].find(fragment), std::string::npos) << refusals[0];
  EXPECT_TRUE(green->validate(depth(1.2), panels, {}).empty());
  // Touching z = -h exactly (vertical panel from the bed up): finite, and the
  // Rankine part including the bed image equals the direct integral over the
  // panel united with its mirror (a panel twice as tall), by symmetry.
  const auto kernel = green->bind(panels, depth(1.2));
  const std::vector<hydra::Panel> tall = {
      hydra::make_panel({Vec3(0, -0.1, -1.4), Vec3(0, 0.1, -1.4), Vec3(0, 0.1, -1.0), Vec3(0, -0.1, -1.0)}, 4)};
  for (const Vec3& x : {panels[1].centroid, Vec3(0.0, 0.0, -1.2), Vec3(0.1, 0.05, -1.15), Vec3(0.3, 0.0, -1.2)}) {
    const auto f = kernel->rankine_influence(1, x);
    const auto direct = hydra::bem::rankine_exact(tall[0], x);
    const auto surface = hydra::bem::rankine_exact(hydra::bem::mirrored_in_free_surface(panels[1]), x);
    EXPECT_NEAR(f.single_layer.real(), direct.source + surface.source, 1e-12);
    EXPECT_NEAR(f.double_layer.real(), direct.dipole + surface.dipole, 1e-12);
    EXPECT_LT((f.gradient.real() - direct.source_gradient - surface.source_gradient).norm(), 1e-12);
    const auto w = kernel->wave_influence(1, x, 3.0);
    EXPECT_TRUE(std::isfinite(std::abs(w.single_layer)) && std::isfinite(w.gradient.norm()));
  }
  // dG/dz = 0 on the sea bed and dG/dz = K G on z = 0 (point values).
  const double h = 1.2, omega = 3.0, K = omega * omega / kG;
  for (const Vec3& xi : {Vec3(0, 0, -0.3), Vec3(0, 0, -1.2)})
    for (double R : {0.3, 0.9, 2.5}) {
      const auto bed = kernel->evaluate(Vec3(R, 0, -h), xi, omega);
      EXPECT_LT(std::abs(bed.gradient.z()), 1e-9 * bed.gradient.norm());
      const auto top = kernel->evaluate(Vec3(R, 0, 0), xi, omega);
      EXPECT_LT(std::abs(top.gradient.z() - K * top.value), 1e-8 * std::abs(top.gradient.z()) + 1e-10);
    }
}

// Requirement 5.
TEST(FiniteDepth, SupportsFiniteDepthOnly) {
  auto green = load("finite_depth");
  EXPECT_TRUE(green->validate(depth(10.0), {}, {}).empty());
  const auto deep = green->validate(hydra::Environment{}, {}, {});
  ASSERT_EQ(deep.size(), 1u);
  EXPECT_NE(deep[0].find("deep_water"), std::string::npos);
  EXPECT_FALSE(green->validate(depth(0.0), {}, {}).empty());
  EXPECT_FALSE(green->validate(depth(-3.0), {}, {}).empty());
}

// The two limits: omega = infinity gives G = 0 on z = 0; omega = 0 dG/dz = 0
// on z = 0 (and on the bed), both finite.
TEST(FiniteDepth, FrequencyLimits) {
  auto green = load("finite_depth");
  const auto kernel = green->bind(two_panels().panels(), depth(2.0));
  for (double R : {0.2, 1.5, 3.0}) {
    const auto inf = kernel->evaluate(Vec3(R, 0, 0), Vec3(0, 0, -0.4), hydra::kInfiniteFrequency);
    EXPECT_LT(std::abs(inf.value), 1e-9);
    const auto zero = kernel->evaluate(Vec3(R, 0, 0), Vec3(0, 0, -0.4), 0.0);
    EXPECT_LT(std::abs(zero.gradient.z()), 1e-9);
    EXPECT_TRUE(std::isfinite(zero.value.real()));
    const auto zero_bed = kernel->evaluate(Vec3(R, 0, -2.0), Vec3(0, 0, -0.4), 0.0);
    EXPECT_LT(std::abs(zero_bed.gradient.z()), 1e-9);
  }
  const auto w0 = kernel->wave_influence(0, Vec3(0.3, 0.1, -0.2), 0.0);
  const auto wi = kernel->wave_influence(0, Vec3(0.3, 0.1, -0.2), hydra::kInfiniteFrequency);
  EXPECT_TRUE(std::isfinite(std::abs(w0.single_layer)) && std::isfinite(std::abs(wi.single_layer)));
  EXPECT_EQ(w0.single_layer.imag(), 0.0);
  // The solver is not given omega = 0 in finite depth: heave added mass diverges there.
  const auto zero = green->validate(depth(2.0), {}, {0.0});
  ASSERT_EQ(zero.size(), 1u);
  EXPECT_NE(zero[0].find("diverges"), std::string::npos) << zero[0];
  EXPECT_TRUE(green->validate(depth(2.0), {}, {0.5}).empty());
  EXPECT_TRUE(green->validate(depth(2.0), {}, {hydra::kInfiniteFrequency}).empty());
}

// Requirement 3, end to end: truncated cylinder (radius 1, draft 1) in
// h = 3, 6, 12 m against deep_water: added mass and damping in heave and surge
// approach deep water as h grows. Printed trend; the claim checked is that the
// deviation shrinks with h at each frequency and is < 2% at h = 12 (its
// bottom is 11 m, ~ 3.5 wavelengths/2π at the lowest K = 0.5, above the bed).
TEST(FiniteDepth, CylinderApproachesDeepWater) {
  using namespace hydra;
  using namespace hydra::testing;
  const Mesh mesh = generate_mesh("cylinder", {{"radius", 1.0}, {"draft", 1.0}, {"panels", 400LL}});
  const FirstOrderFixture deep({body("cyl", mesh)}, water(), green_function("deep_water"));
  std::printf("K [1/m], h: A33/A33deep-1, B33/B33deep-1, A11/A11deep-1, B11/B11deep-1\n");
  for (double K : {0.5, 1.0, 2.0}) {
    const double omega = std::sqrt(K * 9.81);
    const auto d = deep.solve(omega, {});
    double previous = 1e9;
    for (double h : {3.0, 6.0, 12.0}) {
      Environment env = water();
      env.depth = h;
      const FirstOrderFixture fd({body("cyl", mesh)}, env, green_function("finite_depth"));
      const auto s = fd.solve(omega, {});
      const double e[4] = {s.added_mass()(2, 2) / d.added_mass()(2, 2) - 1, s.damping()(2, 2) / d.damping()(2, 2) - 1,
                           s.added_mass()(0, 0) / d.added_mass()(0, 0) - 1, s.damping()(0, 0) / d.damping()(0, 0) - 1};
      std::printf("  %.1f %5.1f: %+.4f %+.4f %+.4f %+.4f\n", K, h, e[0], e[1], e[2], e[3]);
      const double worst = std::max({std::abs(e[0]), std::abs(e[1]), std::abs(e[2]), std::abs(e[3])});
      EXPECT_LT(worst, previous) << "K " << K << " h " << h;
      previous = worst;
      if (h == 12.0) {
        EXPECT_LT(worst, 0.02) << "K " << K;
      }
    }
  }
}

// The core's pair shortcut (bem/influence_pairs.hpp) takes both entries of
// a pair integrated by their centroids from one kernel value (G(x, xi) =
// G(xi, x)): the first is the kernel's own block entry bit for bit; the
// second equals the block's entry to round-off (the kernel's terms in
// z - zeta and z + zeta are evaluated in a different order for the swapped
// points): 1e-13 of each influence's size, pairs near and far, panels small
// and large, in shallow and deeper water, and at the limit omega = infinity.
// Blocks equal their entries asked one by one, bit for bit.
TEST(FiniteDepth, CorePairShortcutAndBlocksEqualTheEntries) {
  auto green = load("finite_depth");
  std::vector<std::array<Vec3, 4>> quads;
  for (int k = 0; k < 6; ++k) {
    const double x = 0.3 + 0.35 * k, s = k < 4 ? 0.1 : 0.5, top = -0.05 - 0.2 * k;  // off both planes
    quads.push_back(
        {Vec3(x, 0.2 - s, top - s), Vec3(x, 0.2 + s, top - s), Vec3(x, 0.2 + s, top), Vec3(x, 0.2 - s, top)});
  }
  const hydra::Mesh mesh = hydra::Mesh::from_quads(quads);
  const auto& panels = mesh.panels();
  const auto size = [](const hydra::PanelInfluence& f) {
    return std::abs(f.single_layer) + std::abs(f.double_layer) + f.gradient.norm();
  };
  const auto difference = [](const hydra::PanelInfluence& a, const hydra::PanelInfluence& b) {
    return std::abs(a.single_layer - b.single_layer) + std::abs(a.double_layer - b.double_layer) +
           (a.gradient - b.gradient).norm();
  };
  std::vector<int> columns(mesh.size());
  std::iota(columns.begin(), columns.end(), 0);
  double worst = 0;
  int shortcuts = 0;
  for (double h : {3.0, 10.0}) {
    const auto kernel = green->bind(panels, depth(h));
    const bool reciprocal = kernel->properties().reciprocal;
    for (int g = 0; g < 4; ++g)  // centroids reflected in x = 0, y = 0, both (symmetry classes)
      for (double omega : {0.3, 1.0, 2.5, hydra::kInfiniteFrequency}) {
        std::vector<Vec3> points;
        for (const auto& p : panels) points.push_back(hydra::reflect(p.centroid, g));
        Eigen::MatrixXcd m[5];
        for (auto& v : m) v.resize(static_cast<Eigen::Index>(points.size()), static_cast<Eigen::Index>(columns.size()));
        hydra::WaveBlock block{m[0], m[1], m[2], m[3], m[4]};
        kernel->wave_block({columns, points}, omega, block);
        for (int i = 0; i < static_cast<int>(mesh.size()); ++i)
          for (int j = 0; j < static_cast<int>(mesh.size()); ++j) {
            const auto a = kernel->wave_influence(j, points[i], omega);
            EXPECT_TRUE(m[0](i, j) == a.single_layer && m[1](i, j) == a.double_layer &&
                        Eigen::Vector3cd(m[2](i, j), m[3](i, j), m[4](i, j)) == a.gradient);
            hydra::PanelInfluence j_at_i, i_at_j;
            if (i == j || !hydra::centroid_pair(*kernel, reciprocal, {i, points[i], panels[i].normal},
                                                {j, points[j], panels[j].normal}, g, omega, j_at_i, i_at_j))
              continue;
            ++shortcuts;
            const auto b = kernel->wave_influence(i, points[j], omega);
            EXPECT_TRUE(j_at_i.single_layer == a.single_layer && j_at_i.double_layer == a.double_layer &&
                        j_at_i.gradient == a.gradient);
            const double e = difference(i_at_j, b) / size(b);
            worst = std::max(worst, e);
            EXPECT_LT(e, 1e-13) << "h " << h << " omega " << omega << " panels " << i << ", " << j << " reflection "
                                << g;
          }
      }
  }
  EXPECT_GT(shortcuts, 100);
  std::printf("%d pairs by the shortcut; worst relative difference to the block's entry: %.2e\n", shortcuts, worst);
}

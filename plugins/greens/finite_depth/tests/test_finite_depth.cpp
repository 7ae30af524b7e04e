// The finite_depth plugin against an independent evaluation of the integral
// representation (Wehausen & Laitone 1960 eq. 13.18, written out below: no
// series, no deep-water kernel), against deep_water in deep water, and its
// panel influences, input checks and an end-to-end solver trend.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>

#include <boost/math/quadrature/gauss.hpp>
#include <boost/math/special_functions/bessel.hpp>
#include <gtest/gtest.h>

#include "../../../../tests/physics/first_order_support.hpp"
#include "hydra/greens/green_function.hpp"
#include "hydra/plugin/registry.hpp"

using hydra::Vec3;

namespace {

constexpr double kG = 9.81;

std::shared_ptr<hydra::GreenFunction> load(hydra::PluginRegistry& r, const std::string& name) {
  r.load_library(std::string(HYDRA_PLUGIN_DIR) + "/libhydra_plugin_" + name + ".so");
  const auto& p = r.get(name);
  return r.create_as<hydra::GreenFunction>(p, hydra::ParamSet::defaults(p.descriptor.params));
}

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

Errors compare(const hydra::GreenFunction& green, double R, double z, double zeta, double h, double K) {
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
TEST(finiteDepth, PointValuesMatchIntegralRepresentation) {
  hydra::PluginRegistry r;
  auto green = load(r, "finite_depth");
  const double h = 1.0;
  const bool long_run = std::getenv("HYDRA_LONG_TESTS") != nullptr;
  green->prepare({}, depth(h));
  const std::vector<double> Khs = long_run ? std::vector<double>{0.01, 0.03, 0.1, 0.3, 1, 2, 3, 5, 8, 12, 20, 35, 50}
                                           : std::vector<double>{0.01, 0.3, 2, 5, 12, 50};
  const std::vector<double> Rs = long_run ? std::vector<double>{0, 0.02, 0.1, 0.3, 0.6, 0.9, 0.999, 1.001, 1.5, 3, 8,
                                                                 20, 35, 50}
                                          : std::vector<double>{0, 0.05, 0.5, 0.999, 1.001, 3, 50};
  const std::vector<std::pair<double, double>> depths = {{-0.02, -0.03}, {-0.02, -1.0}, {-1.0, -0.02}, {-0.5, -0.3},
                                                         {-0.98, -1.0},  {-1.0, -1.0},  {-0.3, -0.97}, {-0.05, -0.6}};
  double worst_near = 0, worst_far = 0, worst_near_grad = 0, worst_far_grad = 0;
  for (double Kh : Khs)
    for (double R : Rs)
      for (auto [z, zeta] : depths) {
        if (R == 0 && z == zeta) continue;
        const auto e = compare(*green, R, z, zeta, h, Kh / h);
        EXPECT_LT(e.G, 1e-6) << "Kh " << Kh << " R " << R << " z " << z << " zeta " << zeta;
        EXPECT_LT(e.grad, 1e-6) << "Kh " << Kh << " R " << R << " z " << z << " zeta " << zeta;
        (R < h ? worst_near : worst_far) = std::max(R < h ? worst_near : worst_far, e.G);
        (R < h ? worst_near_grad : worst_far_grad) = std::max(R < h ? worst_near_grad : worst_far_grad, e.grad);
        if (e.grad > 1e-7 || e.G > 1e-8)
          std::printf("  Kh %5.2f R %6.3f z %5.2f zeta %5.2f: G %.1e grad %.1e (|G| %.1e, |grad G| %.1e)\n", Kh, R, z,
                      zeta, e.G, e.grad, e.G_scale, e.grad_scale);
      }
  std::printf("worst relative error: R < h (tables) G %.1e grad %.1e; R >= h (series) G %.1e grad %.1e\n",
              worst_near, worst_near_grad, worst_far, worst_far_grad);
}

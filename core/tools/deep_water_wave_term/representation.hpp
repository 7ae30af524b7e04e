// High-precision (long double) evaluation of the wave term F(X, Y) used ONLY by the
// offline table generator.  It uses a representation different from the PV
// integral that the tests integrate, so the tests check the tables independently.
//
// Derivation (see wave_term.hpp for the definitions):
//  (1) dF/dY + F = -PV int (u-1) e^{-uY} J0(uX)/(u-1) du = -int_0^inf e^{-uY} J0(uX) du = -1/rho
//      (u/(u-1) = 1 + 1/(u-1); Laplace transform of J0, Gradshteyn & Ryzhik 6.611.1).
//      Integrating this first-order ODE in Y from the free surface (cf. Newman 1985):
//        F(X, Y) = e^{-Y} F(X, 0) - int_0^Y e^{t-Y} / sqrt(X^2 + t^2) dt.
//  (2) F(X, 0) = PV int_0^inf J0(uX)/(u-1) du = -(pi/2) [H0(X) + Y0(X)]
//      (Newman 1985; H0 = Struve function), and with DLMF 11.5.2,
//        H0(X) - Y0(X) = (2/pi) int_0^inf e^{-Xt} (1+t^2)^{-1/2} dt = (2/pi) int_0^inf e^{-X sinh v} dv,
//      so F(X, 0) = -pi Y0(X) - int_0^inf e^{-X sinh v} dv.
//  (3) t = X sinh v turns the Y-integral into int_0^{asinh(Y/X)} e^{X sinh v - Y} dv,
//      a smooth integrand even for X -> 0.
//  On the axis X = 0: F(0, Y) = PV int e^{-uY}/(u-1) du = -e^{-Y} Ei(Y) (DLMF 6.2.5 / 6.2.6).
#pragma once

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/special_functions/bessel.hpp>
#include <boost/math/special_functions/expint.hpp>

#include <cmath>
#include <numbers>

namespace hydra::greens::deep_water::generator {

using LD = long double;
inline constexpr LD kPi = std::numbers::pi_v<LD>;

// Adaptive Gauss-Kronrod (61 points): bisect until |K - G| <= 1e-14 L1(piece); the
// Kronrod error is then ~|K - G|^1.5, below long-double rounding.
template <class Fn>
LD gauss_kronrod(Fn f, LD a, LD b, int depth = 20) {
  using Q = boost::math::quadrature::gauss_kronrod<LD, 61>;
  LD err = 0, l1 = 0;
  const LD k = Q::integrate(f, a, b, 0, 0.0L, &err, &l1);
  err *= (b - a) / 2;  // Boost reports the non-adaptive error unscaled (on [-1, 1])
  if (depth == 0 || err <= 1e-14L * l1) return k;
  const LD mid = (a + b) / 2;
  return gauss_kronrod(f, a, mid, depth - 1) + gauss_kronrod(f, mid, b, depth - 1);
}

template <class Fn>
LD integrate(Fn f, LD a, LD b) {
  LD sum = 0;
  const int pieces = 4;  // pre-split: the integrands are smooth but have large dynamic range
  for (int k = 0; k < pieces; ++k) sum += gauss_kronrod(f, a + (b - a) * k / pieces, a + (b - a) * (k + 1) / pieces);
  return sum;
}

// int_0^inf e^{-X sinh v} dv = (pi/2) [H0(X) - Y0(X)],  X > 0.
inline LD struve_minus_y0_integral(LD X) {
  const LD vmax = std::asinh(50.0L / X);  // integrand < e^{-50} beyond
  return integrate([&](LD v) { return std::exp(-X * std::sinh(v)); }, 0.0L, vmax);
}

// F(X, 0) = -(pi/2)[H0(X) + Y0(X)],  X > 0.
inline LD surface_value(LD X) { return -kPi * boost::math::cyl_neumann(0, X) - struve_minus_y0_integral(X); }

// int_0^Y e^{t-Y} / sqrt(X^2+t^2) dt,  X > 0.
inline LD depth_integral(LD X, LD Y) {
  if (Y == 0) return 0;
  const LD vmax = std::asinh(Y / X);
  return integrate([&](LD v) { return std::exp(X * std::sinh(v) - Y); }, 0.0L, vmax);
}

inline LD wave_term_F(LD X, LD Y) {
  if (X == 0) return -std::exp(-Y) * boost::math::expint(Y);
  return std::exp(-Y) * surface_value(X) - depth_integral(X, Y);
}

}  // namespace hydra::greens::deep_water::generator

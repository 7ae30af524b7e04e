// Independent reference for the deep-water wave term, used only by the tests.
//
// It evaluates the defining principal-value integrals directly by adaptive
// quadrature (Boost.Math Gauss-Kronrod), sharing NO code and NO formula with the
// production kernel (which works from fitted tables and asymptotic series):
//
//   P_nu(X, Y) = PV int_0^inf e^{-uY} J_nu(uX) / (u - 1) du,   nu = 0, 1,
//
//   F      = P_0                                        (definition)
//   dF/dX  = -PV int u e^{-uY} J1(uX)/(u-1) du
//          = -int_0^inf e^{-uY} J1(uX) du - P_1 = -X / (rho (rho + Y)) - P_1
//   dF/dY  = -PV int u e^{-uY} J0(uX)/(u-1) du
//          = -int_0^inf e^{-uY} J0(uX) du - P_0 = -1/rho - P_0
// with rho = sqrt(X^2 + Y^2), using u/(u-1) = 1 + 1/(u-1) and the Laplace
// transforms int e^{-uY} J0(uX) du = 1/rho, int e^{-uY} J1(uX) du = (rho-Y)/(X rho)
// (Gradshteyn & Ryzhik 6.611.1).  Splitting off these elementary transforms is
// what makes the derivative integrals absolutely convergent at Y = 0.
//
// Quadrature strategy for P_nu:
//  * [0, 2]: pole removed by symmetry, PV int_0^2 f/(u-1) du = int_0^1 [f(1+s) - f(1-s)]/s ds,
//    pre-split into pieces shorter than the oscillation / decay scales.
//  * [2, A]: real axis, pieces of at most one half-period pi/X (geometric growth
//    while the integrand is not yet oscillating), each adaptive Gauss-Kronrod.
//  * [A, inf) with A X >= 50: J_nu = Re H_nu^(1) and the contour is rotated to
//    u = A + i s (s >= 0), where H_nu^(1)((A+is)X) decays like e^{-sX}; H^(1) is
//    evaluated there from its Hankel expansion (DLMF 10.17.5), whose truncation
//    error at |z| >= 50 is far below double precision.  No pole is crossed (A > 1)
//    and the arc at infinity vanishes (Jordan's lemma), DLMF 10.17 / 1.9.
//  * e^{-uY} decay: the real-axis integral is stopped at u = 2 + 40/Y, beyond which
//    the integrand is below e^{-40} relative; then no rotated tail is needed.
#pragma once

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/special_functions/bessel.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

namespace hydra::greens::deep_water::reference {

namespace detail {

inline double bessel_j(int nu, double x) {
  return nu == 0 ? boost::math::cyl_bessel_j(0, x) : boost::math::cyl_bessel_j(1, x);
}

// Adaptive Gauss-Kronrod (31 points) on one smooth piece (pieces are pre-split to
// at most ~1 oscillation, where the 15-point Gauss rule is already near eps).  Bisection stops when
// |Kronrod - Gauss| <= 1e-11 * (L1 norm of the piece): for analytic integrands the
// Kronrod error is then ~ |K - G|^1.5 (QUADPACK heuristic), i.e. ~1e-16 relative.
// (Boost's own criterion is relative to the value of the piece, which over-refines
// pieces that are small because of cancellation.)  `floor` is an absolute error
// per unit length below which the piece is accepted (rounding noise level).
template <class Fn>
double gk(Fn f, double a, double b, double floor = 0.0, int depth = 14) {
  using Q = boost::math::quadrature::gauss_kronrod<double, 31>;
  double err = 0.0, l1 = 0.0;
  const double k = Q::integrate(f, a, b, 0, 0.0, &err, &l1);
  err *= 0.5 * (b - a);  // Boost reports the non-adaptive error unscaled (on [-1, 1])
  if (depth == 0 || err <= 1e-11 * l1 + floor * (b - a)) return k;
  const double mid = 0.5 * (a + b);
  return gk(f, a, mid, floor, depth - 1) + gk(f, mid, b, floor, depth - 1);
}

// H_nu^(1)(z) for |z| >= 50 from the Hankel expansion, DLMF 10.17.5:
// H^(1)(z) ~ sqrt(2/(pi z)) e^{i(z - nu pi/2 - pi/4)} sum_k i^k a_k(nu) / z^k.
inline std::complex<double> hankel1_large(int nu, std::complex<double> z) {
  const double mu = 4.0 * nu * nu;
  std::complex<double> term = 1.0, sum = 1.0;
  const std::complex<double> i(0.0, 1.0);
  for (int k = 1; k < 40; ++k) {
    const double odd = 2.0 * k - 1.0;
    term *= i * (mu - odd * odd) / (8.0 * k) / z;
    sum += term;
    if (std::abs(term) < 1e-18 * std::abs(sum)) break;
  }
  const double phase = -0.5 * nu * std::numbers::pi - 0.25 * std::numbers::pi;
  return std::sqrt(2.0 / (std::numbers::pi * z)) * std::exp(i * (z + phase)) * sum;
}

// int_0^2 PV part: int_0^1 [f(1+s) - f(1-s)] / s ds.  The difference quotient has
// rounding noise ~ eps max|f| / s with max|f| <= 1, hence the 1e-15 absolute floor
// (F itself is >= ~1e-2 in magnitude scale over the tested domain).
inline double near_pole_part(int nu, double X, double Y) {
  auto f = [&](double u) { return std::exp(-u * Y) * bessel_j(nu, u * X); };
  auto g = [&](double s) { return s == 0.0 ? 0.0 : (f(1.0 + s) - f(1.0 - s)) / s; };
  const int pieces = 1 + static_cast<int>(std::ceil(std::max(X, Y) / 4.0));
  double sum = 0.0;
  for (int k = 0; k < pieces; ++k) sum += gk(g, double(k) / pieces, double(k + 1) / pieces, 1e-15);
  return sum;
}

// Real-axis part int_2^U f(u)/(u-1) du with oscillation-aware pieces.
inline double real_axis_part(int nu, double X, double Y, double U) {
  auto h = [&](double u) { return std::exp(-u * Y) * bessel_j(nu, u * X) / (u - 1.0); };
  const double half_period = X > 0.0 ? std::numbers::pi / X : INFINITY;
  const double decay = Y > 0.0 ? 2.0 / Y : INFINITY;
  double sum = 0.0;
  for (double a = 2.0; a < U;) {
    const double b = std::min({U, a + std::min({a, half_period, decay})});
    sum += gk(h, a, b);
    a = b;
  }
  return sum;
}

// Rotated tail Re int_A^{A+i inf} e^{-uY} H_nu^(1)(uX)/(u-1) du, requires A X >= 50.
inline double rotated_tail(int nu, double X, double Y, double A) {
  auto g = [&](double s) {
    const std::complex<double> u(A, s);
    const std::complex<double> val =
        std::exp(-u * Y) * hankel1_large(nu, u * X) / (u - 1.0) * std::complex<double>(0.0, 1.0);
    return val.real();
  };
  const double smax = 45.0 / X;  // e^{-sX} < e^{-45}
  double sum = 0.0;
  const int pieces = 8;
  for (int k = 0; k < pieces; ++k) sum += gk(g, smax * k / pieces, smax * (k + 1) / pieces);
  return sum;
}

}  // namespace detail

// P_nu(X, Y) = PV int_0^inf e^{-uY} J_nu(uX)/(u-1) du, X >= 0, Y >= 0, not both 0.
inline double pv_integral(int nu, double X, double Y) {
  if (nu == 1 && X == 0.0) return 0.0;  // J1(0) = 0 identically
  const double u_decay = Y > 0.0 ? 2.0 + 40.0 / Y : INFINITY;
  const double u_rotate = X > 0.0 ? std::max(2.0, 50.0 / X) : INFINITY;
  double sum = detail::near_pole_part(nu, X, Y);
  if (u_decay <= u_rotate) return sum + detail::real_axis_part(nu, X, Y, u_decay);
  sum += detail::real_axis_part(nu, X, Y, u_rotate);
  return sum + detail::rotated_tail(nu, X, Y, u_rotate);
}

struct Reference {
  double F, dF_dX, dF_dY;
};

inline Reference wave_term(double X, double Y) {
  const double rho = std::hypot(X, Y);
  const double p0 = pv_integral(0, X, Y);
  const double p1 = pv_integral(1, X, Y);
  return {p0, -X / (rho * (rho + Y)) - p1, -1.0 / rho - p0};
}

}  // namespace hydra::greens::deep_water::reference

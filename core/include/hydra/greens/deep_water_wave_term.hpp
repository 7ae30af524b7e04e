#pragma once
// Infinite-depth free-surface pulsating-source Green function: value and gradient.
//
// ---------------------------------------------------------------------------------
// Conventions (WAMIT): time factor Re{X e^{+i omega t}}, z up, free surface z = 0,
// fluid z < 0, K = omega^2/g.  Field point x, source xi, xi' = image of xi in z = 0,
// R = horizontal distance, r = |x - xi|, r' = |x - xi'|, Z = z + zeta <= 0.
//
//   G(x, xi) = 1/r + 1/r' + 2K PV int_0^inf e^{kZ} J0(kR)/(k-K) dk - i 2 pi K e^{KZ} J0(KR)
//
// (Wehausen & Laitone 1960, "Surface waves", Handbuch der Physik IX; Newman 1985).
// The imaginary part is the outgoing-wave choice for e^{+i omega t}: at large R the
// wave part behaves as -i 2 pi K e^{KZ} H0^(2)(KR) ~ e^{-iKR}/sqrt(R), so with
// e^{i omega t} the waves travel outwards; equivalently the PV part behaves as
// -2 pi K e^{KZ} Y0(KR) (checked in the tests).  G satisfies -K G + dG/dz = 0 on z = 0.
//
// Nondimensional form: X = K R >= 0, Y = -K Z >= 0, rho = sqrt(X^2 + Y^2) = K r', and
//
//   F(X, Y) = PV int_0^inf e^{-uY} J0(uX) / (u - 1) du,
//   G - 1/r - 1/r' = 2K F(KR, -KZ) - i 2 pi K e^{KZ} J0(KR),
//   grad: dX/dx_h = K (x - xi)_h / R,  dY/dz = -K.
//
// Identities used (derived in the comments of deep_water_wave_term.cpp and the generator):
//   dF/dY + F = -1/rho                                       (u/(u-1) = 1 + 1/(u-1))
//   F(X, 0)   = -(pi/2) [H0(X) + Y0(X)]                      (Newman 1985; H0 = Struve)
//   F(X, Y)   = -(pi/2) e^{-Y} [H0(X) + Y0(X)] - int_0^Y e^{t-Y} (X^2+t^2)^{-1/2} dt
//               (Newman 1985; authors differ in the normalisation of F)
//   F(0, Y)   = -e^{-Y} Ei(Y)
//   F ~ -pi e^{-Y} Y0(X) - sum_n n! P_n(Y/rho) / rho^{n+1}   (rho -> inf; Newman 1985)
//   F = -e^{-Y} J0(X) ln(rho + Y) + T(rho, Y/rho),  T entire  (near X = Y = 0)
//
// Method (see deep_water_wave_term.cpp): no quadrature at run time.  The quarter plane is split
// into (i) polar patches rho < 3 where the logarithmic singularity is subtracted
// analytically and the entire remainder T is a tensor Chebyshev series in (rho, Y/rho);
// (ii) dyadic Cartesian boxes 3 <= rho < 32 (and the strip X < 8, Y < 48 along the
// axis) with tensor Chebyshev series of F (in X^2 next to the axis, so dF/dX vanishes
// exactly there); (iii) elsewhere: the asymptotic expansion above, truncated near its
// smallest term (error ~ e^{-rho}).  The gradient
// comes from differentiating the same series analytically.  The tables were fitted
// offline (core/tools/deep_water_wave_term/generate_deep_water_wave_term_tables.cpp) to a representation independent of
// the PV quadrature used in the tests; this is the economised-polynomial approach of Newman (1985), with our own
// subdomains and fits.
//
// References
//  J.N. Newman (1985) Algorithms for the free-surface Green function. J. Eng. Math. 19, 57-67.
//  F. Noblesse (1982) The Green function in the theory of radiation and diffraction of
//    regular water waves by a body. J. Eng. Math. 16, 137-169.
//  J.G. Telste & F. Noblesse (1986) Numerical evaluation of the Green function of
//    water-wave radiation and diffraction. J. Ship Res. 30(2), 69-84.
//  J.N. Newman (1984) Approximations for the Bessel and Struve functions. Math. Comp. 43, 551-556.
//  NIST DLMF, chapters 6 (Ei), 10 (Bessel, 10.17 Hankel expansions), 11 (Struve, 11.5.2).
// ---------------------------------------------------------------------------------

#include <Eigen/Core>

#include <complex>

namespace hydra::greens::deep_water {

// Nondimensional PV wave term and its partial derivatives.
struct WaveTermValue {
  double F, dF_dX, dF_dY;
};

// Fast production path.  Domain: X >= 0, Y >= 0, (X, Y) != (0, 0); outside it (or for
// NaN input) returns NaNs.  At (0, 0) F is logarithmically infinite: {+inf, NaN, -inf}.
// Accuracy: < 1e-10 relative to the local magnitude of each quantity (see the tests).
WaveTermValue pv_wave_term(double X, double Y);

// Value and gradient with respect to the field point x.
struct GreenValue {
  std::complex<double> G;
  Eigen::Vector3cd grad;
};

// Full G including 1/r and 1/r'.  K >= 0; K = 0 gives 1/r + 1/r', K = +infinity gives
// 1/r - 1/r'.  z, zeta <= 0 (Z = z + zeta > 0 from rounding is treated as Z = 0).
GreenValue green(const Eigen::Vector3d& x, const Eigen::Vector3d& xi, double K);

// G minus 1/r minus 1/r' (the wave part).  K = 0 -> 0, K = +infinity -> -2/r'.
GreenValue wave_part(const Eigen::Vector3d& x, const Eigen::Vector3d& xi, double K);

// Fast Bessel functions, shared by the free-surface Green functions.
// J0, J1, Y0, Y1 of x > 0 (Chebyshev fits, ~1e-15 absolute).
struct Bessel01 {
  double j0, j1, y0, y1;
};
Bessel01 bessel01(double x);
// J0 and J1 only (x >= 0), cheaper.
struct BesselJ01 {
  double j0, j1;
};
BesselJ01 bessel_j01(double x);

}  // namespace hydra::greens::deep_water

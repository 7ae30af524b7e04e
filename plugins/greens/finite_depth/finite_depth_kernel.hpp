#pragma once
// Point kernel of the "finite_depth" Green function: the pulsating source in
// water of constant depth h, for Re{X e^{+i omega t}}, z up, fluid -h < z < 0.
//
//   G = 1/r + 1/r2 + 2 PV∫_0^∞ (k+K) e^{-kh} cosh k(z+h) cosh k(ζ+h)
//                        / (k sinh kh - K cosh kh) J0(kR) dk  - i C0 J0(k0 R)
//   (Wehausen & Laitone 1960, eq. 13.18; Newman 1985, J. Eng. Math. 19, eq. 2),
//   K = omega^2/g, k0 tanh k0h = K, k_n tan k_n h = -K, r2 = |x - (ξ, η, -2h-ζ)|,
//   C0 = 2π k0 cosh k0(z+h) cosh k0(ζ+h) / (k0 h + sinh k0h cosh k0h)
//   (minus π i times the residue at k0: the outgoing wave for e^{+iωt}), and
//   equivalently John's (1950) eigenfunction series (Newman 1985, eq. 5):
//   G = -C0 [Y0(k0R) + i J0(k0R)]
//       + Σ_n 4 k_n / (k_n h + sin k_nh cos k_nh) cos k_n(z+h) cos k_n(ζ+h) K0(k_n R).
//
// Two-variable split: cosh a cosh b = (cosh(a+b) + cosh(a-b))/2, so every
// part of G is a function of (R, Z = z+ζ) plus a function of (R, d = z-ζ).
// With N(k) = e^{kZ} + e^{-k(Z+4h)} + e^{k(d-2h)} + e^{-k(d+2h)} (the first two
// terms: the Z part), C0 = 2π k0 N(k0) / (4 k0h e^{-2k0h} + 1 - e^{-4k0h})
// without overflow for any k0h.
//
// Method (the switch is on R only, at R_s = series_radius * h):
//   R >= R_s: John's series, truncated where k_n R > 36 (K0 < 1e-16 of its
//     value at 1); at most ~12 evanescent terms for R_s = h.
//   R <  R_s: G = 1/r + 1/r' + 1/r2 + Re W_deep(K) + A(R², Z) + B(R², d²)
//     - i C0 J0(k0R), where W_deep is core's deep-water wave term at the same
//     K (deep_water_wave_term.hpp): it carries the logarithmic free-surface
//     singularity, which is the same in finite depth (both integrands behave
//     as (k+K)/(k-K) e^{kZ} for large k). The remainders A (Z part) and B (d
//     part) are then analytic: the integrand of their PV integrals decays at
//     least as e^{-kh}, so their nearest singularities are images at distance
//     >= h (B at R² = -(2h-d)², d² = 4h²; A at Z = 2h, Z = -4h). Per
//     frequency they are tabulated as tensor Chebyshev series in (R²/R_s², Z/h)
//     and (R²/R_s², d²/h²), the node values coming from the series itself
//     (at the nodes R > 0.03 R_s, ~300 terms, cheap once per frequency). R² and
//     d² make the evenness exact (no kink at R = 0 or d = 0).
//   Limits: omega = 0 (K = 0): the rigid-wall G diverges in finite depth as
//     -(2/h) ln(k0 h) - iπ/h; that constant is removed, the propagating term
//     becoming -(2/h)(ln(R/(2h)) + γ) (its k0 -> 0 limit) and Im G = 0 (a net
//     source flux then sees a constant: heave added mass at omega = 0 is
//     infinite in finite depth, this is one regularisation). omega = infinity:
//     k0 -> ∞, no propagating term, k_n = (n - 1/2)π/h, G = 0 on z = 0.
#include <complex>
#include <vector>

#include <Eigen/Core>

namespace hydra::finite_depth {

// Positive root k0 h of x tanh x = Kh (Kh >= 0) and roots x_n = k_n h in
// ((n-1/2)π, nπ) of x tan x = -Kh (Kh = ∞ gives x_n = (n-1/2)π).
double propagating_root(double Kh);
double evanescent_root(int n, double Kh);

// The wave part G - 1/r - 1/r' - 1/r2 (r' to the image in z = 0) and its
// derivatives: grad with respect to the field point x, and d/dζ (the vertical
// derivative at the source: needed for the double layer, since G depends on
// z + ζ and z - ζ).
struct WavePart {
  std::complex<double> G = 0.0;
  Eigen::Vector3cd grad = Eigen::Vector3cd::Zero();
  std::complex<double> dG_dzeta = 0.0;
};

// Tensor Chebyshev series on [-1, 1]^2 with its two partial derivatives.
struct Chebyshev2 {
  int n1 = 0, n2 = 0;
  std::vector<double> c;  // c[i * n2 + j]: T_i(t) T_j(s)
  void evaluate(double t, double s, double& f, double& f_t, double& f_s) const;
};

// Everything that depends on (h, K): built once per frequency, then const.
class FrequencyKernel {
 public:
  // K = omega^2/g in [0, ∞]; series_radius = R_s / h.
  FrequencyKernel(double depth, double K, double series_radius);

  WavePart wave_part(const Eigen::Vector3d& x, const Eigen::Vector3d& xi) const;
  // The full G (with 1/r, 1/r', 1/r2) and grad_x G.
  WavePart green(const Eigen::Vector3d& x, const Eigen::Vector3d& xi) const;

  double K() const { return K_; }
  double k0() const { return k0_; }
  double k1() const { return k_.empty() ? 0.0 : k_[0]; }
  // Either form at any R > 0 (tests compare them on the seam).
  WavePart series(double dx, double dy, double z, double zeta) const;
  WavePart near(double dx, double dy, double z, double zeta) const;

 private:
  void add_propagating(double R, double z, double zeta, WavePart& w, double& dR_re, std::complex<double>& dR) const;
  void add_imaginary(double R, double z, double zeta, WavePart& w, std::complex<double>& dR) const;
  void build_tables();

  double h_, K_, Rs_;
  double k0_ = 0.0, c0_ = 0.0;  // c0_ = 2π k0 / (4 k0h e^{-2k0h} + 1 - e^{-4k0h}); K = 0: π/h/2 per N term
  std::vector<double> k_, e_;   // evanescent k_n and 4 k_n / (k_n h + sin k_nh cos k_nh)
  Chebyshev2 A_, B_;
};

}  // namespace hydra::finite_depth

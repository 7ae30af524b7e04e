// The finite-depth point kernel (finite_depth_kernel.hpp for the method).
#include "finite_depth_kernel.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <boost/math/special_functions/bessel.hpp>

#include "hydra/greens/deep_water_wave_term.hpp"
#include "hydra/util/kernel_clones.hpp"

namespace hydra::finite_depth {

namespace {

using Cd = std::complex<double>;
constexpr double kPi = std::numbers::pi;
constexpr double kEvanescentCut = 36.0;  // drop K0(k_n R) beyond k_n R = 36 (K0(36) ~ 5e-17)

// Table sizes: degrees in R²/R_s² (the slowest: the propagating-wave difference
// oscillates as K R there for K h ~ 5), in Z/h and in d²/h² (see the header).
constexpr int kDegreeR = 22, kDegreeZ = 18, kDegreeD = 14;

// K0 and K1 in double precision. Boost's default policy promotes double
// arguments to long double, whose K0, K1 (x87 expl) were half of the kernel's
// time; its 53-bit minimax approximations agree with them to 2.5 ulp over
// (0, 36] (measured at 2e6 points: 5.6e-16 relative), 9x faster.
using DoublePrecision = boost::math::policies::policy<boost::math::policies::promote_double<false>>;
double bessel_k0(double x) { return boost::math::cyl_bessel_k(0, x, DoublePrecision()); }
double bessel_k1(double x) { return boost::math::cyl_bessel_k(1, x, DoublePrecision()); }

double chebyshev_node(int i, int n) { return std::cos(kPi * (i + 0.5) / n); }

}  // namespace

double propagating_root(double Kh) {
  if (!(Kh > 0.0)) return 0.0;
  if (!std::isfinite(Kh)) return Kh;
  // x tanh x = Kh: the root lies in [max(Kh, sqrt Kh), Kh + 1] (x tanh x <= min(x, x²)).
  double lo = std::max(Kh, std::sqrt(Kh)), hi = Kh + 1.0;
  double x = Kh < 1.0 ? std::sqrt(Kh) * (1.0 + Kh / 6.0) : Kh;
  x = std::clamp(x, lo, hi);
  for (int it = 0; it < 100; ++it) {
    const double t = std::tanh(x), f = x * t - Kh;
    if (f > 0)
      hi = x;
    else
      lo = x;
    const double df = t + x * (1.0 - t * t);
    double next = x - f / df;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // Newton left the bracket: bisect
    if (std::abs(next - x) <= 1e-16 * x) return next;
    x = next;
  }
  return x;
}

double evanescent_root(int n, double Kh) {
  if (!std::isfinite(Kh)) return (n - 0.5) * kPi;
  // x = nπ - y with y in [0, π/2): (nπ - y) tan y = Kh, i.e. φ(y) = y - atan(Kh/(nπ - y)) = 0,
  // φ' = 1 - Kh/((nπ-y)² + Kh²) >= 1 - 1/(2(nπ-y)) > 0: Newton converges from any start.
  const double a = n * kPi;
  double y = std::atan(Kh / a);
  for (int it = 0; it < 60; ++it) {
    const double b = a - y, f = y - std::atan(Kh / b), df = 1.0 - Kh / (b * b + Kh * Kh);
    const double next = std::clamp(y - f / df, 0.0, 0.5 * kPi);
    if (std::abs(next - y) <= 1e-16 * a) return a - next;
    y = next;
  }
  return a - y;
}

// The contraction over t first, into one accumulator per column j (w = T(t)
// C, w_t = T'(t) C): the inner loop runs along a row of c with independent
// sums, which the compiler vectorises; then three short sums over j. Compiled
// for AVX2 + FMA too (HYDRA_KERNEL_CLONES, as core's deep-water tables).
// Results differ from the row-by-row order only by rounding.
HYDRA_KERNEL_CLONES
void Chebyshev2::evaluate(double t, double s, double& f, double& f_t, double& f_s) const {
  double Tt[32], dTt[32], Ts[32], dTs[32], w[32] = {}, w_t[32] = {};
  // T_k' = k U_{k-1} (U: second kind), two independent recurrences.
  auto fill = [](double x, int n, double* T, double* dT) {
    double u_prev = 0, u = 1;  // U_{-1}, U_0
    T[0] = 1, dT[0] = 0;
    if (n > 1) T[1] = x, dT[1] = 1;
    for (int k = 2; k < n; ++k) {
      T[k] = 2 * x * T[k - 1] - T[k - 2];
      const double u_next = 2 * x * u - u_prev;
      u_prev = u, u = u_next;
      dT[k] = k * u;
    }
  };
  fill(t, n1, Tt, dTt);
  fill(s, n2, Ts, dTs);
  for (int i = 0; i < n1; ++i) {
    const double* row = &c[static_cast<std::size_t>(i) * n2];
    const double a = Tt[i], b = dTt[i];
    for (int j = 0; j < n2; ++j) w[j] += a * row[j], w_t[j] += b * row[j];
  }
  double sum[2][3] = {};  // even and odd j: two shorter chains
  for (int j = 0; j < n2; ++j) {
    double* p = sum[j & 1];
    p[0] += w[j] * Ts[j], p[1] += w_t[j] * Ts[j], p[2] += w[j] * dTs[j];
  }
  f = sum[0][0] + sum[1][0], f_t = sum[0][1] + sum[1][1], f_s = sum[0][2] + sum[1][2];
}

FrequencyKernel::FrequencyKernel(double depth, double K, double series_radius)
    : h_(depth), K_(K), Rs_(series_radius * depth) {
  const double Kh = K * h_;
  if (K > 0 && std::isfinite(K)) {
    const double x = propagating_root(Kh);
    k0_ = x / h_;
    c0_ = 2 * kPi * k0_ / (4 * x * std::exp(-2 * x) - std::expm1(-4 * x));
  }
  // Enough evanescent modes for the series at R >= R_s (k_n >= (n - 1/2)π/h).
  const int n_far = static_cast<int>(std::ceil(kEvanescentCut * h_ / (kPi * Rs_) + 1.0));
  for (int n = 1; n <= n_far; ++n) {
    const double kn = evanescent_root(n, Kh) / h_, s = kn * h_;
    k_.push_back(kn);
    e_.push_back(8 * kn / (2 * s + std::sin(2 * s)));  // 4 k_n / (k_n h + sin k_nh cos k_nh)
  }
  build_tables();
}

// The propagating mode's real part (and its R, z, ζ derivatives) of John's
// series, -C0 Y0(k0R); at K = 0 its regularised limit -(2/h)(ln(R/2h) + γ).
void FrequencyKernel::add_propagating(double R, double z, double zeta, WavePart& w, double& dR_re, Cd& dR) const {
  (void)dR;
  if (K_ == 0.0) {
    w.G += -(2.0 / h_) * (std::log(R / (2 * h_)) + std::numbers::egamma);
    dR_re += -2.0 / (h_ * R);
    return;
  }
  if (!std::isfinite(K_)) return;
  const double Z = z + zeta, d = z - zeta, k = k0_;
  const double e1 = std::exp(k * Z), e2 = std::exp(-k * (Z + 4 * h_)), e3 = std::exp(k * (d - 2 * h_)),
               e4 = std::exp(-k * (d + 2 * h_));
  const double C = c0_ * (e1 + e2 + e3 + e4), Cz = c0_ * k * (e1 - e2 + e3 - e4), Czeta = c0_ * k * (e1 - e2 - e3 + e4);
  const auto b = hydra::greens::deep_water::bessel01(k * R);
  w.G += -C * b.y0;
  dR_re += C * k * b.y1;
  w.grad.z() += -Cz * b.y0;
  w.dG_dzeta += -Czeta * b.y0;
}

// Im G = -C0 J0(k0 R) everywhere (both forms); 0 in the two limits.
void FrequencyKernel::add_imaginary(double R, double z, double zeta, WavePart& w, Cd& dR) const {
  if (K_ == 0.0 || !std::isfinite(K_)) return;
  const double Z = z + zeta, d = z - zeta, k = k0_;
  const double e1 = std::exp(k * Z), e2 = std::exp(-k * (Z + 4 * h_)), e3 = std::exp(k * (d - 2 * h_)),
               e4 = std::exp(-k * (d + 2 * h_));
  const double C = c0_ * (e1 + e2 + e3 + e4), Cz = c0_ * k * (e1 - e2 + e3 - e4), Czeta = c0_ * k * (e1 - e2 - e3 + e4);
  const auto b = hydra::greens::deep_water::bessel_j01(k * R);
  const Cd i(0.0, 1.0);
  w.G += -i * C * b.j0;
  dR += i * C * k * b.j1;
  w.grad.z() += -i * Cz * b.j0;
  w.dG_dzeta += -i * Czeta * b.j0;
}

namespace {

// 1/r + 1/r' + 1/r2 with grad_x and d/dζ, subtracted from (far) or added to (near) the wave part.
void add_rankine(double dx, double dy, double z, double zeta, double h, double sign, WavePart& w) {
  const double R2 = dx * dx + dy * dy;
  const double v[3] = {z - zeta, z + zeta, z + zeta + 2 * h};
  const double dz_sign[3] = {-1.0, 1.0, 1.0};  // d(vertical)/dζ
  for (int k = 0; k < 3; ++k) {
    const double r = std::sqrt(R2 + v[k] * v[k]), r3 = r * r * r;
    w.G += sign / r;
    w.grad += Eigen::Vector3cd(-sign * dx / r3, -sign * dy / r3, -sign * v[k] / r3);
    w.dG_dzeta += -sign * v[k] / r3 * dz_sign[k];
  }
}

}  // namespace

WavePart FrequencyKernel::series(double dx, double dy, double z, double zeta) const {
  const double R = std::hypot(dx, dy);
  WavePart w;
  double dR_re = 0;
  Cd dR = 0;
  add_propagating(R, z, zeta, w, dR_re, dR);
  const double a_arg = z + h_, b_arg = zeta + h_;
  for (std::size_t n = 0; n < k_.size(); ++n) {
    const double k = k_[n], x = k * R;
    if (x > kEvanescentCut) break;
    const double K0 = bessel_k0(x), K1 = bessel_k1(x);
    const double ca = std::cos(k * a_arg), sa = std::sin(k * a_arg), cb = std::cos(k * b_arg), sb = std::sin(k * b_arg);
    w.G += e_[n] * ca * cb * K0;
    dR_re += -e_[n] * ca * cb * k * K1;
    w.grad.z() += -e_[n] * k * sa * cb * K0;
    w.dG_dzeta += -e_[n] * k * ca * sb * K0;
  }
  add_imaginary(R, z, zeta, w, dR);
  dR += dR_re;
  w.grad.x() += dR * (dx / R);
  w.grad.y() += dR * (dy / R);
  add_rankine(dx, dy, z, zeta, h_, -1.0, w);
  return w;
}

WavePart FrequencyKernel::near(double dx, double dy, double z, double zeta) const {
  WavePart w;
  const auto deep = hydra::greens::deep_water::wave_part(Eigen::Vector3d(dx, dy, z), Eigen::Vector3d(0, 0, zeta), K_);
  w.G = deep.G.real();
  w.grad = deep.grad.real().cast<Cd>();
  w.dG_dzeta = deep.grad.z().real();  // a function of z + ζ only
  const double R2 = dx * dx + dy * dy, d = z - zeta;
  const double t = std::min(2 * R2 / (Rs_ * Rs_) - 1.0, 1.0);
  const double s = std::clamp(1.0 + (z + zeta) / h_, -1.0, 1.0);
  const double q = std::min(2 * d * d / (h_ * h_) - 1.0, 1.0);
  double a, a_t, a_s, b, b_t, b_q;
  A_.evaluate(t, s, a, a_t, a_s);
  B_.evaluate(t, q, b, b_t, b_q);
  const double radial = 4 * (a_t + b_t) / (Rs_ * Rs_);  // d/dx_h = radial * dx_h
  w.G += a + b;
  w.grad += Eigen::Vector3cd(radial * dx, radial * dy, a_s / h_ + b_q * 4 * d / (h_ * h_));
  w.dG_dzeta += a_s / h_ - b_q * 4 * d / (h_ * h_);
  const double R = std::sqrt(R2);
  Cd dR = 0;
  add_imaginary(R, z, zeta, w, dR);
  if (R > 0) {
    w.grad.x() += dR * (dx / R);
    w.grad.y() += dR * (dy / R);
  }
  return w;
}

WavePart FrequencyKernel::wave_part(const Eigen::Vector3d& x, const Eigen::Vector3d& xi) const {
  const double dx = x.x() - xi.x(), dy = x.y() - xi.y();
  const double z = std::min(x.z(), 0.0), zeta = std::min(xi.z(), 0.0);
  return dx * dx + dy * dy >= Rs_ * Rs_ ? series(dx, dy, z, zeta) : near(dx, dy, z, zeta);
}

WavePart FrequencyKernel::green(const Eigen::Vector3d& x, const Eigen::Vector3d& xi) const {
  WavePart w = wave_part(x, xi);
  add_rankine(x.x() - xi.x(), x.y() - xi.y(), std::min(x.z(), 0.0), std::min(xi.z(), 0.0), h_, 1.0, w);
  return w;
}

// Node values of A = S_Z - 1/r' - 1/r2 - Re W_deep and B = S_d - 1/r from the
// two halves S_Z, S_d of John's series (header), fitted by Chebyshev
// interpolation at first-kind nodes (none at R = 0).
void FrequencyKernel::build_tables() {
  const double u_min = 0.5 * (1.0 + chebyshev_node(kDegreeR - 1, kDegreeR));
  const double R_min = Rs_ * std::sqrt(u_min);
  const int n_terms = static_cast<int>(std::ceil(kEvanescentCut * h_ / (kPi * R_min) + 1.0));
  std::vector<double> k(n_terms), e(n_terms);
  for (int n = 1; n <= n_terms; ++n) {
    const double s = evanescent_root(n, K_ * h_);
    k[n - 1] = s / h_;
    e[n - 1] = 8 * k[n - 1] / (2 * s + std::sin(2 * s));
  }
  std::vector<double> R(kDegreeR);
  std::vector<std::vector<double>> K0(kDegreeR, std::vector<double>(n_terms, 0.0));
  std::vector<double> Y0(kDegreeR, 0.0);
  for (int i = 0; i < kDegreeR; ++i) {
    R[i] = Rs_ * std::sqrt(0.5 * (1.0 + chebyshev_node(i, kDegreeR)));
    for (int n = 0; n < n_terms && k[n] * R[i] <= kEvanescentCut; ++n) K0[i][n] = bessel_k0(k[n] * R[i]);
    if (K_ > 0 && std::isfinite(K_)) Y0[i] = hydra::greens::deep_water::bessel01(k0_ * R[i]).y0;
  }
  // Half of the regularised K = 0 propagating term goes to each part (N(0) = 2 + 2).
  auto propagating = [&](int i, double N_half) {
    if (K_ == 0.0) return -(1.0 / h_) * (std::log(R[i] / (2 * h_)) + std::numbers::egamma);
    if (!std::isfinite(K_)) return 0.0;
    return -c0_ * N_half * Y0[i];
  };
  auto fit = [&](int n2, auto&& value) {
    Chebyshev2 t{kDegreeR, n2, std::vector<double>(static_cast<std::size_t>(kDegreeR) * n2, 0.0)};
    std::vector<double> f(static_cast<std::size_t>(kDegreeR) * n2);
    for (int i = 0; i < kDegreeR; ++i)
      for (int j = 0; j < n2; ++j) f[i * n2 + j] = value(i, chebyshev_node(j, n2));
    for (int a = 0; a < kDegreeR; ++a)
      for (int b = 0; b < n2; ++b) {
        double sum = 0;
        for (int i = 0; i < kDegreeR; ++i)
          for (int j = 0; j < n2; ++j)
            sum += f[i * n2 + j] * std::cos(kPi * a * (i + 0.5) / kDegreeR) * std::cos(kPi * b * (j + 0.5) / n2);
        t.c[a * n2 + b] = sum * (a ? 2.0 : 1.0) * (b ? 2.0 : 1.0) / (kDegreeR * n2);
      }
    return t;
  };
  A_ = fit(kDegreeZ, [&](int i, double s) {
    const double Z = h_ * (s - 1.0);
    double S = propagating(i, std::exp(k0_ * Z) + std::exp(-k0_ * (Z + 4 * h_)));
    for (int n = 0; n < n_terms; ++n) S += 0.5 * e[n] * std::cos(k[n] * (Z + 2 * h_)) * K0[i][n];
    const double deep =
        hydra::greens::deep_water::wave_part(Eigen::Vector3d(R[i], 0, Z), Eigen::Vector3d::Zero(), K_).G.real();
    return S - 1.0 / std::hypot(R[i], Z) - 1.0 / std::hypot(R[i], Z + 2 * h_) - deep;
  });
  B_ = fit(kDegreeD, [&](int i, double q) {
    const double d = h_ * std::sqrt(0.5 * (1.0 + q));
    double S = propagating(i, std::exp(k0_ * (d - 2 * h_)) + std::exp(-k0_ * (d + 2 * h_)));
    for (int n = 0; n < n_terms; ++n) S += 0.5 * e[n] * std::cos(k[n] * d) * K0[i][n];
    return S - 1.0 / std::hypot(R[i], d);
  });
}

}  // namespace hydra::finite_depth

// Deep-water free-surface Green function: fast evaluation (see wave_term.hpp for the
// definitions and references, wave_term_tables.hpp for the domain decomposition).
#include "hydra/greens/deep_water_wave_term.hpp"

#include "deep_water_wave_term_tables.hpp"
#include "hydra/util/kernel_clones.hpp"

#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>

namespace hydra::greens::deep_water {

namespace {

namespace tab = tables;
constexpr double kPi = std::numbers::pi;
constexpr double kTwoOverPi = 2.0 / std::numbers::pi;

// ---------------------------------------------------------------- Chebyshev tools

// Two-lane double vector (GCC/Clang vector extension; SSE2 on x86-64, NEON on arm64).
using v2d = double __attribute__((vector_size(16)));

[[gnu::always_inline]] inline v2d load_v2d(const double* p) {
  v2d r;
  std::memcpy(&r, p, sizeof r);  // unaligned load
  return r;
}

// Chebyshev basis T_k(t) and T_k'(t) = k U_{k-1}(t), k < N, stored as pairs
// (k, k+1) = (2m, 2m+1).  Both kinds obey P_{k+2} = 2 T_2 P_k - P_{k-2}
// (T_{k+m} + T_{k-m} = 2 T_m T_k, same for U; stable as |T_2| <= 1), so one vector
// recurrence produces two consecutive entries per step: half the latency of the
// scalar recurrence, and whole-vector stores (scalar stores re-read as vectors stall
// store forwarding).  U is kept as pairs (U_{2m-1}, U_{2m}) with U_{-1} = 0 so that
// T' needs no shuffle.
template <int N>
struct ChebyshevBasis {
  static_assert(N % 2 == 0 && N >= 4);
  v2d T[N / 2], dT[N / 2];
};

template <int N, bool kWithDerivative = true>
[[gnu::always_inline]] inline ChebyshevBasis<N> chebyshev_basis(double t) {
  constexpr int M = N / 2;
  ChebyshevBasis<N> b;
  if constexpr (!kWithDerivative) {
    const double t2 = 2.0 * t * t - 1.0;
    const v2d twice_t2 = {2.0 * t2, 2.0 * t2};
    b.T[0] = v2d{1.0, t}, b.T[1] = v2d{t2, (2.0 * t2 - 1.0) * t};
    for (int m = 2; m < M; ++m) b.T[m] = twice_t2 * b.T[m - 1] - b.T[m - 2];
    return b;
  }
  const double t2 = 2.0 * t * t - 1.0;
  const v2d twice_t2 = {2.0 * t2, 2.0 * t2};
  v2d U[M];
  b.T[0] = v2d{1.0, t}, b.T[1] = v2d{t2, (2.0 * t2 - 1.0) * t};
  U[0] = v2d{0.0, 1.0}, U[1] = v2d{2.0 * t, 2.0 * t2 + 1.0};
  for (int m = 2; m < M; ++m) {
    b.T[m] = twice_t2 * b.T[m - 1] - b.T[m - 2];
    U[m] = twice_t2 * U[m - 1] - U[m - 2];
  }
  for (int m = 0; m < M; ++m) b.dT[m] = v2d{2.0 * m, 2.0 * m + 1.0} * U[m];
  return b;
}

struct Series2 {
  double f, fu, fv;  // value and partials in the Chebyshev variables
};

// sum_ij c_ij T_i(u) T_j(v) with c stored [j * N + i]:  a_i = sum_j c_ij T_j(v) and
// b_i = sum_j c_ij T_j'(v) as vector axpys over i (no reduction), then three dot products.
template <int N>
[[gnu::always_inline]] inline Series2 chebyshev_2d(const double* c, double u, double v) {
  constexpr int M = N / 2;
  const ChebyshevBasis<N> bu = chebyshev_basis<N>(u), bv = chebyshev_basis<N>(v);
  double tv[N], dtv[N];
  std::memcpy(tv, bv.T, sizeof tv);
  std::memcpy(dtv, bv.dT, sizeof dtv);
  v2d a[M] = {}, b[M] = {};
  for (int j = 0; j < N; ++j) {
    const v2d x = {tv[j], tv[j]}, y = {dtv[j], dtv[j]};
    for (int m = 0; m < M; ++m) {
      const v2d r = load_v2d(c + j * N + 2 * m);
      a[m] += r * x;
      b[m] += r * y;
    }
  }
  v2d f = {}, fu = {}, fv = {};
  for (int m = 0; m < M; ++m) {
    f += a[m] * bu.T[m];
    fu += a[m] * bu.dT[m];
    fv += b[m] * bu.T[m];
  }
  return {f[0] + f[1], fu[0] + fu[1], fv[0] + fv[1]};
}

// M one-dimensional series sum_k c[m]_k T_k(t) sharing one basis; the vector basis and
// dot products have a shorter critical path than M Clenshaw recurrences.
template <int N, int M>
[[gnu::always_inline]] inline std::array<double, M> chebyshev_sum(const std::array<const double*, M>& c, double t) {
  const ChebyshevBasis<N> b = chebyshev_basis<N, false>(t);
  std::array<double, M> out;
  for (int m = 0; m < M; ++m) {
    v2d acc = {};
    for (int k = 0; k < N / 2; ++k) acc += load_v2d(c[m] + 2 * k) * b.T[k];
    out[m] = acc[0] + acc[1];
  }
  return out;
}

// ---------------------------------------------------------------- Bessel functions
// x <= 8: Chebyshev series in t = x^2/32 - 1 of J0, J1/x and of the regular parts
// of Y0, Y1 after removing the logarithmic terms (DLMF 10.8.2); x > 8: modulus-phase
// form with Hankel's P, Q (DLMF 10.17.3) fitted in t = 2 (8/x)^2 - 1.  (Newman 1984
// gives economised-polynomial approximations of the same kind; ours are our own fits.)

constexpr int kSmall = tab::kBesselSmallDeg, kLarge = tab::kBesselLargeDeg;

struct SmallArg {
  double j0, j1, t;
};

SmallArg j01_small(double x) {
  const double t = x * x * (1.0 / 32.0) - 1.0;
  const auto v = chebyshev_sum<kSmall, 2>({tab::bessel_j0_small, tab::bessel_j1_small}, t);
  return {v[0], x * v[1], t};
}

// Power series (DLMF 10.2.2) J0 = sum (-w)^k/(k!)^2, J1 = (x/2) sum (-w)^k/(k!(k+1)!),
// w = x^2/4, for x <= 3 (w <= 2.25: 15 terms leave < 1e-18), summed by Estrin's scheme
// (a tree instead of Horner's chain: the evaluation is latency-bound).
constexpr int kTaylor = 15;
struct TaylorJ01 {
  double j0[kTaylor], j1[kTaylor];
  constexpr TaylorJ01() : j0(), j1() {
    double fact = 1.0;  // k!
    for (int k = 0; k < kTaylor; ++k) {
      if (k > 0) fact *= k;
      const double sign = k % 2 ? -1.0 : 1.0;
      j0[k] = sign / (fact * fact);
      j1[k] = 0.5 * sign / (fact * fact * (k + 1));
    }
  }
};
constexpr TaylorJ01 kTaylorJ01{};

template <int N>
[[gnu::always_inline]] inline double estrin(const double (&c)[N], double x) {
  double v[N];
  for (int i = 0; i < N; ++i) v[i] = c[i];
  int n = N;
  for (double p = x; n > 1; p *= p) {
    const int half = n / 2;
    for (int i = 0; i < half; ++i) v[i] = v[2 * i] + v[2 * i + 1] * p;
    if (n % 2) v[half] = v[n - 1];
    n = half + n % 2;
  }
  return v[0];
}

// J0, J1 for 0 <= x <= 3.
[[gnu::always_inline]] inline SmallArg j01_taylor(double x) {
  const double w = 0.25 * x * x;
  return {estrin(kTaylorJ01.j0, w), x * estrin(kTaylorJ01.j1, w), 0.0};
}

struct Hankel {
  double cos_chi0, sin_chi0, p0, q0, p1, q1;  // cos, sin of x - pi/4 times sqrt(2/(pi x))
};

// chi0 = x - pi/4: cos chi0 = (cos x + sin x)/sqrt2, sin chi0 = (sin x - cos x)/sqrt2;
// chi1 = x - 3pi/4 = chi0 - pi/2: cos chi1 = sin chi0, sin chi1 = -cos chi0.
Hankel hankel_large(double x) {
  const double inv = 1.0 / x;
  const double t = 128.0 * inv * inv - 1.0;
  const auto v = chebyshev_sum<kLarge, 4>({tab::bessel_p0, tab::bessel_q0, tab::bessel_p1, tab::bessel_q1}, t);
  const double a = std::sqrt(inv * (1.0 / kPi));  // sqrt(2/(pi x)) / sqrt(2)
  const double c = std::cos(x), s = std::sin(x);
  return {a * (c + s), a * (s - c), v[0], v[1] * inv, v[2], v[3] * inv};
}

}  // namespace

// Bessel functions (public: finite_depth uses them too).

BesselJ01 bessel_j01(double x) {
  if (x <= 3.0) {
    const SmallArg s = j01_taylor(x);
    return {s.j0, s.j1};
  }
  if (x <= 8.0) {
    const SmallArg s = j01_small(x);
    return {s.j0, s.j1};
  }
  // J = A (P cos chi - Q sin chi)  (DLMF 10.17.3), A = sqrt(2/(pi x)).
  const Hankel h = hankel_large(x);
  return {h.p0 * h.cos_chi0 - h.q0 * h.sin_chi0, h.p1 * h.sin_chi0 + h.q1 * h.cos_chi0};
}

Bessel01 bessel01(double x) {
  if (x <= 8.0) {
    const double t = x * x * (1.0 / 32.0) - 1.0;
    const auto v = chebyshev_sum<kSmall, 4>(
        {tab::bessel_j0_small, tab::bessel_j1_small, tab::bessel_y0_small, tab::bessel_y1_small}, t);
    const double lx = std::log(x), j1 = x * v[1];
    // Y0 = (2/pi) ln(x) J0 + regular, Y1 = (2/pi)(ln(x) J1 - 1/x) + x regular (DLMF 10.8.2).
    return {v[0], j1, kTwoOverPi * lx * v[0] + v[2], kTwoOverPi * (lx * j1 - 1.0 / x) + x * v[3]};
  }
  // Y = A (P sin chi + Q cos chi)  (DLMF 10.17.4).
  const Hankel h = hankel_large(x);
  return {h.p0 * h.cos_chi0 - h.q0 * h.sin_chi0, h.p1 * h.sin_chi0 + h.q1 * h.cos_chi0,
          h.p0 * h.sin_chi0 + h.q0 * h.cos_chi0, -h.p1 * h.cos_chi0 + h.q1 * h.sin_chi0};
}

namespace {

// The three table evaluators below are each compiled twice (HYDRA_KERNEL_CLONES,
// util/kernel_clones.hpp). Fused multiply-adds in the 2-D Chebyshev sums make
// near_origin about 20% faster (bench_deep_water_wave_term, 'near': 74 -> 59 ns).

// ---------------------------------------------------------------- rho < kPolarRadius
// F = T(rho, mu) - e^{-Y} J0(X) L,  L = ln(rho + Y),  mu = Y/rho, nu = X/rho.
// T is entire in (rho, mu): F_Y + F = -1/rho integrated from the free surface gives
// F = e^{-Y}[-(pi/2)(H0 + Y0)(X) - int_0^Y e^t (X^2+t^2)^{-1/2} dt]; expanding e^t
// the log terms are ln((Y+rho)/X) * (even polynomial in X) and, together with the
// ln(X) J0(X) of Y0 (DLMF 10.8.2), they sum to -e^{-Y} J0(X) ln(rho+Y); what is left is
// a series in X^2, Y and rho, i.e. a polynomial-type (entire) function of rho and mu.
// Chain rule:  T_X = nu (T_rho - mu T_mu / rho),  T_Y = mu T_rho + nu^2 T_mu / rho,
// and d/dX L = nu/(rho+Y), d/dY L = 1/rho.  T_mu = O(rho) so T_mu/rho stays bounded.
HYDRA_KERNEL_CLONES WaveTermValue near_origin(double X, double Y, double rho) {
  constexpr double h_rho = tab::kPolarRadius / tab::kPolarRhoBands;
  constexpr double h_mu = 1.0 / tab::kPolarMuBands;
  const double inv_rho = 1.0 / rho, mu = Y * inv_rho, nu = X * inv_rho;
  const int br = std::min(static_cast<int>(rho * (1.0 / h_rho)), tab::kPolarRhoBands - 1);
  const int bm = std::min(static_cast<int>(mu * (1.0 / h_mu)), tab::kPolarMuBands - 1);
  const double u = (rho - br * h_rho) * (2.0 / h_rho) - 1.0;
  const double v = (mu - bm * h_mu) * (2.0 / h_mu) - 1.0;
  const Series2 s = chebyshev_2d<tab::kPolarDeg>(tab::polar_coef[br * tab::kPolarMuBands + bm], u, v);
  const double T_rho = s.fu * (2.0 / h_rho), T_mu_over_rho = s.fv * (2.0 / h_mu) * inv_rho;

  const SmallArg j = j01_taylor(X);  // X < kPolarRadius = 3
  const double e = std::exp(-Y), L = std::log(rho + Y);
  return {s.f - e * j.j0 * L, nu * (T_rho - mu * T_mu_over_rho) + e * (j.j1 * L - j.j0 * nu / (rho + Y)),
          mu * T_rho + nu * nu * T_mu_over_rho + e * j.j0 * (L - inv_rho)};
}

// ---------------------------------------------------------------- Cartesian boxes
HYDRA_KERNEL_CLONES WaveTermValue in_box(double X, double Y) {
  const int ix = static_cast<int>(X * (1.0 / tab::kCellSize));
  const int iy = static_cast<int>(Y * (1.0 / tab::kCellSize));
  const int k = tab::box_index[iy * tab::kCells + ix];
  const tab::Box& b = tab::boxes[k];
  const double h = 2.0 / b.size;
  const double v = (Y - b.y0) * h - 1.0;
  if (b.even) {  // u = 2 X^2 / size^2 - 1, du/dX = 4 X / size^2
    const double hw = h / b.size;
    const Series2 s = chebyshev_2d<tab::kBoxDeg>(tab::box_coef[k], X * X * hw - 1.0, v);
    return {s.f, s.fu * 2.0 * X * hw, s.fv * h};
  }
  const Series2 s = chebyshev_2d<tab::kBoxDeg>(tab::box_coef[k], (X - b.x0) * h - 1.0, v);
  return {s.f, s.fu * h, s.fv * h};
}

// ---------------------------------------------------------------- rho >= kFarRadius
// F = -pi e^{-Y} Y0(X) - sum_n n! P_n(mu) / rho^{n+1}.  Rotating the PV contour
// (J0 = Re H0^(1), u -> i t) yields the half-residue term -pi e^{-Y} Y0(X) and a
// non-oscillatory integral whose expansion in 1/rho follows from expanding 1/(u-1) in
// powers of u and int_0^inf u^n e^{-uY} J0(uX) du = n! P_n(mu)/rho^{n+1}
// (Newman 1985, far field).  The series is asymptotic and is stopped near its smallest
// term, n ~ rho, error ~ sqrt(2 pi rho) e^{-rho}/rho (~1e-13 |F| at rho = 32).
// Derivatives term by term:
//   d/dY [P_n/rho^{n+1}] = -(n+1) P_{n+1}/rho^{n+2},  d/dX [P_n/rho^{n+1}] = -nu P'_{n+1}/rho^{n+2}.
// Near the vertical axis the residue term is not the whole exponentially small part
// (Stokes smoothing: the exact F is even in X, the log of Y0 is cancelled), so the
// boxes cover the strip X < 8, Y < 48 (wave_term_tables.hpp); beyond it e^{-Y} is
// below rounding against |F| and |dF/dX|.  For Y > 40 the residue term is dropped.
//
// Legendre polynomials by Bonnet's recurrence P_{n+2} = A_n P_{n+1} - B_n P_n,
// A_n = (2n+3) mu/(n+2), B_n = (n+1)/(n+2), advanced two degrees per step:
//   P_{n+3} = (A_{n+1} A_n - B_{n+1}) P_{n+1} - A_{n+1} B_n P_n,
// so P_{n+2} and P_{n+3} come from (P_n, P_{n+1}) in parallel (the loop is bound by
// the latency of this chain).  Derivatives: P'_{n+2} = P'_n + (2n+3) P_{n+1}.
// The number of terms (even) depends on floor(rho): all n < N with N <= rho
// (optimal truncation: terms grow beyond n ~ rho) and the first omitted term,
// including the growth P'_{n+1} <= (n+1)(n+2)/2 of the dF/dX series, below 1e-16 of
// the leading one.
constexpr int kMaxPairs = 32, kTermTable = 512;
struct FarFieldTables {
  struct Pair {
    double a, b, e, b1, g;  // a_n, b_n, a_{n+1} a_n, b_{n+1}, a_{n+1} b_n   (n even)
    double k3, k5, n1, n2;  // 2n+3, 2n+5, n+1, n+2
    double c0, c1;          // (n+1)(n+2), (n+2)(n+3): c_{n+2} = c_n (n+1)(n+2) s^2
  };
  Pair pair[kMaxPairs];
  unsigned char pairs[kTermTable];
  constexpr FarFieldTables() : pair(), pairs() {
    auto a = [](int n) { return (2.0 * n + 3.0) / (n + 2.0); };
    auto b = [](int n) { return (n + 1.0) / (n + 2.0); };
    for (int k = 0; k < kMaxPairs; ++k) {
      const int n = 2 * k;
      pair[k] = {a(n),
                 b(n),
                 a(n + 1) * a(n),
                 b(n + 1),
                 a(n + 1) * b(n),
                 2.0 * n + 3,
                 2.0 * n + 5,
                 n + 1.0,
                 n + 2.0,
                 (n + 1.0) * (n + 2.0),
                 (n + 2.0) * (n + 3.0)};
    }
    for (int r = 0; r < kTermTable; ++r) {
      int N = 1;
      double omitted = 1.0 / (r + 1e-300);  // N!/r^N: first omitted term over the leading one
      while (N < 2 * kMaxPairs && N + 1 <= r && omitted * (N + 1) * (N + 2) > 1e-16) {
        ++N;
        omitted *= N / double(r);
      }
      pairs[r] = static_cast<unsigned char>((N + 1) / 2 <= r / 2 ? (N + 1) / 2 : N / 2);
    }
  }
};
constexpr FarFieldTables kFar{};

HYDRA_KERNEL_CLONES WaveTermValue far_field(double X, double Y, double rho) {
  const double s = 1.0 / rho, mu = Y * s, nu = X * s, mu2 = mu * mu, s2 = s * s;
  const int pairs = kFar.pairs[rho < kTermTable ? static_cast<int>(rho) : kTermTable - 1];
  double p0 = 1.0, p1 = mu;   // P_n, P_{n+1}
  double d0 = 0.0, d1 = 1.0;  // P_n', P_{n+1}'
  double c0 = s, c1 = s2;     // n! s^{n+1}, (n+1)! s^{n+2}
  double f = 0.0, fx = 0.0, fy = 0.0;
  for (int k = 0; k < pairs; ++k) {
    const FarFieldTables::Pair& q = kFar.pair[k];
    const double p2 = q.a * mu * p1 - q.b * p0;
    const double p3 = (q.e * mu2 - q.b1) * p1 - q.g * mu * p0;
    const double d2 = d0 + q.k3 * p1;
    const double d3 = d1 + q.k5 * p2;
    f -= c0 * p0 + c1 * p1;
    fx += c0 * d1 + c1 * d2;                // times nu s below
    fy += c0 * q.n1 * p1 + c1 * q.n2 * p2;  // times s below
    p0 = p2, p1 = p3, d0 = d2, d1 = d3;
    c0 *= q.c0 * s2, c1 *= q.c1 * s2;
  }
  WaveTermValue w{f, fx * nu * s, fy * s};
  if (Y < 40.0) {  // e^{-40} Y0 is below rounding of the series part (here X >= 8)
    const Bessel01 b = bessel01(X);
    const double e = kPi * std::exp(-Y);
    w.F -= e * b.y0;
    w.dF_dX += e * b.y1;  // d/dX(-Y0) = Y1
    w.dF_dY += e * b.y0;
  }
  return w;
}

}  // namespace

WaveTermValue pv_wave_term(double X, double Y) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  if (!(X >= 0.0 && Y >= 0.0)) return {kNaN, kNaN, kNaN};  // outside the domain (or NaN)
  const double rho2 = X * X + Y * Y;
  const double rho = std::sqrt(rho2);
  if (rho < tab::kPolarRadius) {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    if (rho == 0.0) return {kInf, kNaN, -kInf};  // F ~ -ln(rho + Y): singular point
    return near_origin(X, Y, rho);
  }
  if (tab::uses_boxes(X, Y, rho)) return in_box(X, Y);
  if (rho2 > 1e300) return {0.0, 0.0, 0.0};  // F = O(1/rho): below the smallest double
  return far_field(X, Y, rho);
}

// ---------------------------------------------------------------- dimensional G

GreenValue wave_part(const Eigen::Vector3d& x, const Eigen::Vector3d& xi, double K) {
  const Eigen::Vector3d d = x - xi;
  const double R = std::sqrt(d.x() * d.x() + d.y() * d.y());
  const double Z = std::min(0.0, x.z() + xi.z());
  GreenValue out{0.0, Eigen::Vector3cd::Zero()};
  if (K == 0.0) return out;
  if (std::isinf(K) && K > 0.0) {  // deep-frequency limit: 1/r' turns into -1/r'
    const Eigen::Vector3d dimg(d.x(), d.y(), Z);
    const double rp = dimg.norm();
    out.G = -2.0 / rp;
    out.grad = (2.0 / (rp * rp * rp) * dimg).cast<std::complex<double>>();
    return out;
  }
  const double X = K * R, Y = -K * Z;
  const WaveTermValue w = pv_wave_term(X, Y);
  const BesselJ01 j = bessel_j01(X);
  const double e = std::exp(K * Z);
  const std::complex<double> i(0.0, 1.0);
  out.G = 2.0 * K * w.F - i * (2.0 * kPi * K * e * j.j0);
  // dG/dX (per unit X): 2K F_X - i 2 pi K e (-J1);  dX/dx_h = K d_h / R.
  const std::complex<double> dG_dX = 2.0 * K * w.dF_dX + i * (2.0 * kPi * K * e * j.j1);
  if (R > 0.0) {
    const std::complex<double> g = dG_dX * (K / R);
    out.grad.x() = g * d.x();
    out.grad.y() = g * d.y();
  }
  // dY/dz = -K, d e^{KZ}/dz = K e^{KZ}.
  out.grad.z() = -2.0 * K * K * w.dF_dY - i * (2.0 * kPi * K * K * e * j.j0);
  return out;
}

GreenValue green(const Eigen::Vector3d& x, const Eigen::Vector3d& xi, double K) {
  GreenValue out = wave_part(x, xi, K);
  const Eigen::Vector3d d = x - xi;
  const Eigen::Vector3d dimg(d.x(), d.y(), x.z() + xi.z());  // x - xi'
  const double r = d.norm(), rp = dimg.norm();
  out.G += 1.0 / r + 1.0 / rp;
  const Eigen::Vector3d g = -d / (r * r * r) - dimg / (rp * rp * rp);
  out.grad += g.cast<std::complex<double>>();
  return out;
}

}  // namespace hydra::greens::deep_water

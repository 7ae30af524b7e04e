// Tests of the deep-water Green function kernel against an independent PV quadrature
// (tests/pv_reference.hpp) and against the defining properties of G.
//
// Accuracy gate (not to be loosened): every F, dF/dX, dF/dY on the test grid must
// satisfy |kernel - reference| <= 1e-6 * max(|reference|, floor), floor = 1e-3 * envelope,
// where `envelope` is the local magnitude of the quantity:
//   env_F  = 1/(1+rho) + e^{-Y} sqrt(2 pi/(1+X))
//   env_Y  = 1/(rho(1+rho)) + e^{-Y} sqrt(2 pi/(1+X))
//   env_X  = (X/rho) env_Y
// The first term is the size of the non-oscillatory part (-1/rho far away, -ln near
// the origin, and its derivatives), the second the amplitude of the wave
// -pi e^{-Y} Y0(X) ~ e^{-Y} sqrt(2 pi / X).  env_X carries the factor X/rho because
// dF/dX is odd in X and vanishes on the axis, so relative accuracy is required there
// too.  The floor thus only acts where a value is 1000 times below its envelope, i.e.
// next to a zero crossing; the test also prints the plain relative error over all
// points with a nonzero reference.
#include "deep_water_wave_term_tables.hpp"
#include "hydra/greens/deep_water_wave_term.hpp"

#include "pv_reference.hpp"

#include <gtest/gtest.h>
#include <boost/math/special_functions/bessel.hpp>
#include <boost/math/special_functions/expint.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <thread>
#include <tuple>
#include <vector>

namespace dw = hydra::greens::deep_water;
using Eigen::Vector3d;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kGate = 1e-6;  // required accuracy (hard gate)

struct Scales {
  double F, X, Y;
};

// The floor of the gate: 1e-3 of the envelope described at the top of the file.
Scales local_scale(double X, double Y) {
  constexpr double kNearZero = 1e-3;
  const double rho = std::hypot(X, Y);
  const double wave = std::exp(-Y) * std::sqrt(2.0 * kPi / (1.0 + X));
  const double sy = 1.0 / (rho * (1.0 + rho)) + wave;
  return {kNearZero * (1.0 / (1.0 + rho) + wave), kNearZero * X / rho * sy, kNearZero * sy};
}

// Test points: dense log-spaced + linear grid including 0 and 1e-6, plus values
// straddling the internal region boundaries rho = 3 and rho = 32.
std::vector<double> grid_x() {
  std::vector<double> v = {0, 1e-9, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 0.03, 0.05, 0.1,  0.2,  0.3, 0.5, 0.75,
                           1, 1.25, 1.5,  1.75, 2,    2.25, 2.5,  2.75, 2.99, 3.01, 3.25, 3.5, 3.75};
  for (double x = 4; x <= 30; x += 0.5) v.push_back(x);
  for (double x = 32.5; x <= 100; x += 2.5) v.push_back(x);
  v.insert(v.end(), {31.9, 31.99, 32.01, 32.1});
  return v;
}

std::vector<double> grid_y() {
  return {0, 1e-9, 1e-6, 1e-4, 1e-2, 0.05, 0.1, 0.2, 0.35, 0.5, 0.75, 1,  1.5,  2,    2.5, 2.99, 3.01, 3.5, 4,
          5, 6,    7,    8,    10,   12,   15,  18,  20,   22,  25,   28, 31.9, 32.1, 35,  40,   45,   50};
}

struct Point {
  double X, Y;
};

std::vector<Point> test_points() {
  std::vector<Point> pts;
  for (double x : grid_x())
    for (double y : grid_y())
      if (x > 0 || y > 0) pts.push_back({x, y});
  std::mt19937_64 rng(12345);  // plus deterministic random points over the whole domain
  std::uniform_real_distribution<double> ux(0.0, 100.0), uy(0.0, 50.0), ul(-6.0, 1.5);
  for (int k = 0; k < 300; ++k) pts.push_back({ux(rng), uy(rng)});
  for (int k = 0; k < 200; ++k) pts.push_back({std::pow(10.0, ul(rng)), std::pow(10.0, ul(rng))});
  return pts;
}

// Reference values computed on two threads (the quadrature dominates the run time).
std::vector<dw::reference::Reference> reference_values(const std::vector<Point>& pts) {
  std::vector<dw::reference::Reference> ref(pts.size());
  auto work = [&](size_t begin, size_t step) {
    for (size_t k = begin; k < pts.size(); k += step) ref[k] = dw::reference::wave_term(pts[k].X, pts[k].Y);
  };
  std::thread t(work, 1, 2);
  work(0, 2);
  t.join();
  return ref;
}

struct ErrorStats {
  double worst_scaled = 0;  // max err / max(|ref|, floor)  (the gated quantity)
  double worst_pure = 0;    // max err / |ref| over all points with ref != 0
  int floored = 0;          // points where |ref| < floor (next to a zero crossing)
  Point where{0, 0}, where_pure{0, 0};
  void add(double err, double ref, double scale, Point p) {
    if (std::abs(ref) < scale) ++floored;
    if (err == 0) return;
    if (ref != 0 && err / std::abs(ref) > worst_pure) worst_pure = err / std::abs(ref), where_pure = p;
    const double scaled = err / std::max(std::abs(ref), scale);
    if (scaled > worst_scaled) worst_scaled = scaled, where = p;
  }
};

}  // namespace

// The cell index must send every point where the boxes are used (kPolarRadius <= rho <
// kFarRadius, plus the axis strip) to a box that contains it (else it would read box -1).
TEST(Tables, CellIndexCoversBoxRegion) {
  namespace tab = dw::tables;
  for (int iy = 0; iy < tab::kCells; ++iy)
    for (int ix = 0; ix < tab::kCells; ++ix) {
      const double x0 = ix * tab::kCellSize, y0 = iy * tab::kCellSize;
      const bool needed = (std::hypot(x0, y0) < tab::kFarRadius || (x0 < tab::kAxisStripX && y0 < tab::kAxisStripY)) &&
                          std::hypot(x0 + tab::kCellSize, y0 + tab::kCellSize) >= tab::kPolarRadius;
      const int k = tab::box_index[iy * tab::kCells + ix];
      if (!needed) continue;
      ASSERT_GE(k, 0) << "cell " << ix << "," << iy;
      ASSERT_LT(k, tab::kBoxCount);
      const tab::Box& b = tab::boxes[k];
      EXPECT_TRUE(b.x0 <= x0 && x0 + tab::kCellSize <= b.x0 + b.size && b.y0 <= y0 &&
                  y0 + tab::kCellSize <= b.y0 + b.size);
      EXPECT_EQ(b.even, b.x0 == 0.0 ? 1 : 0);
    }
}

// Fast Bessel functions vs Boost.Math: 1e-14 absolute relative to the modulus
// sqrt(J^2+Y^2) (the fits are ~1e-15; this is what the wave term needs).
TEST(Bessel, MatchesBoost) {
  double worst = 0;
  for (double x = 1e-4; x < 300; x *= 1.01) {
    const auto b = dw::bessel01(x);
    const auto j = dw::bessel_j01(x);
    const double j0 = boost::math::cyl_bessel_j(0, x), j1 = boost::math::cyl_bessel_j(1, x);
    const double y0 = boost::math::cyl_neumann(0, x), y1 = boost::math::cyl_neumann(1, x);
    const double m0 = std::hypot(j0, y0), m1 = std::hypot(j1, y1);
    worst = std::max({worst, std::abs(b.j0 - j0) / m0, std::abs(b.y0 - y0) / m0, std::abs(b.j1 - j1) / m1,
                      std::abs(b.y1 - y1) / m1});
    worst = std::max({worst, std::abs(j.j0 - j0) / m0, std::abs(j.j1 - j1) / m1});
  }
  std::printf("[bessel] worst error / modulus = %.2e\n", worst);
  EXPECT_LT(worst, 1e-14);
}

// The gate: F, dF/dX, dF/dY against the independent PV quadrature over X in [0, 100],
// Y in [0, 50] (grid incl. 0 and 1e-6, plus random points), 1e-6 as defined above.
TEST(WaveTerm, MatchesPrincipalValueQuadrature) {
  const auto pts = test_points();
  const auto ref = reference_values(pts);
  ErrorStats sF, sX, sY;
  for (size_t k = 0; k < pts.size(); ++k) {
    const auto [X, Y] = pts[k];
    const dw::WaveTermValue w = dw::pv_wave_term(X, Y);
    const Scales sc = local_scale(X, Y);
    sF.add(std::abs(w.F - ref[k].F), ref[k].F, sc.F, pts[k]);
    sX.add(std::abs(w.dF_dX - ref[k].dF_dX), ref[k].dF_dX, sc.X, pts[k]);
    sY.add(std::abs(w.dF_dY - ref[k].dF_dY), ref[k].dF_dY, sc.Y, pts[k]);
    ASSERT_LE(std::abs(w.F - ref[k].F), kGate * std::max(std::abs(ref[k].F), sc.F)) << X << " " << Y;
    ASSERT_LE(std::abs(w.dF_dX - ref[k].dF_dX), kGate * std::max(std::abs(ref[k].dF_dX), sc.X)) << X << " " << Y;
    ASSERT_LE(std::abs(w.dF_dY - ref[k].dF_dY), kGate * std::max(std::abs(ref[k].dF_dY), sc.Y)) << X << " " << Y;
  }
  std::printf("[grid] %zu points\n", pts.size());
  for (auto [name, s] : {std::pair{"F    ", sF}, {"dF/dX", sX}, {"dF/dY", sY}})
    std::printf(
        "[grid] %s max err/max(|ref|,floor) = %.2e at (%g, %g); floor active at %d points; "
        "max err/|ref| over all ref != 0: %.2e at (%g, %g)\n",
        name, s.worst_scaled, s.where.X, s.where.Y, s.floored, s.worst_pure, s.where_pure.X, s.where_pure.Y);
}

// Beyond the gated domain (X up to 1000, Y up to 300) the far-field expansion is used
// alone; same criterion as above, on a sparse set (the quadrature is costly there).
TEST(WaveTerm, MatchesQuadratureBeyondTestedDomain) {
  double worst = 0;
  for (double X : {0.0, 0.5, 5.0, 60.0, 150.0, 400.0, 1000.0})
    for (double Y : {0.0, 0.3, 3.0, 45.0, 80.0, 300.0}) {
      if (X == 0 && Y == 0) continue;
      const auto ref = dw::reference::wave_term(X, Y);
      const auto w = dw::pv_wave_term(X, Y);
      const Scales sc = local_scale(X, Y);
      for (auto [val, r, scale] :
           {std::tuple{w.F, ref.F, sc.F}, {w.dF_dX, ref.dF_dX, sc.X}, {w.dF_dY, ref.dF_dY, sc.Y}}) {
        const double err = std::abs(val - r), e = err == 0 ? 0.0 : err / std::max(std::abs(r), scale);
        worst = std::max(worst, e);
        EXPECT_LE(e, kGate) << X << " " << Y;
      }
    }
  std::printf("[beyond] max err/max(|ref|,floor) = %.2e\n", worst);
}

// Outside the domain (negative or NaN arguments) the kernel returns NaN instead of
// reading outside its tables; the origin is the logarithmic singularity.
TEST(WaveTerm, DomainGuards) {
  EXPECT_TRUE(std::isnan(dw::pv_wave_term(-1.0, 1.0).F));
  EXPECT_TRUE(std::isnan(dw::pv_wave_term(1.0, -1.0).dF_dY));
  EXPECT_TRUE(std::isnan(dw::pv_wave_term(std::nan(""), 1.0).dF_dX));
  EXPECT_EQ(dw::pv_wave_term(0.0, 0.0).F, std::numeric_limits<double>::infinity());
  const auto huge = dw::pv_wave_term(1e200, 0.0);
  EXPECT_EQ(huge.F, 0.0);
}

// On the axis the PV integral is elementary: F(0, Y) = -e^{-Y} Ei(Y) (DLMF 6.2.5),
// dF/dY = -1/Y - F, and dF/dX = 0 exactly (F is even in X).  Relative 1e-9: what the
// tables deliver, independent of the quadrature.
TEST(WaveTerm, AxisClosedForm) {
  for (double Y = 1e-8; Y < 200; Y *= 1.3) {
    const double F = -std::exp(-Y) * boost::math::expint(Y);
    const dw::WaveTermValue w = dw::pv_wave_term(0.0, Y);
    EXPECT_NEAR(w.F, F, 1e-9 * std::abs(F)) << Y;
    EXPECT_NEAR(w.dF_dY, -1.0 / Y - F, 1e-9 * std::abs(1.0 / Y + F) + 1e-15 / Y) << Y;
    EXPECT_EQ(w.dF_dX, 0.0);
  }
}

// The kernel switches representation at rho = 3, rho = 32, the axis strip (X = 8,
// Y = 48), polar band and box edges: the value
// and derivatives must be continuous there to the table accuracy (1e-10 of the
// envelope, i.e. 1e-7 of the floor).
TEST(WaveTerm, ContinuousAcrossInternalBoundaries) {
  auto check = [](double X0, double Y0, double dX, double dY) {
    const auto a = dw::pv_wave_term(X0 - dX, Y0 - dY), b = dw::pv_wave_term(X0 + dX, Y0 + dY);
    const Scales s = local_scale(X0, Y0);
    EXPECT_NEAR(a.F, b.F, 1e-7 * s.F) << X0 << " " << Y0;
    EXPECT_NEAR(a.dF_dX, b.dF_dX, 1e-7 * s.Y) << X0 << " " << Y0;
    EXPECT_NEAR(a.dF_dY, b.dF_dY, 1e-7 * s.Y) << X0 << " " << Y0;
  };
  const double eps = 1e-13;
  for (double th = 0; th <= kPi / 2; th += kPi / 64)
    for (double r : {dw::tables::kPolarRadius, dw::tables::kFarRadius})
      check(r * std::sin(th), r * std::cos(th), eps * std::sin(th), eps * std::cos(th));
  for (double th = 0; th <= kPi / 2; th += kPi / 64)  // polar band edge rho = 1.5
    check(1.5 * std::sin(th), 1.5 * std::cos(th), eps * std::sin(th), eps * std::cos(th));
  for (double r = 0.01; r < 3; r *= 1.2)  // polar band edge mu = 0.5 (theta = 60 deg)
    check(r * std::sin(kPi / 3), r * 0.5, -eps * 0.5, eps * std::sin(kPi / 3));
  for (double e = 0.5; e < 32; e += 0.5)  // box edges
    for (double t = 0.25; t < 32; t += 0.5) {
      if (std::hypot(e, t) > 3.1 && std::hypot(e, t) < 31.9) check(e, t, eps, 0), check(t, e, 0, eps);
    }
  for (double y = 32.25; y < 48; y += 0.5) check(8.0, y, eps, 0);  // axis strip edges
  for (double x = 0.25; x < 8; x += 0.5) check(x, 48.0, 0, eps);
}

namespace {

// Central differences of the kernel's gradient.
std::complex<double> laplacian_fd(const Vector3d& x, const Vector3d& xi, double K, double h, double& magnitude) {
  std::complex<double> lap = 0;
  magnitude = 0;
  for (int k = 0; k < 3; ++k) {
    Vector3d p = x, m = x;
    p[k] += h, m[k] -= h;
    const std::complex<double> term = (dw::wave_part(p, xi, K).grad[k] - dw::wave_part(m, xi, K).grad[k]) / (2.0 * h);
    lap += term;
    magnitude += std::abs(term);
  }
  return lap;
}

}  // namespace

// The wave part is harmonic in the fluid (both 1/r and 1/r' are).  Central differences
// with h = 1e-4 min(r', 1/K): truncation ~ (h/L)^2 = 1e-8, rounding ~ 1e-12 L/h = 1e-8,
// hence 1e-6 relative to the sum of the three |d2G/dx_k^2|.
TEST(Green, SatisfiesLaplaceEquation) {
  const double K = 0.7;
  const Vector3d xi(0.3, -0.2, -0.4);
  for (double kr : {0.05, 0.8, 2.5, 4.0, 12.0, 26.0, 35.0, 80.0})
    for (double kz : {-0.02, -0.6, -2.0, -5.0, -20.0}) {
      const double R = kr / K, Z = kz / K;
      const Vector3d x(xi.x() + 0.6 * R, xi.y() + 0.8 * R, Z - xi.z());
      const double L = std::min(std::hypot(R, Z), 1.0 / K);
      double mag = 0;
      const auto lap = laplacian_fd(x, xi, K, 1e-4 * L, mag);
      EXPECT_LT(std::abs(lap), 1e-6 * mag) << "KR=" << kr << " KZ=" << kz;
    }
}

// Linearised free-surface condition -K G + dG/dz = 0 on z = 0 for the full G (with
// 1/r + 1/r'), source below.  It tests F + dF/dY = -1/rho at Y = 0 and the imaginary
// part; 1e-9 relative to K|G| + |dG/dz| (table accuracy with margin).
TEST(Green, SatisfiesFreeSurfaceCondition) {
  for (double K : {0.01, 0.5, 2.0, 30.0})
    for (double R : {0.0, 0.01, 0.3, 1.0, 4.0, 15.0, 60.0})
      for (double zeta : {-1e-3, -0.1, -1.0, -7.0}) {
        const Vector3d xi(1.0, 2.0, zeta), x(1.0 + R, 2.0, 0.0);
        const auto g = dw::green(x, xi, K);
        const std::complex<double> res = -K * g.G + g.grad.z();
        EXPECT_LT(std::abs(res), 1e-9 * (K * std::abs(g.G) + std::abs(g.grad.z())))
            << "K=" << K << " R=" << R << " zeta=" << zeta;
      }
}

// Reciprocity G(x, xi) = G(xi, x): R and Z = z + zeta are symmetric, so it holds to
// rounding; the horizontal gradient is odd under the exchange.
TEST(Green, IsSymmetric) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> h(-20, 20), v(-10, 0);
  for (int k = 0; k < 200; ++k) {
    const Vector3d x(h(rng), h(rng), v(rng)), xi(h(rng), h(rng), v(rng));
    const auto a = dw::green(x, xi, 0.8), b = dw::green(xi, x, 0.8);
    EXPECT_NEAR(std::abs(a.G - b.G), 0.0, 1e-14 * std::abs(a.G));
    EXPECT_NEAR(std::abs(a.grad.x() + b.grad.x()), 0.0, 1e-14 * a.grad.norm());
    EXPECT_NEAR(std::abs(a.grad.y() + b.grad.y()), 0.0, 1e-14 * a.grad.norm());
  }
}

// The gradient is the derivative of the value (chain rule, dX/dx, dY/dz = -K):
// central differences with h = 1e-5 L, tolerance 1e-7 |grad| (FD error ~ (h/L)^2 + 1e-12 L/h).
TEST(Green, GradientMatchesFiniteDifferences) {
  const double K = 1.3;
  const Vector3d xi(-0.5, 0.25, -0.3);
  for (double kr : {0.0, 0.02, 1.0, 3.5, 10.0, 30.0})
    for (double kz : {-0.01, -1.0, -8.0, -40.0}) {
      const Vector3d x(xi.x() + 0.28 * kr / K, xi.y() + 0.96 * kr / K, kz / K - xi.z());
      const double L = std::min(std::hypot(kr, kz) / K, 1.0 / K), h = 1e-5 * L;
      const auto g = dw::wave_part(x, xi, K);
      for (int k = 0; k < 3; ++k) {
        Vector3d p = x, m = x;
        p[k] += h, m[k] -= h;
        const std::complex<double> fd = (dw::wave_part(p, xi, K).G - dw::wave_part(m, xi, K).G) / (2 * h);
        EXPECT_LT(std::abs(fd - g.grad[k]), 1e-7 * g.grad.norm() + 1e-12) << "KR=" << kr << " KZ=" << kz << " k=" << k;
      }
    }
}

// Outgoing-wave condition: far away the wave part tends to -i 2 pi K e^{KZ} H0^(2)(KR)
// (H0^(2) ~ e^{-iKR}: outgoing with e^{+i omega t}).  The remainder is the non-oscillatory
// 2K[F + pi e^{-Y} Y0] = -2/r' + O(1/(K r'^2)), which is also checked, so the test fails
// if the sign of the imaginary part or of the Y0 term were wrong.  Im G must equal
// -2 pi K e^{KZ} J0(KR) to rounding.
TEST(Green, FarFieldIsOutgoingWave) {
  const double K = 0.9;
  for (double kz : {0.0, -0.5, -2.0})
    for (double kr : {30.0, 60.0, 120.0, 500.0, 2000.0}) {
      const double R = kr / K, Z = kz / K;
      const Vector3d xi(0, 0, Z / 2), x(R, 0, Z / 2);
      const auto w = dw::wave_part(x, xi, K);
      const double e = std::exp(K * Z), rp = std::hypot(R, Z);
      const std::complex<double> h2(boost::math::cyl_bessel_j(0, kr), -boost::math::cyl_neumann(0, kr));
      const std::complex<double> asym = std::complex<double>(0, -2 * kPi * K * e) * h2;
      const double mu = -Z / rp, rho = K * rp;
      EXPECT_LT(std::abs(w.G - asym + 2.0 / rp), 2 * K * (std::abs(mu) + 3.0 / rho) / (rho * rho)) << kr << " " << kz;
      EXPECT_NEAR(w.G.imag(), -2 * kPi * K * e * boost::math::cyl_bessel_j(0, kr), 1e-13 * K);
    }
}

// K -> 0: the wave part vanishes like 2K ln(K r') (F ~ -ln(rho + Y)); K = 0 exactly
// gives 1/r + 1/r'.  K -> infinity: 2K F(K R, -K Z) = -2/r' + O(1/(K r'^2)) and K = inf
// exactly gives 1/r - 1/r' (rigid-lid-free "high-frequency" limit).
TEST(Green, LimitsInK) {
  const Vector3d xi(0.2, 0.1, -0.7), x(1.5, -0.4, -0.3);
  const double r = (x - xi).norm(), rp = Vector3d(x.x() - xi.x(), x.y() - xi.y(), x.z() + xi.z()).norm();
  const auto g0 = dw::green(x, xi, 0.0);
  EXPECT_DOUBLE_EQ(g0.G.real(), 1 / r + 1 / rp);
  EXPECT_EQ(g0.G.imag(), 0.0);
  for (double K = 1e-3; K > 1e-12; K /= 10) {
    const auto w = dw::wave_part(x, xi, K);
    EXPECT_LT(std::abs(w.G), 2 * K * (std::abs(std::log(K * rp)) + 4 * kPi)) << K;
    EXPECT_LT(std::abs(dw::green(x, xi, K).G - g0.G), 2 * K * (std::abs(std::log(K * rp)) + 4 * kPi)) << K;
  }
  const double inf = std::numeric_limits<double>::infinity();
  const auto ginf = dw::green(x, xi, inf);
  EXPECT_NEAR(ginf.G.real(), 1 / r - 1 / rp, 1e-15);
  EXPECT_EQ(ginf.G.imag(), 0.0);
  EXPECT_NEAR(dw::wave_part(x, xi, inf).G.real(), -2 / rp, 1e-15);
  for (double K = 1e2; K <= 1e10; K *= 10) {
    const auto g = dw::green(x, xi, K);
    EXPECT_LT(std::abs(g.G - ginf.G), 4.0 / (K * rp * rp)) << K;
    EXPECT_LT((g.grad - ginf.grad).norm(), 12.0 / (K * rp * rp * rp)) << K;
  }
}

// On the vertical axis (R = 0) the horizontal gradient vanishes and the value is the
// closed form 2K[-e^{-Y}Ei(Y)] - i 2 pi K e^{KZ}.
TEST(Green, OnVerticalAxis) {
  const double K = 2.0;
  const Vector3d xi(1.0, -1.0, -0.25), x(1.0, -1.0, -0.5);
  const auto w = dw::wave_part(x, xi, K);
  const double Y = 1.5;
  EXPECT_NEAR(w.G.real(), -2 * K * std::exp(-Y) * boost::math::expint(Y), 1e-10);
  EXPECT_NEAR(w.G.imag(), -2 * kPi * K * std::exp(-Y), 1e-13);
  EXPECT_EQ(w.grad.x(), 0.0);
  EXPECT_EQ(w.grad.y(), 0.0);
}

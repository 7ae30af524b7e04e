// Exact Rankine panel integrals (core/bem/rankine): S = ∫1/r, ∇S, D = ∫∂(1/r)/∂n
// against independent adaptive 2-D quadrature, closed forms, the far-field
// expansion and the solid-angle identity of closed surfaces.
//
// Reference values: adaptive Gauss-Kronrod quadrature (boost::math::quadrature,
// 31 points, relative tolerance 1e-12 on the Kronrod-Gauss difference, which
// overestimates the Kronrod error by orders of magnitude for smooth integrands)
// of the kernels over the panel in polar coordinates (ρ, θ) about the foot of
// the perpendicular from x: the panel is the signed sum of the triangles
// (foot, V_k, V_k+1), each ∫dθ ∫ f ρ dρ. The area element's ρ removes the 1/r
// singularity, and the ρ interval is split at |z| and integrated in log ρ beyond
// it, so that the integrands are smooth at any height (1e-6 above the panel
// included). For x on the panel's own plane the in-plane kernel is 1/ρ about
// every apex; the reference is then the principal-value form S = ∫ ρ_max(θ) dθ,
// ∇S = ∫ (cos θ, sin θ) log ρ_max(θ) dθ (the log ε terms cancel over a full
// turn, or over the triangles' zero net turn for x outside).
// The triangles are those of the closed-form solid angle, but the reference
// integrates the kernels over them numerically and shares no closed-form
// expression with the code under test (the closed-form checks below and the
// closed-surface identities are independent of both). The test
// tolerance 1e-10 leaves two decades above the quadrature's accuracy (the
// measured agreement, printed by the tests, is 2e-13 or better), and the
// closed forms' round-off is ~1e-14 (their edge terms cancel by at most the
// distance/diameter ratio, < 20 here). Random points near the plane stay
// |z| >= 0.01 diameter away from it: for x outside the panel the signed
// triangles cancel by ~diameter/|z| in the reference.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <boost/math/quadrature/gauss_kronrod.hpp>

#include "hydra/bem/rankine.hpp"
#include "hydra/testing/meshes.hpp"

using hydra::Mesh;
using hydra::Panel;
using hydra::Vec3;
using hydra::bem::kDefaultFarRatio;
using hydra::bem::make_panel_geometry;
using hydra::bem::PanelGeometry;
using hydra::bem::rankine;
using hydra::bem::rankine_exact;
using hydra::bem::rankine_far;
using hydra::bem::RankineIntegrals;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTol = 1e-10;  // see the header comment

using V2 = std::array<double, 2>;

// A flat convex polygon given in its own 2-D coordinates (anticlockwise) and
// placed in space by an orthonormal frame: xi = o + s a + t b, normal a x b.
struct TestPanel {
  std::vector<V2> poly;
  Vec3 o = Vec3::Zero(), a = Vec3::UnitX(), b = Vec3::UnitY();
  Vec3 normal() const { return a.cross(b); }
  Vec3 point(double s, double t) const { return o + s * a + t * b; }
  Panel panel() const {
    std::array<Vec3, 4> v;
    const int n = static_cast<int>(poly.size());
    for (int k = 0; k < n; ++k) v[k] = point(poly[k][0], poly[k][1]);
    if (n == 3) v[3] = v[2];
    return hydra::make_panel(v, n);
  }
};

// Rotation of the axes by Euler-like angles, for panels in general position.
TestPanel placed(std::vector<V2> poly, double alpha, double beta, const Vec3& o) {
  TestPanel p;
  p.poly = std::move(poly);
  const Eigen::Matrix3d r =
      (Eigen::AngleAxisd(alpha, Vec3::UnitZ()) * Eigen::AngleAxisd(beta, Vec3(1, 1, 0).normalized()))
          .toRotationMatrix();
  p.a = r.col(0);
  p.b = r.col(1);
  p.o = o;
  return p;
}

TestPanel unit_square() {  // side 1, centred at the origin, in z = 0, normal +z
  TestPanel p;
  p.poly = {{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}};
  return p;
}

template <class F>
double gk(F f, double lo, double hi, double tol = 1e-12, int depth = 12) {
  if (!(hi > lo)) return 0.0;
  double err = 0.0;
  return boost::math::quadrature::gauss_kronrod<double, 31>::integrate(f, lo, hi, depth, tol, &err);
}

// Reference S and in-plane ∇S for x on the panel's own plane, by the polar
// form about x (S = ∫ ρmax dθ, ∇S = PV ∫ (cos, sin) log ρmax dθ). Edges whose
// line contains x contribute nothing (their triangle is degenerate).
RankineIntegrals reference_on_plane(const TestPanel& p, double sp, double tp) {
  RankineIntegrals r;
  double gs = 0.0, gt = 0.0;
  const int n = static_cast<int>(p.poly.size());
  for (int k = 0; k < n; ++k) {
    const V2 A = {p.poly[k][0] - sp, p.poly[k][1] - tp};
    const V2 B = {p.poly[(k + 1) % n][0] - sp, p.poly[(k + 1) % n][1] - tp};
    const double cross = A[0] * B[1] - A[1] * B[0];
    if (std::abs(cross) < 1e-300) continue;
    const double ex = B[0] - A[0], ey = B[1] - A[1], len = std::hypot(ex, ey);
    const double mx = ey / len, my = -ex / len;  // outward normal
    const double h = A[0] * mx + A[1] * my;      // distance of x from the edge line
    const double th0 = std::atan2(A[1], A[0]);
    const double sweep = std::atan2(cross, A[0] * B[0] + A[1] * B[1]);
    auto rho = [&](double th) { return h / (std::cos(th) * mx + std::sin(th) * my); };
    const double lo = std::min(th0, th0 + sweep), hi = std::max(th0, th0 + sweep);
    const double sign = sweep > 0 ? 1.0 : -1.0;
    r.source += sign * gk([&](double th) { return rho(th); }, lo, hi);
    gs += sign * gk([&](double th) { return std::cos(th) * std::log(rho(th)); }, lo, hi);
    gt += sign * gk([&](double th) { return std::sin(th) * std::log(rho(th)); }, lo, hi);
  }
  r.source_gradient = gs * p.a + gt * p.b;
  return r;
}

// Reference S and G = ∇S = ∫ (xi - y)/|y - xi|^3 dS by quadrature in polar
// coordinates (ρ, θ) about the projection of y on the panel's plane: the
// polygon is the signed sum of the triangles (projection, V_k, V_k+1), each
// ∫dθ ∫_0^ρmax(θ) f ρ dρ with adaptive Gauss-Kronrod on both levels (the ρ
// interval split at ρ = |z|, where the near-singular kernels change scale, and
// integrated in log ρ beyond it).
// The factor ρ of the area element removes the 1/r singularity, so the
// integrands are smooth for any height z, including just above the panel.
RankineIntegrals polar_reference(const TestPanel& p, const Vec3& y) {
  const double sp = (y - p.o).dot(p.a), tp = (y - p.o).dot(p.b), z = (y - p.o).dot(p.normal());
  // On the plane the in-plane kernel is 1/ρ about the apex of every triangle:
  // the principal-value form (whose log ε terms cancel) is used instead.
  if (z == 0.0) return reference_on_plane(p, sp, tp);
  const int n = static_cast<int>(p.poly.size());
  double sum[4] = {0, 0, 0, 0};  // S, G·a, G·b, G·n
  for (int k = 0; k < n; ++k) {
    const V2 A = {p.poly[k][0] - sp, p.poly[k][1] - tp};
    const V2 B = {p.poly[(k + 1) % n][0] - sp, p.poly[(k + 1) % n][1] - tp};
    const double cross = A[0] * B[1] - A[1] * B[0];
    if (std::abs(cross) <= 1e-15 * std::hypot(A[0], A[1]) * std::hypot(B[0], B[1])) continue;  // degenerate
    const double ex = B[0] - A[0], ey = B[1] - A[1], len = std::hypot(ex, ey);
    const double mx = ey / len, my = -ex / len;  // outward normal of the edge
    const double h = A[0] * mx + A[1] * my;      // distance of the projection from the edge line
    const double th0 = std::atan2(A[1], A[0]);
    const double sweep = std::atan2(cross, A[0] * B[0] + A[1] * B[1]);
    const double lo = std::min(th0, th0 + sweep), hi = std::max(th0, th0 + sweep);
    const double sign = sweep > 0 ? 1.0 : -1.0;
    for (int q = 0; q < 4; ++q) {
      sum[q] += sign * gk(
                           [&](double th) {
                             const double c = std::cos(th), s = std::sin(th);
                             const double rho_max = h / (c * mx + s * my);
                             auto f = [&](double rho) {
                               const double r2 = rho * rho + z * z, r = std::sqrt(r2);
                               switch (q) {
                                 case 0:
                                   return rho / r;
                                 case 1:
                                   return rho * rho * c / (r2 * r);
                                 case 2:
                                   return rho * rho * s / (r2 * r);
                                 default:
                                   return -z * rho / (r2 * r);
                               }
                             };
                             const double az = std::abs(z);
                             // Beyond ρ = |z| the kernels vary on the scale ρ itself: integrate in log ρ.
                             auto f_log = [&](double lr) {
                               const double rho = std::exp(lr);
                               return f(rho) * rho;
                             };
                             if (az > 0.0 && az < rho_max)
                               return gk(f, 0.0, az) + gk(f_log, std::log(az), std::log(rho_max));
                             return gk(f, 0.0, rho_max);
                           },
                           lo, hi);
    }
  }
  RankineIntegrals r;
  r.source = sum[0];
  r.source_gradient = sum[1] * p.a + sum[2] * p.b + sum[3] * p.normal();
  r.dipole = -sum[3];  // D = ∫ n·(y - xi)/r^3 = -G·n
  return r;
}

// Reference S, ∇S, D at x. `image` integrates the image kernel 1/|x - M xi|
// (M = diag(1, 1, -1)) instead, with the derivative along the original normal
// at the original point: 1/|x - M xi| = 1/|y - xi| with y = M x, ∇_x = M ∇_y,
// and ∂/∂n_xi (1/|x - M xi|) = n·M(x - M xi)/|.|^3 = n·(y - xi)/|y - xi|^3.
RankineIntegrals reference(const TestPanel& p, const Vec3& x, bool image = false) {
  if (!image) return polar_reference(p, x);
  const Eigen::Vector3d m(1.0, 1.0, -1.0);
  RankineIntegrals r = polar_reference(p, Vec3(x.cwiseProduct(m)));
  r.source_gradient = Vec3(r.source_gradient.cwiseProduct(m));
  return r;
}

double rel_err(double a, double b) { return std::abs(a - b) / std::abs(b); }
double rel_err(const Vec3& a, const Vec3& b) { return (a - b).norm() / b.norm(); }

// Largest errors seen by expect_matches, printed by the quadrature tests.
struct Worst {
  double s = 0, g = 0, d = 0;
};
Worst& worst_seen() {
  static Worst w;
  return w;
}
void print_worst(const char* what) {
  Worst& w = worst_seen();
  std::printf("[ rankine exact ] %s: max rel. error vs quadrature S %.1e  grad S %.1e  D %.1e\n", what, w.s, w.g, w.d);
  w = Worst{};
}

// Compares every field; D relative to |D| (its kernel has one sign for a given
// side, so the quadrature is relatively accurate), or absolutely when D = 0.
void expect_matches(const RankineIntegrals& got, const RankineIntegrals& want, double tol, const char* what) {
  SCOPED_TRACE(what);
  Worst& w = worst_seen();
  w.s = std::max(w.s, rel_err(got.source, want.source));
  w.g = std::max(w.g, rel_err(got.source_gradient, want.source_gradient));
  EXPECT_LT(rel_err(got.source, want.source), tol) << got.source << " vs " << want.source;
  EXPECT_LT(rel_err(got.source_gradient, want.source_gradient), tol)
      << got.source_gradient.transpose() << " vs " << want.source_gradient.transpose();
  if (want.dipole == 0.0) {
    EXPECT_LT(std::abs(got.dipole), 1e-14);
  } else {
    w.d = std::max(w.d, rel_err(got.dipole, want.dipole));
    EXPECT_LT(rel_err(got.dipole, want.dipole), tol) << got.dipole << " vs " << want.dipole;
  }
}

}  // namespace

// --- Unit square against quadrature ------------------------------------------------------

TEST(RankineExact, UnitSquareMatchesQuadratureOffThePlane) {
  const TestPanel sq = unit_square();
  const Panel panel = sq.panel();
  ASSERT_TRUE(panel.normal.isApprox(Vec3::UnitZ()));
  struct Case {
    Vec3 x;
    const char* what;
  };
  const Case cases[] = {
      {Vec3(0, 0, 0.01), "above centroid h=0.01"},
      {Vec3(0, 0, 0.1), "above centroid h=0.1"},
      {Vec3(0, 0, 1), "above centroid h=1"},
      {Vec3(0, 0, 10), "above centroid h=10"},
      {Vec3(0, 0, -0.1), "below centroid h=-0.1"},
      {Vec3(0.5, 0.5, 0.1), "above vertex h=0.1"},
      {Vec3(-0.5, 0.5, 0.01), "above vertex h=0.01"},
      {Vec3(0.5, 0, 0.1), "above edge midpoint h=0.1"},
      {Vec3(0.1, -0.5, -0.02), "below an edge h=-0.02"},
      {Vec3(0.73, 0.21, 0.3), "off-axis outside"},
      {Vec3(1.2, -0.5, 0.2), "above an edge's extension line"},
      {Vec3(0.499, 0.1, 1e-3), "close above, just inside an edge"},
      {Vec3(0.501, 0.1, -1e-3), "close below, just outside an edge"},
      {Vec3(0.0, 0.0, 1e-6), "1e-6 above the centroid (on both fan diagonals)"},
  };
  for (const auto& c : cases) expect_matches(rankine_exact(panel, c.x), reference(sq, c.x), kTol, c.what);
  print_worst("unit square, off the plane");
}

TEST(RankineExact, UnitSquareMatchesQuadratureOnThePlaneOutside) {
  // On the plane outside the panel: D = 0 exactly, ∇S in the plane.
  const TestPanel sq = unit_square();
  const Panel panel = sq.panel();
  for (const Vec3& x : {Vec3(1.5, 0.3, 0), Vec3(0.7, 0.8, 0), Vec3(1.2, -0.5, 0) /* on an edge's extension line */,
                        Vec3(-0.5, 2.0, 0) /* on the extension of another edge */}) {
    const auto got = rankine_exact(panel, x);
    expect_matches(got, reference(sq, x), kTol, "on the plane outside");
    EXPECT_EQ(got.dipole, 0.0);
    EXPECT_EQ(got.source_gradient.z(), 0.0);
  }
  print_worst("unit square, on the plane outside");
}

// --- Closed forms ------------------------------------------------------------------------

TEST(RankineExact, SquareCentroidSourceIsFourALogOnePlusRootTwo) {
  // ∫ over a square of side a of 1/ρ from its centre = 4 a ln(1 + √2)
  // (8 triangles of ∫_0^{π/4} (a/2)/cos θ dθ = (a/2) ln(1 + √2)); ∇S = 0 and
  // D = 0 by symmetry and the principal-value convention.
  for (double a : {1.0, 2.5, 0.01}) {
    const Panel p = hydra::make_panel({Vec3(0, 0, -1), Vec3(a, 0, -1), Vec3(a, a, -1), Vec3(0, a, -1)}, 4);
    const auto r = rankine_exact(p, p.centroid);
    EXPECT_NEAR(r.source, 4 * a * std::log(1 + std::sqrt(2.0)), 1e-14 * 4 * a);
    EXPECT_EQ(r.dipole, 0.0);
    EXPECT_LT(r.source_gradient.norm(), 1e-14);
  }
}

TEST(RankineExact, SquareDipoleAboveCentreIsFourArcsin) {
  // Solid angle of a rectangle a x b seen from height h above its centre:
  // 4 arcsin(ab / sqrt((a²+4h²)(b²+4h²))), for a square 4 arcsin(a²/(a²+4h²)).
  // The formula is checked against quadrature too (the first assertion), so the
  // closed form in this test is itself verified.
  const TestPanel sq = unit_square();
  const Panel panel = sq.panel();
  const double a = 1.0;
  for (double h : {1e-3, 0.01, 0.1, 1.0, 10.0, 100.0}) {
    const double omega = 4 * std::asin(a * a / (a * a + 4 * h * h));
    if (h >= 0.01) {
      EXPECT_LT(rel_err(reference(sq, Vec3(0, 0, h)).dipole, omega), 1e-12) << h;
    }
    EXPECT_LT(rel_err(rankine_exact(panel, Vec3(0, 0, h)).dipole, omega), 1e-13) << h;
    EXPECT_LT(rel_err(rankine_exact(panel, Vec3(0, 0, -h)).dipole, -omega), 1e-13) << h;  // behind: negative
    // n·∇S = -D off the panel.
    EXPECT_LT(rel_err(rankine_exact(panel, Vec3(0, 0, h)).source_gradient.z(), -omega), 1e-13) << h;
  }
}

// --- On the panel's own plane -----------------------------------------------------------

TEST(RankineExact, OnThePanelPrincipalValuesAndJumps) {
  const TestPanel sq = unit_square();
  const Panel panel = sq.panel();
  // Off-centre point on the panel: S and the finite in-plane gradient against
  // the polar reference; D and ∇S·n = 0 (principal values).
  for (const V2 q : {V2{0.2, -0.1}, V2{-0.45, 0.3}, V2{0.0, 0.0}}) {
    const Vec3 x(q[0], q[1], 0.0);
    const auto got = rankine_exact(panel, x);
    const auto want = reference_on_plane(sq, q[0], q[1]);
    EXPECT_LT(rel_err(got.source, want.source), kTol);
    EXPECT_LT((got.source_gradient - want.source_gradient).norm(), kTol * std::max(1.0, want.source_gradient.norm()));
    EXPECT_EQ(got.dipole, 0.0);
    EXPECT_EQ(got.source_gradient.z(), 0.0);
    // One-sided limits: D -> ±2π, ∇S·n -> ∓2π, in-plane ∇S and S continuous.
    // At height ε the changes are O(ε): D = 2π - Σ_edges ~2ε/(distance to the
    // edge), 5e-10 for the point 0.05 from an edge; 1e-8 allows for that.
    const double eps = 1e-11;
    const auto up = rankine_exact(panel, Vec3(x + eps * panel.normal));
    const auto down = rankine_exact(panel, Vec3(x - eps * panel.normal));
    EXPECT_NEAR(up.dipole, 2 * kPi, 1e-8);
    EXPECT_NEAR(down.dipole, -2 * kPi, 1e-8);
    EXPECT_NEAR(up.source_gradient.z(), -2 * kPi, 1e-8);
    EXPECT_NEAR(down.source_gradient.z(), 2 * kPi, 1e-8);
    EXPECT_NEAR(up.source, got.source, 1e-8);
    EXPECT_LT((up.source_gradient.head<2>() - got.source_gradient.head<2>()).norm(), 1e-8);
    EXPECT_LT((down.source_gradient.head<2>() - got.source_gradient.head<2>()).norm(), 1e-8);
  }
}

TEST(RankineExact, OnAnEdgeAndAtAVertexSourceIsExactAndNothingIsNaN) {
  // S is continuous up to and across the edges; the in-plane gradient is
  // logarithmically singular there and the edges through x are left out.
  const TestPanel sq = unit_square();
  const Panel panel = sq.panel();
  for (const V2 q : {V2{0.5, 0.1}, V2{-0.5, -0.5}, V2{0.5, 0.5}, V2{0.0, -0.5}}) {
    const auto got = rankine_exact(panel, Vec3(q[0], q[1], 0.0));
    const auto want = reference_on_plane(sq, q[0], q[1]);
    EXPECT_LT(rel_err(got.source, want.source), kTol) << q[0] << "," << q[1];
    EXPECT_TRUE(got.source_gradient.allFinite());
    EXPECT_EQ(got.dipole, 0.0);
  }
  // At the corner of a square of side a, S is a quarter of the centre value of
  // the square of side 2a: 2 a ln(1 + √2).
  const auto corner = rankine_exact(panel, Vec3(0.5, 0.5, 0.0));
  EXPECT_NEAR(corner.source, 2 * std::log(1 + std::sqrt(2.0)), 1e-14);
  // Just above a vertex and an edge: finite, continuous S.
  EXPECT_NEAR(rankine_exact(panel, Vec3(0.5, 0.5, 1e-12)).source, corner.source, 1e-10);
}

// --- General triangles and quadrilaterals ------------------------------------------------

TEST(RankineExact, TriangleAndSkewQuadMatchQuadratureAtRandomPoints) {
  const TestPanel shapes[] = {
      placed({{0.0, 0.0}, {1.3, 0.2}, {0.4, 0.9}}, 0.3, 1.1, Vec3(0.2, -0.4, -1.0)),                 // triangle
      placed({{0.0, 0.0}, {2.0, 0.0}, {1.6, 0.7}, {0.3, 1.1}}, -0.7, 2.2, Vec3(-1.0, 0.5, -2.0)),    // skewed quad
      placed({{-2.0, -0.25}, {2.0, -0.25}, {2.0, 0.25}, {-2.0, 0.25}}, 1.9, 0.4, Vec3(0, 0, -0.5)),  // 8:1 strip
  };
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (const auto& shape : shapes) {
    const Panel panel = shape.panel();
    ASSERT_TRUE(panel.normal.isApprox(shape.normal(), 1e-14));
    const PanelGeometry g = make_panel_geometry(panel);
    for (int i = 0; i < 12; ++i) {
      // Points within about two diameters, a third of them close to the plane
      // (|z| >= 0.01 diameter: the signed-triangle reference loses ~diameter/|z|
      // to cancellation for points outside the panel).
      const double s = 1.5 * U(rng), t = 1.5 * U(rng);
      const double z =
          std::copysign(i % 3 == 0 ? 0.01 + 0.02 * std::abs(U(rng)) : 0.01 + 1.5 * std::abs(U(rng)), U(rng));
      const Vec3 x = panel.centroid + g.diameter * (s * shape.a + t * shape.b + z * shape.normal());
      expect_matches(rankine_exact(g, x), reference(shape, x), kTol, "random point");
    }
    // On the plane, outside and inside.
    for (const V2 st : {V2{1.7, 0.4}, V2{-0.6, -0.9}, V2{0.45, 0.35}}) {
      const Vec3 x = shape.point(st[0], st[1]);
      const auto got = rankine_exact(g, x);
      const auto want = reference_on_plane(shape, st[0], st[1]);
      EXPECT_LT(rel_err(got.source, want.source), kTol);
      EXPECT_LT((got.source_gradient - want.source_gradient).norm(), kTol * want.source_gradient.norm());
      EXPECT_LT(std::abs(got.dipole), 1e-14);
      worst_seen().s = std::max(worst_seen().s, rel_err(got.source, want.source));
      worst_seen().g = std::max(worst_seen().g, rel_err(got.source_gradient, want.source_gradient));
    }
    // Its centroid, on the plane.
    const auto on = rankine_exact(g, panel.centroid);
    const double sp = (panel.centroid - shape.o).dot(shape.a), tp = (panel.centroid - shape.o).dot(shape.b);
    const auto want = reference_on_plane(shape, sp, tp);
    EXPECT_LT(rel_err(on.source, want.source), kTol);
    EXPECT_LT((on.source_gradient - want.source_gradient).norm(), kTol * std::max(1.0, want.source_gradient.norm()));
  }
  print_worst("triangle, skewed quad, 8:1 strip at random points");
}

TEST(RankineExact, GradientIsTheDerivativeOfTheSource) {
  // Central differences of S (step 1e-4, error ~ h² S''' ~ 1e-8) agree with ∇S;
  // an independent check of the in-plane gradient formula near the panel.
  const TestPanel tri = placed({{0.0, 0.0}, {1.3, 0.2}, {0.4, 0.9}}, 0.3, 1.1, Vec3(0.2, -0.4, -1.0));
  const Panel panel = tri.panel();
  const Vec3 xs[] = {panel.centroid + 0.3 * panel.normal, panel.centroid + Vec3(0.7, -0.2, 0.4),
                     panel.vertices[1] + 0.2 * panel.normal};
  for (const Vec3& x : xs) {
    const auto r = rankine_exact(panel, x);
    const double h = 1e-4;
    for (int c = 0; c < 3; ++c) {
      const Vec3 dx = h * Vec3::Unit(c);
      const double fd =
          (rankine_exact(panel, Vec3(x + dx)).source - rankine_exact(panel, Vec3(x - dx)).source) / (2 * h);
      EXPECT_NEAR(fd, r.source_gradient[c], 1e-7);
    }
  }
}

// --- Image in the free surface -----------------------------------------------------------

TEST(RankineImage, MirroredPanelGivesTheImageKernelIntegrals) {
  const TestPanel quad = placed({{0.0, 0.0}, {2.0, 0.0}, {1.6, 0.7}, {0.3, 1.1}}, -0.7, 2.2, Vec3(-1.0, 0.5, -2.0));
  const Panel panel = quad.panel();
  const Panel image = hydra::bem::mirrored_in_free_surface(panel);
  EXPECT_TRUE(image.normal.isApprox(Vec3(panel.normal.x(), panel.normal.y(), -panel.normal.z()), 1e-14));
  EXPECT_NEAR(image.area, panel.area, 1e-14);
  for (const Vec3& x : {Vec3(0.3, 0.2, -0.5), Vec3(-1.0, 0.5, -0.1), Vec3(2.0, -1.0, -3.0)}) {
    const auto want = reference(quad, x, /*image=*/true);
    const auto got = rankine_exact(image, x);
    expect_matches(got, want, kTol, "image");
    worst_seen() = Worst{};
    // Without building the mirrored panel: rankine(P, Mx), gradient mirrored.
    const Vec3 mx(x.x(), x.y(), -x.z());
    const auto alt = rankine_exact(panel, mx);
    EXPECT_NEAR(alt.source, got.source, 1e-13 * std::abs(got.source));
    EXPECT_NEAR(alt.dipole, got.dipole, 1e-13 * std::abs(got.dipole));
    EXPECT_LT(
        (Vec3(alt.source_gradient.x(), alt.source_gradient.y(), -alt.source_gradient.z()) - got.source_gradient).norm(),
        1e-13 * got.source_gradient.norm());
  }
  // A triangle mirrors to a triangle.
  const Panel tri = placed({{0.0, 0.0}, {1.3, 0.2}, {0.4, 0.9}}, 0.3, 1.1, Vec3(0.2, -0.4, -1.0)).panel();
  EXPECT_EQ(hydra::bem::mirrored_in_free_surface(tri).vertex_count, 3);
}

// --- Far field ---------------------------------------------------------------------------

namespace {

struct FarErrors {
  double s = 0, g = 0, d = 0;
};

// Largest relative errors of rankine_far against rankine_exact at distance
// ratio*diameter from the centroid over random directions.
FarErrors far_errors(const Panel& panel, double ratio, std::mt19937& rng) {
  const PanelGeometry g = make_panel_geometry(panel);
  std::normal_distribution<double> N(0.0, 1.0);
  FarErrors e;
  for (int i = 0; i < 400; ++i) {
    Vec3 dir(N(rng), N(rng), N(rng));
    if (i % 10 == 0) dir -= dir.dot(panel.normal) * panel.normal;  // in the plane
    dir.normalize();
    const Vec3 x = g.centre + ratio * g.diameter * dir;
    const auto ex = rankine_exact(g, x), fa = rankine_far(g, x);
    e.s = std::max(e.s, rel_err(fa.source, ex.source));
    e.g = std::max(e.g, rel_err(fa.source_gradient, ex.source_gradient));
    if (i % 10 == 0) {  // in the plane: D = 0 exactly (exact: on-plane rule; far: D ∝ Z ~ 1e-16 R)
      EXPECT_LT(std::abs(fa.dipole), 1e-12 * ex.source_gradient.norm());
      EXPECT_LT(std::abs(ex.dipole), 1e-12 * ex.source_gradient.norm());
    } else if (std::abs(dir.dot(panel.normal)) > 1e-3) {
      e.d = std::max(e.d, rel_err(fa.dipole, ex.dipole));
    }
  }
  return e;
}

std::vector<Panel> far_test_panels() {
  return {
      unit_square().panel(),
      placed({{-2.0, -0.5}, {2.0, -0.5}, {2.0, 0.5}, {-2.0, 0.5}}, 0.4, 0.8, Vec3(1, 2, -3)).panel(),  // 4:1
      placed({{0.0, 0.0}, {1.3, 0.2}, {0.4, 0.9}}, 0.3, 1.1, Vec3(0.2, -0.4, -1.0)).panel(),           // triangle
      placed({{0.0, 0.0}, {1.0, 0.0}, {0.0, 1.0}}, 2.0, 0.3, Vec3(0, 0, -1)).panel(),                  // right triangle
      placed({{0.0, 0.0}, {2.0, 0.0}, {1.6, 0.7}, {0.3, 1.1}}, -0.7, 2.2, Vec3(-1.0, 0.5, -2.0))
          .panel(),                                                                               // skewed quad
      placed({{0.0, 0.0}, {3.0, 0.0}, {0.2, 0.3}, {0.0, 0.3}}, 1.0, 1.0, Vec3(0, 0, 0)).panel(),  // slender trapezoid
      placed({{-5.0, -0.5}, {5.0, -0.5}, {5.0, 0.5}, {-5.0, 0.5}}, 0.1, 0.2, Vec3(0, 0, 0)).panel(),  // 10:1
      placed({{0.0, 0.0}, {10.0, 0.0}, {0.0, 0.5}}, 0.1, 0.2, Vec3(0, 0, 0)).panel(),                 // needle triangle
  };
}

}  // namespace

TEST(RankineFar, ErrorDecaysAsTheFifthPowerAndIsBelowOneInAMillionAtTheSwitch) {
  std::mt19937 rng(7);
  const double ratios[] = {2.0, 4.0, 8.0, 16.0};
  FarErrors worst[4];
  for (const Panel& p : far_test_panels())
    for (int k = 0; k < 4; ++k) {
      const FarErrors e = far_errors(p, ratios[k], rng);
      worst[k].s = std::max(worst[k].s, e.s);
      worst[k].g = std::max(worst[k].g, e.g);
      worst[k].d = std::max(worst[k].d, e.d);
    }
  for (int k = 0; k < 4; ++k)
    std::printf("[ rankine far ] %4.0f diameters: max rel. error S %.2e  grad S %.2e  D %.2e\n", ratios[k], worst[k].s,
                worst[k].g, worst[k].d);
  // The first neglected term is O(ratio^-5) relative (O(ratio^-6) for centrally
  // symmetric panels): doubling the distance divides the error by >= 32
  // (allow 20 for the mix of panels and directions).
  EXPECT_GT(worst[1].g / worst[2].g, 20.0);
  EXPECT_GT(worst[2].g / worst[3].g, 20.0);
  std::mt19937 rng2(99);
  for (const Panel& p : far_test_panels()) {
    const FarErrors e = far_errors(p, kDefaultFarRatio, rng2);
    EXPECT_LT(e.s, 1e-6);
    EXPECT_LT(e.g, 1e-6);
    EXPECT_LT(e.d, 1e-6);
  }
}

TEST(RankineFar, PanelMomentsAreExact) {
  // The expansion's moments about the centroid against exact polynomial
  // integrals: unit square ∫u² = 1/12, ∫u⁴ = 1/80, ∫u²v² = 1/144, odd ones 0;
  // right triangle (0,0),(1,0),(0,1): ∫u^p v^q = p! q!/(p+q+2)! about the
  // origin, shifted to the centroid (1/3, 1/3) by the binomial theorem.
  const PanelGeometry sq = make_panel_geometry(unit_square().panel());
  EXPECT_NEAR(sq.m_uu, 1.0 / 12, 1e-15);
  EXPECT_NEAR(sq.m_vv, 1.0 / 12, 1e-15);
  EXPECT_NEAR(sq.f_40, 1.0 / 80, 1e-15);
  EXPECT_NEAR(sq.f_22, 1.0 / 144, 1e-15);
  EXPECT_NEAR(sq.f_04, 1.0 / 80, 1e-15);
  for (double m : {sq.m_uv, sq.t_uuu, sq.t_uuv, sq.t_uvv, sq.t_vvv, sq.f_31, sq.f_13}) EXPECT_NEAR(m, 0.0, 1e-16);
  const PanelGeometry tri =
      make_panel_geometry(hydra::make_panel({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 1, 0)}, 3));
  ASSERT_TRUE(tri.e1.isApprox(Vec3::UnitX()) && tri.e2.isApprox(Vec3::UnitY()));
  auto fact = [](int k) {
    double f = 1;
    for (int i = 2; i <= k; ++i) f *= i;
    return f;
  };
  auto binom = [&](int n, int k) { return fact(n) / (fact(k) * fact(n - k)); };
  auto moment = [&](int p, int q) {  // ∫ (u - 1/3)^p (v - 1/3)^q over the triangle
    double sum = 0.0;
    for (int i = 0; i <= p; ++i)
      for (int j = 0; j <= q; ++j)
        sum += binom(p, i) * binom(q, j) * std::pow(-1.0 / 3, p - i + q - j) * fact(i) * fact(j) / fact(i + j + 2);
    return sum;
  };
  const double got[12] = {tri.m_uu,  tri.m_uv, tri.m_vv, tri.t_uuu, tri.t_uuv, tri.t_uvv,
                          tri.t_vvv, tri.f_40, tri.f_31, tri.f_22,  tri.f_13,  tri.f_04};
  const int pq[12][2] = {{2, 0}, {1, 1}, {0, 2}, {3, 0}, {2, 1}, {1, 2},
                         {0, 3}, {4, 0}, {3, 1}, {2, 2}, {1, 3}, {0, 4}};
  for (int k = 0; k < 12; ++k) EXPECT_NEAR(got[k], moment(pq[k][0], pq[k][1]), 1e-15) << pq[k][0] << "," << pq[k][1];
}

TEST(RankineFar, ContinuousAtTheSwitchDistance) {
  std::mt19937 rng(3);
  std::normal_distribution<double> N(0.0, 1.0);
  for (const Panel& p : far_test_panels()) {
    const PanelGeometry g = make_panel_geometry(p);
    for (int i = 0; i < 50; ++i) {
      const Vec3 dir = Vec3(N(rng), N(rng), N(rng)).normalized();
      const double r = kDefaultFarRatio * g.diameter;
      const auto in = rankine(g, Vec3(g.centre + r * (1 - 1e-12) * dir));
      const auto out = rankine(g, Vec3(g.centre + r * (1 + 1e-12) * dir));
      EXPECT_LT(rel_err(out.source, in.source), 1e-6);
      EXPECT_LT(rel_err(out.source_gradient, in.source_gradient), 1e-6);
      EXPECT_LT(std::abs(out.dipole - in.dipole), 1e-6 * std::abs(in.dipole) + 1e-15);
    }
    // The Panel overload chooses the same way.
    const Vec3 x = g.centre + 2.0 * kDefaultFarRatio * g.diameter * p.normal;
    EXPECT_EQ(rankine(p, x).source, rankine_far(g, x).source);
    const Vec3 y = g.centre + 0.5 * kDefaultFarRatio * g.diameter * p.normal;
    EXPECT_EQ(rankine(p, y).source, rankine_exact(g, y).source);
  }
}

// --- Solid-angle identity of closed surfaces ---------------------------------------------

namespace {

// The box of hydra::testing::box_mesh closed by its lid z = 0 (normal +z), vertices
// computed by the same expressions so that the edges match exactly.
std::vector<Panel> closed_box(double L, double B, double T, int n) {
  std::vector<Panel> panels = hydra::testing::box_mesh(L, B, T, n).panels();
  const Vec3 lo(-L / 2, -B / 2, -T), hi(L / 2, B / 2, 0.0);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double x0 = lo.x() + (hi.x() - lo.x()) * i / n, x1 = lo.x() + (hi.x() - lo.x()) * (i + 1) / n;
      const double y0 = lo.y() + (hi.y() - lo.y()) * j / n, y1 = lo.y() + (hi.y() - lo.y()) * (j + 1) / n;
      panels.push_back(hydra::make_panel({Vec3(x0, y0, 0), Vec3(x1, y0, 0), Vec3(x1, y1, 0), Vec3(x0, y1, 0)}, 4));
    }
  return panels;
}

// Latitude-longitude sphere: trapezoidal quads (planar: two parallel chords
// symmetric about a meridian plane) and triangles at the poles.
std::vector<Panel> lat_long_sphere(const Vec3& centre, double radius, int n_lat, int n_lon) {
  auto vertex = [&](int i, int j) {
    if (i == 0) return Vec3(centre + Vec3(0, 0, radius));
    if (i == n_lat) return Vec3(centre - Vec3(0, 0, radius));
    const double th = kPi * i / n_lat, ph = 2 * kPi * (j % n_lon) / n_lon;
    return Vec3(centre + radius * Vec3(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)));
  };
  std::vector<std::array<Vec3, 4>> quads;
  for (int i = 0; i < n_lat; ++i)
    for (int j = 0; j < n_lon; ++j)
      quads.push_back({vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1), vertex(i, j + 1)});
  const Mesh mesh = Mesh::from_quads(quads);  // collapses the repeated pole vertices
  return mesh.panels();
}

}  // namespace

TEST(RankineSolidAngle, ClosedSurfacesSumToMinusTwoPiOnTheSurface) {
  // D_ij = ∫_Pj n·(x-ξ)/r³ with outward normals: Σ_j D_ij = -4π inside, 0
  // outside and -2π at a smooth point of the surface (the panel's own D_ii = 0
  // is its principal value). Exact for any closed polyhedron, so the only error
  // is round-off: ~N eps per sum.
  const std::vector<Panel> box = closed_box(2.0, 1.0, 0.5, 4);
  std::vector<Panel> sphere = lat_long_sphere(Vec3(0.3, -0.2, -1.5), 1.0, 12, 24);
  int triangles = 0;
  for (const auto& p : sphere) {
    ASSERT_GT(p.normal.dot(p.centroid - Vec3(0.3, -0.2, -1.5)), 0.0) << "outward normals";
    ASSERT_LT(p.non_planarity, 1e-14);
    triangles += p.vertex_count == 3;
  }
  EXPECT_EQ(triangles, 48);
  struct Surface {
    const std::vector<Panel>* panels;
    Vec3 inside, outside;
    double tol;
    const char* name;
  };
  const Surface surfaces[] = {{&box, Vec3(0.3, -0.1, -0.2), Vec3(1.5, 0.2, -0.3), 1e-12, "box"},
                              {&sphere, Vec3(0.5, -0.1, -1.2), Vec3(0.3, -0.2, 0.0), 1e-12, "sphere"}};
  for (const auto& s : surfaces) {
    SCOPED_TRACE(s.name);
    std::vector<PanelGeometry> geo;
    for (const auto& p : *s.panels) geo.push_back(make_panel_geometry(p));
    double worst = 0.0;
    for (const auto& pi : *s.panels) {
      double sum = 0.0;
      for (const auto& g : geo) sum += rankine_exact(g, pi.centroid).dipole;
      worst = std::max(worst, std::abs(sum + 2 * kPi));
    }
    EXPECT_LT(worst, s.tol);
    double in = 0.0, out = 0.0;
    for (const auto& g : geo) {
      in += rankine_exact(g, s.inside).dipole;
      out += rankine_exact(g, s.outside).dipole;
    }
    EXPECT_NEAR(in, -4 * kPi, s.tol);
    EXPECT_NEAR(out, 0.0, s.tol);
    std::printf("[ rankine solid angle ] %s (%zu panels): max |sum + 2pi| = %.1e, inside %+.1e, outside %+.1e\n",
                s.name, s.panels->size(), worst, in + 4 * kPi, out);
  }
}

TEST(RankineSolidAngle, GaussLawForTheSourceGradientOfAClosedSurface) {
  // Σ_j ∇S_j at a far point x is the field of a unit source density over the
  // whole surface, -A_total (x - c)/|x - c|^3 to O((a/R)^2) for a surface whose
  // area centroid is c (the lat-long polyhedron is symmetric about c; its
  // non-sphericity leaves a quadrupole ~1e-3 relative at R = 7 radii, hence
  // the loose tolerance). Mainly guards the sign and the far/exact mix of
  // rankine() summed over a mesh.
  const Vec3 c(0.3, -0.2, -1.5);
  const std::vector<Panel> sphere = lat_long_sphere(c, 1.0, 12, 24);
  double area = 0.0;
  for (const auto& p : sphere) area += p.area;
  const Vec3 x = c + Vec3(6.0, 2.0, -3.0);
  Vec3 grad = Vec3::Zero();
  for (const auto& p : sphere) grad += rankine(p, x).source_gradient;
  const Vec3 d = x - c;
  const Vec3 want = -area * d / std::pow(d.norm(), 3);
  EXPECT_LT((grad - want).norm(), 1e-3 * want.norm());
}

// --- Degenerate and warped panels ---------------------------------------------------------

TEST(RankineExact, WarpedQuadIsItsProjectionAndDegeneratePanelsGiveZero) {
  // A warped quadrilateral is replaced by its projection on the plane through
  // its centroid normal to its normal (Hess & Smith): the centroid is on that
  // plane (D = 0 there), and the result equals that of the projected panel.
  const Panel warped = hydra::make_panel({Vec3(0, 0, -1), Vec3(1, 0, -1), Vec3(1, 1, -0.9), Vec3(0, 1, -1)}, 4);
  ASSERT_GT(warped.non_planarity, 0.01);
  std::array<Vec3, 4> flat;
  for (int k = 0; k < 4; ++k)
    flat[k] = warped.vertices[k] - (warped.vertices[k] - warped.centroid).dot(warped.normal) * warped.normal;
  const Panel projected = hydra::make_panel(flat, 4);
  EXPECT_EQ(rankine_exact(warped, warped.centroid).dipole, 0.0);
  for (const Vec3& x : {Vec3(0.3, 0.4, 0.0), Vec3(2.0, -1.0, -1.5), Vec3(0.5, 0.5, -0.95)}) {
    const auto a = rankine_exact(warped, x), b = rankine_exact(projected, x);
    EXPECT_NEAR(a.source, b.source, 1e-13);
    EXPECT_NEAR(a.dipole, b.dipole, 1e-13);
    EXPECT_LT((a.source_gradient - b.source_gradient).norm(), 1e-13);
  }
  // Zero area: every integral is 0 (no NaN).
  const Panel flat_line = hydra::make_panel({Vec3(0, 0, -1), Vec3(1, 0, -1), Vec3(2, 0, -1), Vec3(3, 0, -1)}, 4);
  for (const auto& r : {rankine_exact(flat_line, Vec3(0.5, 0.5, -1)), rankine(flat_line, Vec3(50, 0, 0))}) {
    EXPECT_EQ(r.source, 0.0);
    EXPECT_EQ(r.dipole, 0.0);
    EXPECT_EQ(r.source_gradient.norm(), 0.0);
  }
}

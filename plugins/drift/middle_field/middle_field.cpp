// The "middle_field" drift plugin: mean wave drift from the momentum balance
// of the fluid inside a control surface around each body (Ferreira & Lee
// 1995, "Computation of second-order mean wave forces and moments in
// multibody interaction", BOSS'94; WAMIT's control-surface drift, .7 file;
// Chen 2007, J. Eng. Math. 59, 61-82, is the refined middle-field variant).
//
// Derivation (signs; docs/conventions.md, n out of the fluid volume V on S_C,
// i.e. away from the body). V lies between the wetted body surface S_B(t),
// the free surface S_F(t), the fixed control surface S_C (a vertical circular
// cylinder r = R from the instantaneous free surface z = eta down to z = -d)
// and a bottom disc at z = -d. Newton for the fluid in V:
//   dP/dt = ∫_{S_B} p n_B dS - ∫_{S_C + disc} (p n + rho v (v.n)) dS - rho g V e_z ,
// where n_B points out of the body (into V), so the body pushes the fluid with
// +∫ p n_B = -F (F = -∫ p n_B dS, the force on the body). The free surface
// is material with p = 0 and the body is impermeable: no flux through either.
// The time mean of dP/dt is zero, hence for the horizontal components
// (gravity is vertical):
//   F_h = - mean ∫_{S_C(t)} (p n + rho v (v.n)) dS .                    (1)
// Split S_C(t) at z = 0. Below z = 0: the hydrostatic -rho g z n integrates to
// zero round a closed horizontal curve (∮ n dl = 0); -rho dPhi/dt (first and
// second order) has zero mean; what remains is the mean of
//   p2 = -(1/2) rho |grad Phi|^2 ,  mean = -(1/4) rho |grad Phi|^2 (amplitudes).
// Between z = 0 and z = eta the pressure is hydrostatic to first order about
// the instantaneous surface, p = rho g (eta - z), so ∫_0^eta p dz =
// (1/2) rho g eta^2. Hence (formulas.md sec. 5; Ferreira & Lee 1995 eq. 11):
//   F_h = -∫_{S_C} [ -(1/4) rho |v|^2 n + (1/2) rho Re{v conj(v.n)} ] dS
//         - (1/4) rho g ∮_{Gamma_C} |eta|^2 n dl ,      eta = -(i omega/g) Phi(z=0).
// Shrinking S_C onto a fixed body (v.n = 0) gives Pinkster's terms
// +(1/4) rho ∫|v|^2 n dS - (1/4) rho g ∮|eta|^2 n dl (formulas.md sec. 4): the
// signs agree. The yaw moment follows identically from angular momentum
// (gravity has no torque about a vertical axis, and (r x n)_z does not vary
// with z on a vertical wall): the same integrands with (r - r_ref) x (.).
//
// Heave, roll and pitch (Chen 2007: the middle-field vertical force and
// horizontal moments are the control-surface flux plus an integral over the
// free surface S_F between the body's waterline and Gamma_C, plus body terms
// for the body's motion; Lee 2006, WAMIT Inc., "On the evaluation of
// quadratic forces on stationary bodies", obtains the same from the momentum
// of a finite fluid volume, which is the route followed here in our
// convention; equation numbers below are this file's). The vertical
// balance keeps the weight of the fluid in V:
//   F_z = - mean ∫_{S_C} (p n_z + rho v_z v.n) dS - rho g mean V(t) ,
// and the mean of V(t) changes at second order. For a FIXED body whose hull
// is vertical at the waterline, V(t) = V_0 + ∫_{S_F0} eta dA exactly (S_F0 the
// mean annulus; the control wall is vertical too), so only the mean
// second-order elevation enters. Expanding the dynamic free-surface condition
// g eta + Phi_t + (1/2)|grad Phi|^2 = 0 about z = 0 (e^{+i omega t} amplitudes
// phi, eta = -(i omega/g) phi; <Phi2_t> = 0):
//   g <eta2> = -<eta1 Phi1_tz> - (1/2)<|grad Phi1|^2>
//            = (omega^2/2) |eta|^2 - (1/4) |grad phi|^2        (amplitudes),
// using <eta1 Phi_tz> = (1/2) Re{eta conj(i omega phi_z)} = -(omega^2/(2g)) Re{phi conj(phi_z)}
// and the linear condition phi_z = (omega^2/g) phi on z = 0 (in time-domain
// form rho g <eta2> = -(rho/2) <grad Phi.grad Phi - (2/g) Phi_t Phi_tz>, the
// free-surface integrand of Chen 2007 and Lee 2006). Hence
//   F_z = -[flux]_z - rho ∫_{S_F0} [ (omega^2/2)|eta|^2 - (1/4)|grad phi|^2 ] dA
//         - (1/4) rho g ∮_{Gamma_B} |eta|^2 n_z / sqrt(1 - n_z^2) dl ,          (2)
// the last term the extra fluid over a flared hull (the hull at height z lies
// -z n_z/sqrt(1-n_z^2) from the mean waterline along its horizontal normal, so
// the fluid between z = 0 and eta gains (1/2) eta^2 n_z/sqrt(1-n_z^2) per unit
// length; it is the vertical part of near_field's waterline term). Roll and
// pitch follow from the angular-momentum balance: the flux moments about the
// reference point r_b with arm x - r_b (the hydrostatic strip on Gamma_C acts
// at z = 0 to second order) and the torque of the mean excess weight,
// (x - r_b) x (-rho g <eta2> dA e_z), with the same integrand as (2).
// A TRANSLATING body (RAO xi of its reference point, no rotation) changes
// V(t) through its volume below z = 0 and its waterline. With the hull at
// height z lying s(z) = X_n - (z - xi_3) c from the mean waterline along its
// horizontal normal n (X_n = xi . n, c = n_z/sqrt(1 - n_z^2)), the body
// below z = 0 is the mean body below z = -xi_3, of volume
// V_0 - A_wp xi_3 - (xi_3^2/2) ∮ c dl, and the fluid above z = 0 next to it
// is ∫_0^eta -s(z) dz per unit length. Their means with <eta2> give the
// fluid's mean excess volume
//   dV = ∫_{S_F0} <eta2> dA + ∮_{Gamma_B} [ (c/4)|zeta_r|^2 - (1/2) Re{X_n conj(eta)} ] dl ,   (3)
// zeta_r = eta - xi_3 the relative elevation (xi = 0: eq. 2), and
// F_z = -[flux]_z - rho g dV. The moments take each part at its own arm plus
// the shift of the body's volume below z = 0 by xi_h (its first moment
// changes by -A_wp xi_h xi_3): the pure moment (A_wp/2) Re{xi_h conj(xi_3)} x (-rho g e_z).
// A ROTATING body (rotation RAO alpha about r_b, hull point at arm r = x - r_b
// displaced by X + H r, X = xi + alpha x r, with the second-order rotation
// H r = (1/2) alpha x (alpha x r) (Pinkster 1980); its mean keeps r_b's mean
// position fixed, as near_field's does) changes V(t) and its
// first moment in three ways; the fluid balance itself (the flux through S_C,
// the weight of V) is as above. (i) At the waterline the hull at height z lies
// s(z) = X_n + (X_3 - z) c from the mean waterline, now with X = xi + alpha x r
// of the waterline point: eq. (3) holds as written with xi replaced by X (X_n
// = X . n, zeta_r = eta - X_3, Pinkster's relative elevation). (ii) The body's
// volume below z = 0 is (volume preserved by the rigid motion) the mean body
// below the preimage of z = 0, the plane z = -f(x, y), f = X_3 + (H r)_3 at
// z = 0 (the z-dependence of (H r)_3 is third order there): the slab cut
// off is ∫_{A_wp} f dA + ∮ (c/2) f^2 dl, so its mean volume loses, besides
// eq. (3)'s strip (c/2)<X_3^2>, the waterplane integral
//   dV_wp = ∫_{A_wp} <(H r)_3> dA ,   <H> r = (1/4) Re{alpha x (conj(alpha) x r)} ,   (4)
// which the fluid gains: F_z gets -rho g dV_wp, the moments its weight at the
// arm r of each waterplane point. (iii) The body's lab-frame first moment
// below z = 0, ∫_{B'} (r + X + H r) dV over the preimage B' (volume V', first
// moment m'), is m' + xi V' + alpha x m' + H m'; beyond the slab terms already
// in (3)-(4) its mean gains
//   dm = <xi dV_1> + <alpha x dm_1> + <H> m_0 ,                                       (5)
//   dV_1 = -∫_{A_wp} X_3 dA ,  dm_1 = -∫_{A_wp} r X_3 dA   (first-order slab, r at z = 0),
// m_0 = ∫_{B_0} r dV the mean submerged volume's first moment about r_b. The
// fluid's first moment loses dm, whose weight is the pure moment
// (-dm) x (-rho g e_z) (only dm's horizontal part has a torque). For xi alone
// (5) is -A_wp <xi xi_3>, the translating-body moment above. Chen 2007
// reaches his body terms by transforming the hull pressure integral with
// vector identities (Lee 2006 shows that route and the fluid-volume one
// agree); (3)-(5) are derived here in our convention, not transcribed.
// near_field reaches the rotation terms through Newton's law (its terms IV,
// V) with the mass matrix, which this fluid balance does not need: it uses
// only the motions, so the comparison in test_middle_field.cpp is between
// independent routes (floating hemisphere and half-ellipsoid: Fz, My within
// 2.5% and 6% of the load scale on 1500 and 1280 panels, the differences
// falling like the BEM's O(h)). The
// waterplane integrals are exact for these (at most quadratic) integrands by
// the 3-point edge-midpoint rule on the triangles joining the waterline
// segments to the control cylinder's centre (signed areas: any simple polygon).
// The quadrature of S_F0 needs the body's waterline to be star-shaped about
// the control cylinder's axis (every ray from the axis crosses it once);
// otherwise heave, roll and pitch are not returned.
//
// Moments are about the mean (fixed) position of each body's reference point,
// the axis of the angular momentum balance (like the far-field yaw moment).
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <numbers>
#include <sstream>
#include <vector>

#include "hydra/bem/harmonic.hpp"
#include "hydra/drift/drift_method.hpp"
#include "hydra/error.hpp"

namespace {

using hydra::Vec3;
using Cd = std::complex<double>;
constexpr double kPi = std::numbers::pi;

// Gauss-Legendre, 2 points on [-1, 1] (exact for cubics).
constexpr std::array<double, 2> kGauss2 = {-0.5773502691896257, 0.5773502691896257};

// Complex amplitudes and the rigid motion: hydra/bem/harmonic.hpp.
using hydra::CVec3;
using hydra::mean_cross;
using hydra::RigidMotion;

// Quadrature points of the control surface: position, weight (area or length) and normal.
struct SurfacePoint {
  Vec3 x;
  double weight;
  Vec3 normal;
};

// The control surface: a vertical cylinder of circular or elliptic section
// x = centre + (a cos t, b sin t), -depth < z < 0, closed by its bottom.
struct ControlSurface {
  Vec3 centre = Vec3::Zero();  // on z = 0
  double a = 0.0, b = 0.0;     // semi-axes along x and y (a = b: the circle)
  double depth = 0.0;
  double size() const { return std::max(a, b); }
  // The section's point at elliptic angle t, scaled by rho (1: the wall),
  // its speed |dx/dt| there and its outward unit normal.
  Vec3 at(double t, double rho = 1.0) const { return centre + rho * Vec3(a * std::cos(t), b * std::sin(t), 0.0); }
  double speed(double t) const { return std::hypot(a * std::sin(t), b * std::cos(t)); }
  Vec3 normal(double t) const { return Vec3(b * std::cos(t), a * std::sin(t), 0.0) / speed(t); }
  // (x, y)'s elliptic radius: 1 on the wall.
  double rho(const Vec3& x) const { return std::hypot((x.x() - centre.x()) / a, (x.y() - centre.y()) / b); }
  bool on_sea_bed = false;                    // the body stands on the sea bed: no disc, surge, sway, yaw only
  std::vector<SurfacePoint> wall_and_bottom;  // S_C: wall (normal radial) and disc (normal -e_z)
  std::vector<SurfacePoint> waterline;        // Gamma_C: circle just below z = 0
};

// Horizontal size of one body: centre of its horizontal bounding box, largest
// horizontal distance of a vertex from it, the box's half sides, deepest vertex.
struct BodyExtent {
  Vec3 centre = Vec3::Zero();
  double radius = 0.0, half_x = 0.0, half_y = 0.0, draft = 0.0;
};

BodyExtent body_extent(const hydra::BemGeometry& geo, int body) {
  Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
  for (int p = 0; p < geo.panel_count(); ++p) {
    if (geo.body_of_panel[p] != body) continue;
    const auto& panel = geo.panels[p];
    for (int v = 0; v < panel.vertex_count; ++v)
      lo = lo.cwiseMin(panel.vertices[v]), hi = hi.cwiseMax(panel.vertices[v]);
  }
  BodyExtent e;
  e.centre = Vec3(0.5 * (lo.x() + hi.x()), 0.5 * (lo.y() + hi.y()), 0.0);
  e.half_x = 0.5 * (hi.x() - lo.x()), e.half_y = 0.5 * (hi.y() - lo.y());
  e.draft = -lo.z();
  for (int p = 0; p < geo.panel_count(); ++p) {
    if (geo.body_of_panel[p] != body) continue;
    const auto& panel = geo.panels[p];
    for (int v = 0; v < panel.vertex_count; ++v)
      e.radius = std::max(e.radius, (panel.vertices[v] - e.centre).head<2>().norm());
  }
  return e;
}

// Number of intervals of length at most `h` covering `length` (at least `minimum`).
int intervals(double length, double h, int minimum) {
  return std::max(minimum, static_cast<int>(std::ceil(length / h - 1e-9)));
}

// Wall (the section at elliptic angle t), -d < z < 0: trapezoidal rule in t
// (spectrally accurate for the periodic integrand), 2-point Gauss on each of
// the z intervals, weight |dx/dt| dt dz.
// Bottom z = -d: of a circle, 2-point Gauss in r (weight r dr) times the same
// t rule; of an ellipse, whose rays from the centre would crowd it, rows
// across x = a cos s (2-point Gauss in s on intervals of a sin s ds <= h),
// each y = b sin s zeta, zeta in (-1, 1), by 2-point Gauss on intervals of
// at most h: dx dy = a b sin^2 s ds dzeta (smooth at the ends s = 0, pi).
// `bottom_disc` false: the sea bed closes the volume under a body standing on
// it (the disc's vertical normal adds only to Fz, Mx, My, not computed then).
ControlSurface build_surface(ControlSurface s, double h, int n_theta, bool bottom_disc) {
  s.on_sea_bed = !bottom_disc;
  const double dt = 2 * kPi / n_theta, d = s.depth, R = s.size();
  const int nz = intervals(d, h, 8), nr = intervals(R, h, 4);
  const bool circle = s.a == s.b;
  for (int k = 0; k < n_theta; ++k) {
    const double t = (k + 0.5) * dt, speed = s.speed(t);
    const Vec3 wall = s.at(t), normal = s.normal(t);
    for (int i = 0; i < nz; ++i)
      for (double g : kGauss2) {
        const double z = -d * (i + 0.5 * (1 + g)) / nz;
        s.wall_and_bottom.push_back({wall + Vec3(0, 0, z), 0.5 * (d / nz) * speed * dt, normal});
      }
    for (int i = 0; circle && bottom_disc && i < nr; ++i)
      for (double g : kGauss2) {
        const double rho = (i + 0.5 * (1 + g)) / nr;
        s.wall_and_bottom.push_back({s.at(t, rho) + Vec3(0, 0, -d), 0.5 * (R / nr) * rho * R * dt, Vec3(0, 0, -1)});
      }
    // Phi on z = 0 from just below it: the field point must be in the fluid;
    // the offset changes Phi by a relative k * 1e-6 R, far below the quadrature error.
    s.waterline.push_back({wall + Vec3(0, 0, -1e-6 * R), speed * dt, normal});
  }
  if (circle || !bottom_disc) return s;
  const int ns = intervals(kPi * s.a, h, 4);
  const double ds = kPi / ns;
  for (int i = 0; i < ns; ++i)
    for (double gs : kGauss2) {
      const double sv = ds * (i + 0.5 * (1 + gs)), width = 2 * s.b * std::sin(sv);
      const int nzeta = intervals(width, h, 2);
      for (int j = 0; j < nzeta; ++j)
        for (double gz : kGauss2) {
          const double zeta = -1 + 2 * (j + 0.5 * (1 + gz)) / nzeta;
          const Vec3 x = s.centre + Vec3(s.a * std::cos(sv), s.b * std::sin(sv) * zeta, -d);
          const double w = s.a * s.b * std::sin(sv) * std::sin(sv) * (0.5 * ds) * (0.5 * 2.0 / nzeta);
          s.wall_and_bottom.push_back({x, w, Vec3(0, 0, -1)});
        }
    }
  return s;
}

// Distance from `centre` along the horizontal unit vector u to body b's mean
// waterline, or -1 unless the ray crosses it at exactly one point (star-shaped waterline).
double waterline_radius(const hydra::BemGeometry& geo, int body, const Vec3& centre, const Vec3& u) {
  std::vector<double> crossings;
  for (const auto& seg : geo.waterline) {
    if (geo.body_of_panel[seg.panel] != body) continue;
    // centre + t u = start + s (end - start), 0 <= s <= 1 with a round-off margin:
    // a ray through a vertex crosses both segments there, once after the merge below.
    const Eigen::Vector2d a = (seg.start - centre).head<2>(), e = (seg.end - seg.start).head<2>();
    const double det = e.x() * u.y() - u.x() * e.y();
    if (std::abs(det) < 1e-14 * e.norm()) continue;
    const double t = (e.x() * a.y() - a.x() * e.y()) / det, s = (u.x() * a.y() - u.y() * a.x()) / det;
    if (t > 0 && s >= -1e-9 && s <= 1 + 1e-9) crossings.push_back(t);
  }
  std::sort(crossings.begin(), crossings.end());
  const double merge = 1e-9 * (crossings.empty() ? 1.0 : crossings.back());
  crossings.erase(std::unique(crossings.begin(), crossings.end(), [&](double x, double y) { return y - x < merge; }),
                  crossings.end());
  return crossings.size() == 1 ? crossings.front() : -1;
}

// The mean free surface S_F0 between body b's waterline and Gamma_C, just below
// z = 0 (field points must be in the fluid): the same trapezoidal rule in theta
// as the wall (spectral for the smooth periodic integrand), and on each ray
// 2-point Gauss (weight r dr) on at least 4 intervals of length at most h
// from the waterline radius r_wl(theta) (ray-polygon intersection with the
// mesh waterline) to R. The only non-smooth part is r_wl(theta) itself at the
// polygon's vertices (O(dtheta^2) there). No point lies on the hull: the
// nearest are 0.21 of an interval out (0.026 a for the default R = 1.5 a,
// about half a panel of a 1500-panel hemisphere), where the BEM field is
// smooth. Measured (test_middle_field.cpp): doubling the density changes Fz
// and My by < 0.1% of |F_h| (a), R = 2a vs 3a by <= 0.2%. Empty if the
// waterline is not star-shaped about the centre.
std::vector<SurfacePoint> build_free_surface(const hydra::BemGeometry& geo, int body, const ControlSurface& c,
                                             double h) {
  std::vector<SurfacePoint> out;
  const int n_theta = static_cast<int>(c.waterline.size());
  const double dt = 2 * kPi / n_theta, z = -1e-6 * c.size();
  for (int k = 0; k < n_theta; ++k) {
    const double t = (k + 0.5) * dt;
    const Vec3 ray = c.at(t) - c.centre;  // rho = 1 on the wall; dx dy = a b rho drho dt
    const double length = ray.norm(), r0 = waterline_radius(geo, body, c.centre, ray / length);
    if (r0 < 0 || r0 >= length) return {};
    const int nr = intervals(length - r0, h, 4);
    const double rho0 = r0 / length, drho = (1 - rho0) / nr;
    for (int i = 0; i < nr; ++i)
      for (double g : kGauss2) {
        const double rho = rho0 + drho * (i + 0.5 * (1 + g));
        out.push_back({c.at(t, rho) + Vec3(0, 0, z), 0.5 * drho * c.a * c.b * rho * dt, Vec3(0, 0, 1)});
      }
  }
  return out;
}

// Body b's mean waterline Gamma_B for the strip terms of eq. (3): per segment
// its midpoint, length, horizontal normal, the hull slope
// c = n_z / sqrt(1 - n_z^2) from the adjacent panel's normal, and a field
// point a quarter of a segment out in the fluid, from which Phi is
// extrapolated back to the midpoint with the velocity there (second order).
struct WaterlinePoint {
  Vec3 mid, field;
  double length, slope;
  Vec3 normal;
};

std::vector<WaterlinePoint> body_waterline(const hydra::BemGeometry& geo, int body, double z) {
  std::vector<WaterlinePoint> out;
  for (const auto& seg : geo.waterline) {
    if (geo.body_of_panel[seg.panel] != body) continue;
    const double nz = geo.panels[seg.panel].normal.z();
    const Vec3 mid = 0.5 * (seg.start + seg.end), x = mid + 0.25 * seg.length() * seg.normal;
    out.push_back({mid, Vec3(x.x(), x.y(), z), seg.length(), nz / std::sqrt(std::max(1 - nz * nz, 1e-12)), seg.normal});
  }
  return out;
}

// Quadrature of body b's mean waterplane A_wp for eqs. (4)-(5): the triangle
// joining each waterline segment to `centre` (on z = 0), of signed area
// (1/2) ((mid - centre) . n) length (negative where the segment faces the
// centre: the fan covers any simple polygon), with the 3-point edge-midpoint
// rule (exact for quadratics, the highest degree in (4)-(5)). Points on z = 0.
std::vector<SurfacePoint> waterplane(const hydra::BemGeometry& geo, int body, const Vec3& centre) {
  std::vector<SurfacePoint> out;
  for (const auto& seg : geo.waterline) {
    if (geo.body_of_panel[seg.panel] != body) continue;
    const Vec3 s(seg.start.x(), seg.start.y(), 0), e(seg.end.x(), seg.end.y(), 0), c(centre.x(), centre.y(), 0);
    const double area = 0.5 * (0.5 * (s + e) - c).dot(seg.normal) * seg.length();
    for (const Vec3& x : std::array<Vec3, 3>{0.5 * (c + s), 0.5 * (s + e), 0.5 * (e + c)})
      out.push_back({x, area / 3, Vec3(0, 0, 1)});
  }
  return out;
}

// m_0 = ∫ (x - ref) dV over body b's mean volume below z = 0 (eq. 5), by the
// divergence theorem over its wetted panels (n out of the body; the lid z = 0
// adds nothing): ∫ (x - x_r) dV = ∫ z (x - x_r) n_z dS, likewise for y, and
// ∫ (z - z_r) dV = ∫ (z^2/2 - z_r z) n_z dS; quadratic integrands, so the
// edge-midpoint rule on each triangle of a panel's fan is exact.
Vec3 submerged_first_moment(const hydra::BemGeometry& geo, int body, const Vec3& ref) {
  Vec3 m = Vec3::Zero();
  auto integrand = [&](const Vec3& x) {
    return Vec3(x.z() * (x.x() - ref.x()), x.z() * (x.y() - ref.y()), 0.5 * x.z() * x.z() - ref.z() * x.z());
  };
  for (int p = 0; p < geo.panel_count(); ++p) {
    if (geo.body_of_panel[p] != body) continue;
    const auto& v = geo.panels[p].vertices;
    for (int i = 1; i + 1 < geo.panels[p].vertex_count; ++i) {
      Vec3 area = 0.5 * (v[i] - v[0]).cross(v[i + 1] - v[0]);
      if (area.dot(geo.panels[p].normal) < 0) area = -area;  // n out of the body
      const Vec3 mean =
          (integrand(0.5 * (v[0] + v[i])) + integrand(0.5 * (v[i] + v[i + 1])) + integrand(0.5 * (v[i + 1] + v[0]))) /
          3;
      m += mean * area.z();
    }
  }
  return m;
}

std::string metres(double v) {
  std::ostringstream o;
  o.precision(4);
  o << v << " m";
  return o.str();
}

// The surface of body b must enclose all of b and none of the other bodies:
// otherwise the momentum balance in V would include the force on another body.
// Every hull must also clear it by kClearance R: its quadrature points must
// lie in the fluid, not on (or a fraction of a panel from) a hull.
constexpr double kClearance = 0.05;

// The section's description in messages: "radius 3 m" or "semi-axes 174 m x 24 m".
std::string section(const ControlSurface& c) {
  return c.a == c.b ? "radius " + metres(c.a) : "semi-axes " + metres(c.a) + " x " + metres(c.b);
}

void check_surface(const hydra::BemGeometry& geo, int body, const ControlSurface& c, bool on_sea_bed) {
  const std::string name = "middle_field: body '" + geo.body_names[body] + "': ";
  const double depth = c.depth, clearance = kClearance * std::min(c.a, c.b);
  for (int p = 0; p < geo.panel_count(); ++p) {
    const auto& panel = geo.panels[p];
    for (int v = 0; v < panel.vertex_count; ++v) {
      const Vec3& x = panel.vertices[v];
      const double rho = c.rho(x);
      const bool inside = rho <= 1 - kClearance && (on_sea_bed || x.z() >= -depth + clearance);
      const bool near = rho < 1 + kClearance && x.z() > -depth - clearance;
      if (geo.body_of_panel[p] == body && !inside)
        throw hydra::InputError(
            name + "the control surface (" + section(c) + ", depth " + metres(depth) +
            ") does not enclose the body with a clearance of 5% of the radius; increase 'radius'/'depth' or set "
            "them to 0 (automatic)");
      if (geo.body_of_panel[p] != body && near)
        throw hydra::InputError(name + "its control surface (" + section(c) + " about (" + metres(c.centre.x()) + ", " +
                                metres(c.centre.y()) + ")) contains or touches body '" +
                                geo.body_names[geo.body_of_panel[p]] +
                                "' (which must clear it by 5% of the radius); reduce 'radius' so that each control "
                                "surface contains only its own body");
    }
  }
}

struct Options {
  bool ellipse = false;  // shape: ellipse
  double radius = 0.0, depth = 0.0, panels_per_wavelength = 10.0;
  long long min_circumference = 64;
};

class MiddleField final : public hydra::DriftMethod {
 public:
  explicit MiddleField(const Options& o) : o_(o) {}

  std::vector<hydra::DriftValue> compute(const hydra::DriftInput& in, int heading) const override {
    std::vector<hydra::DriftValue> out;
    const auto& sol = in.solution;
    for (int b = 0; b < sol.body_count(); ++b) {
      Drift f;
      if (!sol.limiting_frequency()) f = body_drift(in, heading, b);
      for (int d = 0; d < 6; ++d)
        if (f.vertical || d == 0 || d == 1 || d == 5) out.push_back({b, d, "total", f.wrench[d]});
    }
    return out;
  }

 private:
  using Vec6 = Eigen::Matrix<double, 6, 1>;
  struct Drift {
    Vec6 wrench = Vec6::Zero();  // Fx, Fy, Fz, Mx, My, Mz about the reference point
    bool vertical = true;        // Fz, Mx, My valid (star-shaped waterline)
  };

  // Control surface of body b at wavenumber k (see the parameter docs for the
  // automatic sizes); `h` the quadrature interval.
  ControlSurface surface(const hydra::FirstOrderSolution& sol, int b, double& h) const {
    const auto& geo = sol.geometry();
    const BodyExtent e = body_extent(geo, b);
    ControlSurface c;
    c.centre = e.centre;
    double gap = 0.0;
    if (o_.ellipse) {  // 1.5 x the bounding box's half sides: the box's corners at rho = 0.94
      c.a = 1.5 * e.half_x, c.b = 1.5 * e.half_y;
      gap = std::min(c.a - e.half_x, c.b - e.half_y);
    } else {
      c.a = c.b = o_.radius > 0 ? o_.radius : 1.5 * e.radius;
      gap = c.a - e.radius;
    }
    c.depth = o_.depth > 0 ? o_.depth : e.draft + gap;
    if (!sol.environment().deep()) c.depth = std::min(c.depth, sol.environment().depth);  // the sea bed closes V
    // A body standing on the sea bed: the bed closes V under it and round it.
    const bool on_sea_bed = !sol.environment().deep() && e.draft >= sol.environment().depth * (1 - 1e-9);
    check_surface(geo, b, c, on_sea_bed);  // before sizing the quadrature by the (then positive) gap
    const double wavelength = 2 * kPi / sol.wavenumber();
    // The integrand varies on the wavelength and, near the body, on the gap.
    h = std::min(wavelength / o_.panels_per_wavelength, gap);
    // Points along the section at most h apart (|dx/dt| <= max(a, b)).
    const int n_theta = intervals(2 * kPi * c.size(), h, static_cast<int>(o_.min_circumference));
    return build_surface(c, h, n_theta, !on_sea_bed);
  }

  static Vec6 wrench(const Vec3& arm, const Vec3& force) {
    Vec6 w;
    w << force, arm.cross(force);
    return w;
  }

  // Eqs. (3)-(5): the body's waterline strips, its waterplane and the shift of
  // its volume below z = 0 (zero for a fixed body); `flow` rows from `row` on
  // are the waterline field points.
  static Vec6 hull_terms(const hydra::DriftInput& in, int heading, int b, const ControlSurface& c,
                         const std::vector<WaterlinePoint>& wl, const hydra::FlowValues& flow, std::size_t row) {
    const auto& sol = in.solution;
    const double rho_g = sol.environment().rho * sol.environment().g, omega = sol.omega();
    const Vec3 ref = sol.geometry().reference_points[b];
    const RigidMotion m = hydra::rigid_motion(in.rao, b, heading);
    Vec6 out = Vec6::Zero();
    for (const auto& q : wl) {  // eq. (3) with X = xi + alpha x r at the waterline
      const std::size_t i = row++;
      const Cd vn = flow.velocity[0](i, 0) * q.normal.x() + flow.velocity[1](i, 0) * q.normal.y();
      const Cd eta =
          Cd(0, -omega / sol.environment().g) * (flow.potential(i, 0) - 0.25 * q.length * vn);  // at the midpoint
      const CVec3 X = m.displacement(q.mid - ref);
      const Cd zeta_r = eta - X.z(), x_n = X.x() * q.normal.x() + X.y() * q.normal.y();
      const double excess = 0.25 * q.slope * std::norm(zeta_r) - 0.5 * (x_n * std::conj(eta)).real();
      out += wrench(q.mid - ref, Vec3(0, 0, -rho_g * excess * q.length));
    }
    if (m.at_rest()) return out;
    // Eq. (4): the fluid gains <(H r)_3> dA over the waterplane; eq. (5): the
    // first-order slab dV_1, dm_1 moved by the motion.
    Cd dV1 = 0;
    CVec3 dm1 = CVec3::Zero();
    for (const auto& p : waterplane(sol.geometry(), b, c.centre)) {
      const Vec3 r = p.x - ref;
      out += wrench(r, Vec3(0, 0, -rho_g * hydra::mean_rotation_h(m.alpha, r).z() * p.weight));
      const Cd X3 = m.displacement(r).z();
      dV1 -= X3 * p.weight;
      dm1 -= r.cast<Cd>() * (X3 * p.weight);
    }
    const Vec3 dm = 0.5 * (m.xi * std::conj(dV1)).real() + mean_cross(m.alpha, dm1) +
                    hydra::mean_rotation_h(m.alpha, submerged_first_moment(sol.geometry(), b, ref));
    out.tail<3>() += (-dm).cross(Vec3(0, 0, -rho_g));  // the fluid's first moment loses dm
    return out;
  }

  Drift body_drift(const hydra::DriftInput& in, int heading, int b) const {
    const auto& sol = in.solution;
    const auto& geo = sol.geometry();
    const double rho = sol.environment().rho, g = sol.environment().g, omega = sol.omega();
    double h = 0;
    const ControlSurface s = surface(sol, b, h);
    std::vector<SurfacePoint> free_surface;
    std::vector<WaterlinePoint> hull_waterline;
    // An elliptic section gives surge, sway and yaw only: its Fz and My on the
    // KCS (gap 8 m beside the hull, rays 3-5 m apart there) were 18 % and 35 %
    // off the circle's (which are radius-independent) and moved toward them
    // with a 3 x denser free surface, unresolved at the default density;
    // Fx, Fy, Mz agreed within 0.1 % (docs/drift.md).
    if (s.a == s.b) free_surface = build_free_surface(geo, b, s, h);
    const bool vertical = !free_surface.empty() && !s.on_sea_bed;
    if (vertical) hull_waterline = body_waterline(geo, b, -1e-6 * s.size());
    std::vector<Vec3> points;
    for (const auto* set :
         std::array<const std::vector<SurfacePoint>*, 3>{&s.wall_and_bottom, &s.waterline, &free_surface})
      for (const auto& q : *set) points.push_back(q.x);
    for (const auto& q : hull_waterline) points.push_back(q.field);
    const hydra::FlowValues flow = sol.total_flow(sol.field_flow(points), points, in.rao, heading);
    const Vec3 ref = geo.reference_points[b];
    Drift f;
    f.vertical = vertical;
    std::size_t row = 0;
    auto velocity = [&](std::size_t i) {
      return Eigen::Vector3cd(flow.velocity[0](i, 0), flow.velocity[1](i, 0), flow.velocity[2](i, 0));
    };
    auto eta2 = [&](std::size_t i) { return std::norm(omega / g * flow.potential(i, 0)); };  // eta = -(i omega/g) Phi
    for (const auto& q : s.wall_and_bottom) {  // eq. (1): mean p2 n + rho mean[v v_n], (1/2) Re{a conj(b)} each
      const Eigen::Vector3cd v = velocity(row++);
      const Cd vn = hydra::normal_component(v, q.normal);
      const Vec3 flux = -0.25 * rho * v.squaredNorm() * q.normal + 0.5 * rho * (v * std::conj(vn)).real();
      f.wrench += wrench(q.x - ref, -q.weight * flux);
    }
    for (const auto& q : s.waterline)  // eq. (1): hydrostatic strip on Gamma_C, acting at z = 0
      f.wrench += wrench(q.x - ref, -0.25 * rho * g * eta2(row++) * q.weight * q.normal);
    for (const auto& q : free_surface) {  // eq. (2): mean excess weight rho g <eta2> over S_F0
      const double rho_g_eta2 = rho * (0.5 * omega * omega * eta2(row) - 0.25 * velocity(row).squaredNorm());
      ++row;
      f.wrench += wrench(q.x - ref, Vec3(0, 0, -rho_g_eta2 * q.weight));
    }
    if (vertical) f.wrench += hull_terms(in, heading, b, s, hull_waterline, flow, row);
    return f;
  }

  Options o_;
};

std::vector<hydra::ParamSpec> params() {
  using hydra::ParamSpec;
  using hydra::ParamType;
  return {
      ParamSpec{"shape",
                ParamType::string,
                "",
                std::string("circle"),
                {},
                {},
                {"circle", "ellipse"},
                "the control cylinder's section: circle; ellipse of semi-axes 1.5 x the body's half length and half "
                "beam, fewer points round a slender hull (a ship's), surge, sway and yaw only"},
      ParamSpec{"radius",
                ParamType::real,
                "m",
                0.0,
                0.0,
                {},
                {},
                "control cylinder radius about the body's horizontal centre (shape: circle); 0: 1.5 x the body's "
                "largest horizontal distance from it"},
      ParamSpec{"depth",
                ParamType::real,
                "m",
                0.0,
                0.0,
                {},
                {},
                "depth of the bottom disc closing the cylinder; 0: body draft + (radius - body half-extent); "
                "capped at the water depth"},
      ParamSpec{
          "panels_per_wavelength",
          ParamType::real,
          "",
          10.0,
          2.0,
          1000.0,
          {},
          "quadrature intervals per wavelength on the control and free surfaces (also at most one per radial gap)"},
      ParamSpec{"min_circumference",
                ParamType::integer,
                "",
                64LL,
                8.0,
                100000.0,
                {},
                "least number of quadrature points round the control cylinder"},
  };
}

MiddleField* create(const hydra::ParamSet& p) {
  Options o;
  o.ellipse = p.string("shape") == "ellipse";
  o.radius = p.real("radius");
  if (o.ellipse && o.radius > 0)
    throw hydra::InputError("middle_field: 'radius' is the circle's; shape: ellipse takes its semi-axes from the body");
  o.depth = p.real("depth");
  o.panels_per_wavelength = p.real("panels_per_wavelength");
  o.min_circumference = p.integer("min_circumference");
  return new MiddleField(o);
}

}  // namespace

HYDRA_PLUGIN({.name = "middle_field",
              .version = "1.1.0",
              .summary = "mean drift from the momentum flux through a control cylinder round each body (6 dofs; "
                         "surge, sway, yaw only if a ray from the centre crosses the waterline twice)"},
             hydra::entry<MiddleField>({}, params(), create))

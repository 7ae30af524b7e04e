// near_field: mean wave drift force and moment by direct integration of the
// second-order pressure over the mean wetted surface and the waterline
// (Pinkster & van Oortmerssen 1977; Pinkster 1980, PhD thesis Delft, ch. 3,
// eq. 3.23 ff., written there for e^{-i omega t}).
//
// Derivation in our convention (docs/conventions.md: e^{+i omega t}, n out of
// the body into the fluid, F = -∫ p N dS over the instantaneous wetted
// surface). A body point x (relative to the reference point r_b) moves to
// x + X + H x with X = xi + alpha x x and the quadratic part of the rotation
// matrix H x = (1/2) alpha x (alpha x x); the normal becomes n + alpha x n + H n.
// The pressure p = -rho g z - rho dPhi/dt - (1/2) rho |grad Phi|^2 expanded
// about the mean surface S0 gives the mean second-order force as the sum of
// (time averages <a b> = (1/2) Re{a conj(b)} of complex amplitudes):
//   I   waterline: the hydrostatic pressure on the strip between z = 0 and the
//       relative elevation zeta_r = eta - (xi_3 + alpha_1 y - alpha_2 x),
//       eta = -(1/g) dPhi/dt = -(i omega / g) Phi:
//         F_I = -(1/4) rho g ∮ |zeta_r|^2 n_wl dl ,
//       n_wl = the unit horizontal waterline normal plus, for a flared hull, the
//       vertical part n_z / sqrt(1 - n_z^2) of the strip's slanted area
//       (strip width zeta_r / sqrt(1 - n_z^2) along the hull);
//   II  velocity squared: p2 = -(1/2) rho |grad Phi|^2 has mean -(1/4) rho |grad Phi|^2:
//         F_II = +(1/4) rho ∫ |grad Phi|^2 n dS ;
//   III first-order pressure at the displaced point: the dynamic part of
//       p1(x + X) - p1(x) = X . grad(-rho dPhi/dt) = -rho X . grad(i omega Phi), so
//         F_III = -∫ <X . grad p1> n dS = +(1/2) rho ∫ Re{conj(X) . i omega grad Phi} n dS
//       (formulas.md writes -(1/2) rho Re{conj(X) . grad(-i omega Phi)} for
//       e^{-i omega t}; conjugated to ours that is the opposite sign: its
//       leading minus contradicts F = -∫ p n dS with the pressure above; the
//       far-field check in test_near_field.cpp confirms the sign used here);
//   IV  rotation of the first-order force: -∫ p1 (alpha x n) dS = alpha x F1p, with
//       Newton's law for the first-order fluid force, alpha x F1p =
//       alpha x F1 - alpha x (alpha x F0), F1 = -omega^2 m (xi + alpha x r_G) the
//       first-order inertia force and F0 = rho g V e_z the buoyancy
//       (Pinkster 1980 eq. 3.32). The inertia part is term IV:
//         F_IV = (1/2) Re{alpha x conj(F1)};
//   V   the remaining hydrostatic products, from H and from -alpha x (alpha x F0):
//         F_V = rho g ∫ (H x)_3 n dS - H F0 ,   <H> y = (1/4) Re{alpha x (conj(alpha) x y)} ,
//       whose horizontal part vanishes (∫ x_j n_i dS = V delta_ij - waterplane
//       term; Pinkster 1980: H affects F_z and the moments only).
// Moments about the mean position of the reference point r_b, the same
// expansion with the arm r = x + X + H x, r x N:
//   I-III  with x x n (x x n_wl on the waterline);
//   IV     <xi x F1> + <alpha x M1>, M1 the moment rows of M_6 (-omega^2 xi_6),
//          the first-order inertia moment about r_b (the rigid-body mass matrix);
//   V      the hydrostatic and gravity remainders of Newton's law for the
//          first-order fluid moment (derivation at second_order_rotation()).
// Mean position: x + X + H x keeps the reference point's mean position fixed,
// so for a rotating body another reference point r' describes the same
// first-order motion but a mean position shifted by <H> (r' - r_b), a second-
// order mean translation; its hydrostatic force -rho g A_wp <H (r' - r_b)>_3
// (and moment) changes F_z, M_x, M_y with the reference point, while F_x, F_y
// do not depend on it (test_near_field.cpp, test 7).
// Complex cross products use hydra::complex_cross (bem/harmonic.hpp), never
// Eigen's cross(), which conjugates its result for complex scalars.
//   VI  external forces: with moorings or a power take-off, F_ext = -(K_ext +
//       i omega B_ext) xi_6 (about r_b), Newton's law gives the first-order
//       fluid force as F1p = F1 - alpha x F0 - F_ext, so the rotated fluid
//       force of IV gains -<alpha x F_ext>, its moment -<xi x F_ext> -
//       <alpha x M_ext> (Pinkster 1980 eq. 3.32 has no external forces).
// Fixed bodies (zero RAO) keep only I and II.
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <map>
#include <mutex>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "hydra/bem/harmonic.hpp"
#include "hydra/drift/drift_method.hpp"
#include "hydra/error.hpp"
#include "hydra/plugin/plugin.hpp"
#include "hydra/util/log.hpp"

namespace {

using hydra::Vec3;
using Cd = std::complex<double>;
using hydra::CVec3;
using Vec6 = Eigen::Matrix<double, 6, 1>;

enum Term {
  kWaterline,
  kVelocitySquared,
  kMotionPressureGradient,
  kRotationInertia,
  kSecondOrderRotation,
  kRotationExternal,
  kTermCount
};
const std::array<const char*, kTermCount> kTermNames = {
    "waterline",        "velocity_squared",      "motion_pressure_gradient",
    "rotation_inertia", "second_order_rotation", "rotation_external"};

// Complex amplitudes: hydra/bem/harmonic.hpp (complex_cross, never Eigen's
// cross(), which conjugates for complex scalars; that bug once gave a rotating
// body's displacement the wrong phase here).
using hydra::complex_cross;
using hydra::mean_cross;

// Force and moment (about the reference point) of a force f applied at arm x.
Vec6 wrench(const Vec3& f, const Vec3& x) {
  Vec6 w;
  w << f, x.cross(f);
  return w;
}

// Total flow (incident + diffracted + radiated by all bodies' motions) at one point.
struct PointFlow {
  Cd potential;
  CVec3 velocity;
};

PointFlow point(const hydra::FlowValues& f, Eigen::Index i) {
  return {f.potential(i, 0), CVec3(f.velocity[0](i, 0), f.velocity[1](i, 0), f.velocity[2](i, 0))};
}

// Squared magnitude |v|^2 = sum |v_c|^2 of a complex vector.
double norm2(const CVec3& v) { return v.squaredNorm(); }

std::vector<Vec3> centroids(const hydra::BemGeometry& g) {
  std::vector<Vec3> c;
  for (const auto& p : g.panels) c.push_back(p.centroid);
  return c;
}

std::vector<Vec3> midpoints(const hydra::BemGeometry& g) {
  std::vector<Vec3> m;
  for (const auto& s : g.waterline) m.push_back(0.5 * (s.start + s.end));
  return m;
}

// ----------------------------------------------------------- sharp edges
// At a convex edge where two hull faces meet with exterior (fluid) angle
// alpha > pi the potential behaves as a0 + a1 r^nu cos(nu theta), nu = pi /
// alpha (Williams 1952), so the velocity across the edge grows like
// r^(nu - 1) and the velocity-squared integrand like r^(2 nu - 2): r^(-2/3) at
// a box edge, r^(-0.93) at the Wigley hull's stem (entrance angle 23 deg). The
// centroid rule on the panels along such an edge then errs like h^(2 nu - 1)
// (h^0.07 at the Wigley stem): refining the mesh barely helps, and in oblique
// seas, where the flow crosses the edge, Fx, Fy and Mz come out wrong (a
// smooth slender hull of the same proportions shows nothing of it; test
// NearField.SmoothSlenderHullObliqueSeasMatchesFarField). Local power-law
// corrections of the edge panels were tried: they fix a box (Fx, Fy within
// 0.5-3% of far_field) but over-correct the thin stem (Fx 25% the other way),
// because how a constant-strength panel represents the singular flow is not
// known to the needed accuracy. So the plugin reports such edges rather than
// patching them: far_field and middle_field have no such term.
struct SharpEdges {
  int count = 0;              // panel edges on sharp convex lines
  double sharpest_deg = 0.0;  // largest angle between the normals of two neighbours
};

// Normals further apart than this mark a sharp edge (box 90 deg, Wigley keel 64
// deg at midship, its stem 157 deg); a faceted smooth surface turns less from
// panel to panel (37 deg round the keel of a 300-panel half-ellipsoid of
// B/T = 1.6, and falling with the panel size).
constexpr double kSharpEdgeDeg = 45.0;

// The sharp convex edges of each body: panel edges shared by two panels of one
// body (vertices matched to 1e-9 of the coordinates' size) whose normals turn
// by more than kSharpEdgeDeg, the second panel bending away from the fluid.
std::vector<SharpEdges> sharp_edges(const hydra::BemGeometry& g) {
  double scale = 1.0;
  for (const auto& p : g.panels) scale = std::max(scale, p.centroid.cwiseAbs().maxCoeff());
  const double quantum = 1e-9 * scale;
  using Key = std::array<long long, 3>;
  auto key = [&](const Vec3& v) {
    return Key{std::llround(v.x() / quantum), std::llround(v.y() / quantum), std::llround(v.z() / quantum)};
  };
  std::map<std::pair<Key, Key>, std::vector<int>> panels_of_edge;
  for (std::size_t p = 0; p < g.panels.size(); ++p) {
    const auto& panel = g.panels[p];
    for (int v = 0; v < panel.vertex_count; ++v) {
      Key a = key(panel.vertices[v]), b = key(panel.vertices[(v + 1) % panel.vertex_count]);
      if (a == b) continue;
      if (b < a) std::swap(a, b);
      panels_of_edge[{a, b}].push_back(static_cast<int>(p));
    }
  }
  std::vector<SharpEdges> out(static_cast<std::size_t>(g.body_count()));
  for (const auto& [edge, panels] : panels_of_edge) {
    if (panels.size() != 2) continue;  // a free (waterline) edge, or not manifold
    const auto &pi = g.panels[panels[0]], &pj = g.panels[panels[1]];
    const int body = g.body_of_panel[panels[0]];
    if (body != g.body_of_panel[panels[1]]) continue;
    const double turn = std::acos(std::clamp(pi.normal.dot(pj.normal), -1.0, 1.0)) * 180.0 / std::numbers::pi;
    const bool convex = (pj.centroid - pi.centroid).dot(pi.normal) < 0.0;
    if (!convex || turn <= kSharpEdgeDeg) continue;
    auto& e = out[static_cast<std::size_t>(body)];
    ++e.count;
    e.sharpest_deg = std::max(e.sharpest_deg, turn);
  }
  return out;
}

void warn_about_sharp_edges(const hydra::BemGeometry& g) {
  const auto edges = sharp_edges(g);
  for (int b = 0; b < g.body_count(); ++b) {
    const auto& e = edges[static_cast<std::size_t>(b)];
    if (e.count == 0) continue;
    hydra::log::warning(fmt::format(
        "near_field: body '{}' has {} panel edges on sharp convex edges (neighbouring normals up to {:.0f} deg "
        "apart); the velocity-squared term converges very slowly there, so its Fx, Fy, Mz may be off by 10% or "
        "more in oblique seas: compare with far_field or middle_field (docs/drift.md)",
        g.body_names[static_cast<std::size_t>(b)], e.count, e.sharpest_deg));
  }
}

// Everything one body's terms need at one heading.
struct BodyContext {
  const hydra::BemGeometry& geometry;
  int body;
  Vec3 ref;
  hydra::RigidMotion motion;
  double omega, rho, g;
};

// Term I (Pinkster 1980 eq. 3.23, first term): -(1/4) rho g ∮ |zeta_r|^2 n_wl dl.
Vec6 waterline_term(const BodyContext& c, const hydra::FlowValues& total_wl, bool flare) {
  Vec6 out = Vec6::Zero();
  const Cd eta_factor(0.0, -c.omega / c.g);  // eta = -(i omega / g) Phi on z = 0
  for (std::size_t s = 0; s < c.geometry.waterline.size(); ++s) {
    const auto& seg = c.geometry.waterline[s];
    if (c.geometry.body_of_panel[static_cast<std::size_t>(seg.panel)] != c.body) continue;
    const Vec3 x = 0.5 * (seg.start + seg.end) - c.ref;
    const Cd eta = eta_factor * total_wl.potential(static_cast<Eigen::Index>(s), 0);
    const Cd zeta_r = eta - c.motion.displacement(x).z();  // X_3 = xi_3 + alpha_1 y - alpha_2 x
    Vec3 n = seg.normal;  // unit horizontal: the strip's horizontal projection per unit length is exact
    if (flare) {
      // The strip's slanted width is zeta_r / sqrt(1 - n_z^2): its vertical
      // projection adds n_z / sqrt(1 - n_z^2) (panel normal as the hull slope).
      const double nz = c.geometry.panels[static_cast<std::size_t>(seg.panel)].normal.z();
      n.z() = nz / std::sqrt(std::max(1.0 - nz * nz, 1e-12));
    }
    out += wrench(-0.25 * c.rho * c.g * std::norm(zeta_r) * seg.length() * n, x);
  }
  return out;
}

// Terms II and III over the body's panels (Pinkster 1980 eq. 3.23, 2nd and 3rd terms).
void surface_terms(const BodyContext& c, const hydra::FlowValues& total, Vec6& velocity_squared,
                   Vec6& motion_gradient) {
  velocity_squared.setZero();
  motion_gradient.setZero();
  const Cd i_omega(0.0, c.omega);
  for (std::size_t p = 0; p < c.geometry.panels.size(); ++p) {
    if (c.geometry.body_of_panel[p] != c.body) continue;
    const auto& panel = c.geometry.panels[p];
    const Vec3 x = panel.centroid - c.ref;
    const CVec3 v = point(total, static_cast<Eigen::Index>(p)).velocity;
    const Vec3 nds = panel.normal * panel.area;
    velocity_squared += wrench(0.25 * c.rho * norm2(v) * nds, x);
    // <X . grad(dPhi/dt)> = (1/2) Re{conj(X) . i omega grad Phi} (no conjugation inside the dot)
    const CVec3 X = c.motion.displacement(x);
    const double mean_x_grad = 0.5 * (X.conjugate().cwiseProduct(i_omega * v)).sum().real();
    motion_gradient += wrench(c.rho * mean_x_grad * nds, x);
  }
}

// Term IV: <alpha x F1> and, for the moment, <xi x F1> + <alpha x M1>, with
// (F1, M1) = M_6 (-omega^2 xi_6) the first-order inertia force and moment about
// the reference point (rigid-body mass matrix, Pinkster 1980 eq. 3.32).
Vec6 rotation_inertia_term(const BodyContext& c, const hydra::MassProperties& mass) {
  Eigen::Matrix<Cd, 6, 1> xi6;
  xi6 << c.motion.xi, c.motion.alpha;
  const Eigen::Matrix<Cd, 6, 1> inertia =
      (-c.omega * c.omega) * hydra::rigid_body_mass_matrix(mass, c.ref).cast<Cd>() * xi6;
  const CVec3 F1 = inertia.head<3>(), M1 = inertia.tail<3>();
  Vec6 out;
  out << mean_cross(c.motion.alpha, F1), mean_cross(c.motion.xi, F1) + mean_cross(c.motion.alpha, M1);
  return out;
}

// Term VI: -<alpha x F_ext> and -<xi x F_ext> - <alpha x M_ext> with
// (F_ext, M_ext) = -(K_ext + i omega B_ext) xi_6, the first-order external
// force and moment about the reference point, which the fluid force of term IV
// does not contain (F1p = F1 - alpha x F0 - F_ext).
Vec6 rotation_external_term(const BodyContext& c, const hydra::ExternalForces& external) {
  Eigen::Matrix<Cd, 6, 1> xi6;
  xi6 << c.motion.xi, c.motion.alpha;
  const Eigen::Matrix<Cd, 6, 1> minus_external =
      (external.stiffness.cast<Cd>() + Cd(0.0, c.omega) * external.damping.cast<Cd>()) * xi6;
  const CVec3 F = minus_external.head<3>(), M = minus_external.tail<3>();
  Vec6 out;
  out << mean_cross(c.motion.alpha, F), mean_cross(c.motion.xi, F) + mean_cross(c.motion.alpha, M);
  return out;
}

// Term V: the hydrostatic (and, for moments, gravity) products left once the
// first-order fluid force and moment on S0 are replaced by the inertia ones.
// With p0 = -rho g z (z absolute), F0 = -∫ p0 n dS, M0 = -∫ p0 x x n dS, the
// weight W = -m g e_z at the CoG arm r_G, and Newton's law to first order
//   F1p = F1 - alpha x F0 ,
//   M1p = M1 - (xi + alpha x r_G) x W - xi x F0 - alpha x M0 ,
// (F1p, M1p: first-order pressure p1 = -rho g X_3 - rho dPhi/dt on S0), the
// second-order products of p0 and p1 with the moving arm and normal are
//   force : -<alpha x (alpha x F0)> + rho g ∫ (<H> x)_3 n dS + <H> F0 = rho g ∫ (<H> x)_3 n dS - <H> F0 ,
//   moment: -<xi x (alpha x F0)> - <alpha x (xi x F0)> - <alpha x ((xi + alpha x r_G) x W)>
//           - <alpha x (alpha x M0)> + rho g ∫ (<H> x)_3 x x n dS
//           + rho g ∫ z [<H> x x n + <X x (alpha x n)> + x x <H> n] dS ,
// where <alpha x (alpha x y)> = 2 <H> y.
Vec6 second_order_rotation_term(const BodyContext& c, const hydra::MassProperties& mass) {
  const CVec3& a = c.motion.alpha;
  const CVec3& xi = c.motion.xi;
  const double rho_g = c.rho * c.g;
  Vec3 F0 = Vec3::Zero(), M0 = Vec3::Zero(), force = Vec3::Zero(), moment = Vec3::Zero();
  for (std::size_t p = 0; p < c.geometry.panels.size(); ++p) {
    if (c.geometry.body_of_panel[p] != c.body) continue;
    const auto& panel = c.geometry.panels[p];
    const Vec3 x = panel.centroid - c.ref, n = panel.normal;
    const double z = panel.centroid.z(), dS = panel.area;
    F0 += rho_g * z * n * dS;
    M0 += rho_g * z * x.cross(n) * dS;
    const double hx3 = hydra::mean_rotation_h(a, x).z();
    force += rho_g * hx3 * n * dS;
    moment += rho_g * hx3 * x.cross(n) * dS;
    const Vec3 arm_normal = hydra::mean_rotation_h(a, x).cross(n) +
                            mean_cross(c.motion.displacement(x), complex_cross(a, n.cast<Cd>())) +
                            x.cross(hydra::mean_rotation_h(a, n));
    moment += rho_g * z * arm_normal * dS;
  }
  force -= hydra::mean_rotation_h(a, F0);
  const CVec3 F0c = F0.cast<Cd>();
  const CVec3 W = Vec3(0.0, 0.0, -mass.mass * c.g).cast<Cd>();
  const CVec3 rG = (mass.cog - c.ref).cast<Cd>();
  moment -= mean_cross(xi, complex_cross(a, F0c)) + mean_cross(a, complex_cross(xi, F0c));
  // <alpha x ((xi + alpha x r_G) x W)> = (1/2) Re{alpha x conj((xi + alpha x r_G) x W)}
  moment -= mean_cross(a, complex_cross(xi + complex_cross(a, rG), W));
  moment -= 2.0 * hydra::mean_rotation_h(a, M0);
  Vec6 out;
  out << force, moment;
  return out;
}

class NearField final : public hydra::DriftMethod {
 public:
  explicit NearField(const hydra::ParamSet& p) : flare_(p.boolean("flare_correction")) {}

  std::vector<hydra::DriftValue> compute(const hydra::DriftInput& input, int heading) const override {
    const auto& s = input.solution;
    if (!s.has_velocities())
      throw hydra::Error("near_field: the first-order solution has no fluid velocities; solve with velocities");
    if (s.limiting_frequency()) return zero_drift(s.body_count());
    const auto& g = s.geometry();
    warn_once_about_sharp_edges(g);
    const hydra::FlowValues panels = s.panel_flow();  // kept with the solution for the other headings
    const hydra::FlowValues total = s.total_flow(panels, centroids(g), input.rao, heading);
    const hydra::FlowValues total_wl = s.total_flow(s.waterline_flow(panels), midpoints(g), input.rao, heading);
    std::vector<hydra::DriftValue> out;
    for (int b = 0; b < s.body_count(); ++b) {
      const hydra::MassProperties mass =
          b < static_cast<int>(input.mass.size()) ? input.mass[b] : hydra::MassProperties{};
      const BodyContext c{g,
                          b,
                          g.reference_points[b],
                          hydra::rigid_motion(input.rao, b, heading),
                          s.omega(),
                          s.environment().rho,
                          s.environment().g};
      std::array<Vec6, kTermCount> terms;
      terms[kWaterline] = waterline_term(c, total_wl, flare_);
      surface_terms(c, total, terms[kVelocitySquared], terms[kMotionPressureGradient]);
      terms[kRotationInertia] = rotation_inertia_term(c, mass);
      terms[kSecondOrderRotation] = second_order_rotation_term(c, mass);
      terms[kRotationExternal] = b < static_cast<int>(input.external.size())
                                     ? rotation_external_term(c, input.external[static_cast<std::size_t>(b)])
                                     : Vec6::Zero();
      append(out, b, terms);
    }
    return out;
  }

 private:
  static void append(std::vector<hydra::DriftValue>& out, int body, const std::array<Vec6, kTermCount>& terms) {
    Vec6 total = Vec6::Zero();
    for (const auto& t : terms) total += t;
    for (int d = 0; d < 6; ++d) {
      out.push_back({body, d, "total", total[d]});
      for (int t = 0; t < kTermCount; ++t) out.push_back({body, d, kTermNames[t], terms[t][d]});
    }
  }

  // omega = 0 or infinity: no waves, no drift.
  static std::vector<hydra::DriftValue> zero_drift(int bodies) {
    std::vector<hydra::DriftValue> out;
    std::array<Vec6, kTermCount> zero;
    zero.fill(Vec6::Zero());
    for (int b = 0; b < bodies; ++b) append(out, b, zero);
    return out;
  }

  // Once per geometry, not per frequency and heading.
  void warn_once_about_sharp_edges(const hydra::BemGeometry& g) const {
    std::lock_guard<std::mutex> lock(mutex_);
    if (warned_geometry_ == &g) return;
    warned_geometry_ = &g;
    warn_about_sharp_edges(g);
  }

  bool flare_;
  mutable std::mutex mutex_;
  mutable const hydra::BemGeometry* warned_geometry_ = nullptr;
};

const hydra::ParamSpec kFlareCorrection{
    "flare_correction",
    hydra::ParamType::boolean,
    "",
    true,
    std::nullopt,
    std::nullopt,
    {},
    "add the vertical part n_z/sqrt(1-n_z^2) of the waterline strip on flared hulls"};

}  // namespace

HYDRA_PLUGIN({.name = "near_field",
              .version = "1.0.0",
              .summary = "mean drift, 6 dofs, by direct pressure integration over the hull and waterline (Pinkster "
                         "1980)"},
             hydra::entry<NearField>({}, {kFlareCorrection}))

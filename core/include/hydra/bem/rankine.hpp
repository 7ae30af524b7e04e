#pragma once
// Exact integrals of the Rankine kernel 1/|x - xi| and of its derivatives over
// one flat panel (triangle or quadrilateral), the building blocks of the
// influence matrices of a constant-strength panel method.
//
// Definitions (x: field point, xi: point of the panel P, n: panel.normal, the
// unit normal out of the body into the fluid, docs/conventions.md):
//
//   S(x)    = ∫_P 1/|x-xi| dS_xi                               source potential
//   ∇S(x)   = ∫_P (xi-x)/|x-xi|^3 dS_xi                         its gradient in x
//   D(x)    = ∫_P ∂/∂n_xi (1/|x-xi|) dS_xi
//           = ∫_P n·(x-xi)/|x-xi|^3 dS_xi                       normal dipole
//
// D is the solid angle the panel subtends at x, positive when x is on the side
// n points to (in the fluid) and negative behind the panel. For a flat panel
// n·∇S = -D identically off the panel.
//
// Method (exact closed forms; Hess & Smith 1964, Newman 1986):
//   The panel is taken in its own plane, through panel.centroid normal to
//   panel.normal: the vertices are projected onto it (a warped quadrilateral,
//   panel.non_planarity > 0, is replaced by its projection, Hess & Smith's
//   "plane quadrilateral element"). In local axes (u, v in the plane, w along
//   n) with x = (u, v, z), edge k from vertex V_k to V_k+1 (anticlockwise seen
//   from the fluid) of length d_k and unit outward in-plane normal m_k, r_k =
//   |x - V_k|, and h_k = (V_k - x)·m_k the in-plane distance of x from the
//   edge's line (positive on the inner side):
//
//     Q_k  = ∫_edge k dl/|x-xi| = log((r_k + r_k+1 + d_k) / (r_k + r_k+1 - d_k))
//     S    = Σ_k h_k Q_k - z D                                             (1)
//     ∂S/∂u, ∂S/∂v = -Σ_k m_k Q_k  (in-plane components)                    (2)
//     ∂S/∂w = -D                                                           (3)
//     D    = 2 sign(z) Σ_k atan2(c_k, E_k),   c_k = h_k d_k,                (4)
//            E_k = r_k r_k+1 + (V_k - x)·(V_k+1 - x) + |z| (r_k + r_k+1)
//
//   (1) is the constant-source potential of Hess & Smith (1964), written as in
//   Newman (1986) as an edge sum minus |z| times the solid angle (obtained from
//   the divergence theorem in the plane, ∇·(ρ (r - |z|)/ρ²) = 1/r). (2) is the
//   divergence theorem again, ∂_u S = -∮ m_u/|x-xi| dl: Hess & Smith's in-plane
//   velocity components of the source panel; it is continuous across the panel
//   and finite on it. (3) holds for a flat panel. (4) is the solid angle:
//   van Oosterom & Strackee (1983, IEEE Trans. Biomed. Eng. BME-30(2), 125-126)
//   tan(Ω/2) = [R1 R2 R3] / (R1R2R3 + (R1·R2)R3 + (R1·R3)R2 + (R2·R3)R1)
//   applied to the triangles (foot of the perpendicular from x, V_k, V_k+1),
//   whose signed sum is the panel, divided through by |z| (Newman 1986 derives
//   the same solid angle geometrically). Its only cancellation is close above
//   an edge, where x really sees the edge; unlike a fan from a vertex it has no
//   artificial diagonal along which the VOS denominator vanishes.
//   Equation numbers of the two papers are not quoted here (they could not be
//   checked against the originals); the formulas are stated in full above and
//   verified against independent 2-D adaptive quadrature in
//   tests/unit/test_rankine.cpp (agreement 2e-13 relative or better).
//
//   Numerics: r_k + r_k+1 - d_k is evaluated without cancellation as
//   (r_k + t_k) + (r_k+1 - t_k+1), t = (V - x)·e_k along the edge, each bracket
//   rewritten as (h_k^2 + z^2)/(r ∓ t) when it would cancel, so the edge
//   logarithms are accurate for x near an edge or on its extension line. In
//   E_k the first two terms cancel close above an edge and are then computed
//   as |R_k x R_k+1|^2/(r_k r_k+1 - R_k·R_k+1), |R_k x R_k+1|^2 = z^2 d_k^2 + c_k^2.
//   The angles are added as the argument of the product of the E_k + i c_k
//   (one atan2; two when |D| > π, where the product alone would be ambiguous).
//
// Field points on the panel's plane (|z| <= kOnPlaneTolerance * diameter):
//   - D = 0: the principal value. Just above the panel (z -> 0+, inside) the
//     dipole tends to +2π, just below to -2π; the caller adds the jump
//     (+2π for the fluid-side limit of a panel's own dipole). Outside the panel
//     D -> 0 from both sides and 0 is the exact value.
//   - ∇S·n = 0: the average of the two one-sided limits (from the n side the
//     limit is -2π, from behind +2π); the caller adds the jump.
//   - The in-plane components of ∇S are finite and continuous inside the panel
//     (a Cauchy principal value); they are returned exactly, by (2).
//   - S is continuous everywhere and exact.
//   - On an edge or at a vertex the in-plane gradient is logarithmically
//     infinite; the edges through x are then left out of the sum (2) (x is
//     never on an edge of a conforming mesh at a collocation point). S and D
//     stay exact there.
// At the centroid of a square of side a: S = 4 a ln(1 + √2), D = 0, ∇S = 0.
// With outward normals, Σ_j D_j over a closed surface is -4π inside, 0
// outside and -2π at a collocation point on a flat face (own panel: D = 0).
//
// Far field (rankine_far): the multipole expansion about the centroid c of the
// projected polygon (Newman 1986 gives such expansions to arbitrary order;
// Hess & Smith 1964 used monopole and quadrupole) with R = x - c, η = xi - c:
//   1/|R-η| = Σ_n |η|^n P_n(η̂·R̂)/R^(n+1), integrated term by term to n = 4
//   with the exact moments of the polygon (area A, M = ∫ηη, T = ∫ηηη and the
//   fourth moments, kept in PanelGeometry):
//   S ≈ A/R + (3 R·M·R - tr M R^2)/(2R^5) + (5 T(R,R,R) - 3 R^2 t·R)/(2R^7)
//       + (35 ∫(η·R)^4 - 30 R^2 ∫(η·R)^2|η|^2 + 3 R^4 ∫|η|^4)/(8R^9),  t_k = T_iik,
//   and the gradient of that expression (D = -∂S/∂w). The first neglected term
//   is O((a/R)^5) relative (a: panel diameter), O((a/R)^6) for centrally
//   symmetric panels (rectangles, parallelograms).
//
// rankine(): the exact form when |x - c| < far_ratio * diameter, else the
// expansion. kDefaultFarRatio = 10: the far formula's worst relative error at
// 10 diameters, measured over 10^5 random directions for each of squares,
// rectangles of aspect 4 and 10, general, right and needle (10:1) triangles
// and skewed quadrilaterals/trapezoids, is 2.5e-8 in S, 1.5e-7 in |∇S| and
// 5.3e-7 in D (relative to |D|; D's kernel 1/r^3 has the slowest series); at
// 8 diameters D reaches 1.7e-6. tests/unit/test_rankine.cpp checks < 1e-6.
//
// Image in the free surface z = 0: the image source 1/|x - xi'|, xi' = mirror
// of xi, integrated over P equals the integral of 1/|x - eta| over the mirrored
// panel P' = mirrored_in_free_surface(P) (vertices z -> -z, order reversed so
// that n' is the mirror of n, n'_z = -n_z). With M = diag(1, 1, -1):
//   ∫_P 1/|x - M xi| dS            = S_P'(x)  = S_P(M x)
//   ∇_x ∫_P 1/|x - M xi| dS        = ∇S_P'(x) = M ∇S_P(M x)
//   ∫_P ∂/∂n_xi (1/|x - M xi|) dS  = D_P'(x)  = D_P(M x)
// (the derivative is along the original normal n at the original xi: the
// image dipole has the same sign as the mirrored panel's own D). So the image
// terms come either from rankine(mirrored panel, x) or, without building a
// panel, from rankine(P, M x) with the z component of the gradient negated.
//
// Performance: no allocation, no virtual calls. Measured (Release, one core):
// rankine_exact ~85 ns (~1.2e7 evaluations/s), rankine_far ~27 ns. Callers
// looping over N^2 pairs should build one PanelGeometry per panel and use the
// PanelGeometry overloads: the Panel overloads rebuild it on every call.

#include <Eigen/Core>

#include "hydra/mesh/mesh.hpp"

namespace hydra::bem {

struct RankineIntegrals {
  double source = 0.0;                                        // S = ∫_P 1/|x-ξ| dS_ξ
  Eigen::Vector3d source_gradient = Eigen::Vector3d::Zero();  // ∇_x S (n_x·∇S: the adjoint double layer)
  double dipole = 0.0;  // D = ∫_P ∂/∂n_ξ (1/|x-ξ|) dS_ξ, n = panel.normal (signed solid angle)
};

// Far-field switch: exact when |x - c| < kDefaultFarRatio * panel diameter
// (diameter: the largest distance between two vertices). See above.
inline constexpr double kDefaultFarRatio = 10.0;

// A field point closer than this fraction of the panel diameter to the
// panel's plane is on the plane (principal values above).
inline constexpr double kOnPlaneTolerance = 1e-12;

// Per-panel data of the closed forms and the expansion; build once per panel.
struct PanelGeometry {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();   // panel.centroid: the plane's point, local (0, 0, 0)
  Eigen::Vector3d e1 = Eigen::Vector3d::UnitX();      // local u axis (in the plane)
  Eigen::Vector3d e2 = Eigen::Vector3d::UnitY();      // local v axis, e2 = n x e1
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // panel.normal
  Eigen::Vector3d centre =
      Eigen::Vector3d::Zero();  // centroid of the projected polygon (expansion centre, switch distance)
  int vertex_count = 0;         // 3 or 4; 0: degenerate panel (zero or negative
                                // projected area, zero normal): every integral 0
  double u[4] = {0, 0, 0, 0};   // projected vertices, local coordinates
  double v[4] = {0, 0, 0, 0};
  double eu[4] = {0, 0, 0, 0};  // unit direction of edge k (k -> k+1)
  double ev[4] = {0, 0, 0, 0};
  double length[4] = {0, 0, 0, 0};  // length of edge k
  double twice_area[2] = {0, 0};    // 2 x signed area of fan triangles (0,1,2), (0,2,3)
  double area = 0.0;                // area of the projected polygon
  double diameter = 0.0;            // largest vertex-to-vertex distance
  double plane_tolerance = 0.0;     // kOnPlaneTolerance * diameter
  // Moments about `centre` in the local axes, ∫ (u-uc)^p (v-vc)^q dS:
  double m_uu = 0, m_uv = 0, m_vv = 0;                      // p + q = 2
  double t_uuu = 0, t_uuv = 0, t_uvv = 0, t_vvv = 0;        // p + q = 3
  double f_40 = 0, f_31 = 0, f_22 = 0, f_13 = 0, f_04 = 0;  // p + q = 4 (f_pq)
};

PanelGeometry make_panel_geometry(const Panel& panel);

// Exact closed form, any x (on-plane conventions above).
RankineIntegrals rankine_exact(const PanelGeometry& g, const Eigen::Vector3d& x);
RankineIntegrals rankine_exact(const Panel& panel, const Eigen::Vector3d& x);

// Multipole expansion to fourth order about the centroid; < 1e-6 relative for
// |x - centroid| > kDefaultFarRatio * diameter, O((diameter/R)^5) beyond.
// Meant for distant x only (it diverges as x approaches the centroid).
RankineIntegrals rankine_far(const PanelGeometry& g, const Eigen::Vector3d& x);
RankineIntegrals rankine_far(const Panel& panel, const Eigen::Vector3d& x);

// Exact when |x - centroid| < far_ratio * diameter, else the expansion.
RankineIntegrals rankine(const PanelGeometry& g, const Eigen::Vector3d& x, double far_ratio = kDefaultFarRatio);
RankineIntegrals rankine(const Panel& panel, const Eigen::Vector3d& x, double far_ratio = kDefaultFarRatio);

// Mirror image of a panel in the free surface z = 0 (z -> -z, vertex order
// reversed so that its normal is the mirror of panel.normal); see the image
// relations above.
Panel mirrored_in_free_surface(const Panel& panel);

}  // namespace hydra::bem

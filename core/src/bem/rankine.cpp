#include "hydra/bem/rankine.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace hydra::bem {

namespace {

// Adds the moments of order 2, 3 and 4 of the triangle (pu, pv) (coordinates
// relative to the expansion centre) of signed area `area`, by the 6-point
// rule of Dunavant (1985, Int. J. Numer. Meth. Eng. 21, 1129), exact for
// polynomials of degree 4 (tests/unit/test_rankine.cpp checks the moments).
void add_triangle_moments(const double pu[3], const double pv[3], double area, PanelGeometry& g) {
  constexpr double a1 = 0.445948490915965, w1 = 0.223381589678011;
  constexpr double a2 = 0.091576213509771, w2 = 0.109951743655322;
  constexpr double bary[6][3] = {{a1, a1, 1 - 2 * a1}, {a1, 1 - 2 * a1, a1}, {1 - 2 * a1, a1, a1},
                                 {a2, a2, 1 - 2 * a2}, {a2, 1 - 2 * a2, a2}, {1 - 2 * a2, a2, a2}};
  constexpr double weight[6] = {w1, w1, w1, w2, w2, w2};
  for (int i = 0; i < 6; ++i) {
    const double u = bary[i][0] * pu[0] + bary[i][1] * pu[1] + bary[i][2] * pu[2];
    const double v = bary[i][0] * pv[0] + bary[i][1] * pv[1] + bary[i][2] * pv[2];
    const double w = weight[i] * area;
    const double uu = u * u, uv = u * v, vv = v * v;
    g.m_uu += w * uu;
    g.m_uv += w * uv;
    g.m_vv += w * vv;
    g.t_uuu += w * uu * u;
    g.t_uuv += w * uu * v;
    g.t_uvv += w * u * vv;
    g.t_vvv += w * vv * v;
    g.f_40 += w * uu * uu;
    g.f_31 += w * uu * uv;
    g.f_22 += w * uu * vv;
    g.f_13 += w * uv * vv;
    g.f_04 += w * vv * vv;
  }
}

// r_k + r_k+1 - d_k for an edge, without cancellation: with t = (V - x)·e
// along the edge (t2 = t1 + d) and the squared distance delta2 = h^2 + z^2 of
// x from the edge's line, r1 + t1 = delta2 / (r1 - t1) when t1 < 0 and
// r2 - t2 = delta2 / (r2 + t2) when t2 > 0.
inline double sum_minus_length(double r1, double t1, double r2, double t2, double delta2) {
  const double a = t1 < 0.0 ? delta2 / (r1 - t1) : r1 + t1;
  const double b = t2 > 0.0 ? delta2 / (r2 + t2) : r2 - t2;
  return a + b;
}

}  // namespace

PanelGeometry make_panel_geometry(const Panel& panel) {
  PanelGeometry g;
  const int n = panel.vertex_count == 3 ? 3 : 4;
  const double nn = panel.normal.norm();
  if (!(nn > 0.0) || !(panel.area > 0.0)) return g;  // degenerate: vertex_count 0
  g.normal = panel.normal / nn;
  g.origin = panel.centroid;
  // Local axes: e1 along the projected first edge (or any in-plane direction).
  Eigen::Vector3d t = panel.vertices[1] - panel.vertices[0];
  t -= t.dot(g.normal) * g.normal;
  if (!(t.norm() > 0.0)) t = g.normal.unitOrthogonal();
  g.e1 = t.normalized();
  g.e2 = g.normal.cross(g.e1);
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d d = panel.vertices[k] - g.origin;
    g.u[k] = d.dot(g.e1);
    g.v[k] = d.dot(g.e2);
  }
  double diameter = 0.0;
  for (int k = 0; k < n; ++k) {
    const int k1 = (k + 1) % n;
    const double du = g.u[k1] - g.u[k], dv = g.v[k1] - g.v[k];
    const double len = std::sqrt(du * du + dv * dv);
    g.length[k] = len;
    g.eu[k] = len > 0.0 ? du / len : 0.0;
    g.ev[k] = len > 0.0 ? dv / len : 0.0;
    for (int j = k + 1; j < n; ++j) {
      const double a = g.u[j] - g.u[k], b = g.v[j] - g.v[k];
      diameter = std::max(diameter, std::sqrt(a * a + b * b));
    }
  }
  auto twice_area = [&](int a, int b, int c) {
    return (g.u[b] - g.u[a]) * (g.v[c] - g.v[a]) - (g.u[c] - g.u[a]) * (g.v[b] - g.v[a]);
  };
  g.twice_area[0] = twice_area(0, 1, 2);
  g.twice_area[1] = n == 4 ? twice_area(0, 2, 3) : 0.0;
  g.area = 0.5 * (g.twice_area[0] + g.twice_area[1]);
  if (!(g.area > 0.0) || !(diameter > 0.0)) return PanelGeometry{};  // inverted or degenerate projection
  g.diameter = diameter;
  g.plane_tolerance = kOnPlaneTolerance * diameter;
  g.vertex_count = n;

  // Centroid of the projected polygon and the moments about it.
  double cu = 0.0, cv = 0.0;
  const int tris[2][3] = {{0, 1, 2}, {0, 2, 3}};
  for (int t_i = 0; t_i < n - 2; ++t_i) {
    const auto& tr = tris[t_i];
    const double a = 0.5 * g.twice_area[t_i];
    cu += a * (g.u[tr[0]] + g.u[tr[1]] + g.u[tr[2]]) / 3.0;
    cv += a * (g.v[tr[0]] + g.v[tr[1]] + g.v[tr[2]]) / 3.0;
  }
  cu /= g.area;
  cv /= g.area;
  g.centre = g.origin + cu * g.e1 + cv * g.e2;
  for (int t_i = 0; t_i < n - 2; ++t_i) {
    const auto& tr = tris[t_i];
    const double pu[3] = {g.u[tr[0]] - cu, g.u[tr[1]] - cu, g.u[tr[2]] - cu};
    const double pv[3] = {g.v[tr[0]] - cv, g.v[tr[1]] - cv, g.v[tr[2]] - cv};
    add_triangle_moments(pu, pv, 0.5 * g.twice_area[t_i], g);
  }
  return g;
}

RankineIntegrals rankine_exact(const PanelGeometry& g, const Eigen::Vector3d& x) {
  RankineIntegrals out;
  const int n = g.vertex_count;
  if (n == 0) return out;
  const Eigen::Vector3d d = x - g.origin;
  const double pu = d.dot(g.e1), pv = d.dot(g.e2), z = d.dot(g.normal);
  const double z2 = z * z;

  double du[4], dv[4], r[4];
  for (int k = 0; k < n; ++k) {
    du[k] = g.u[k] - pu;
    dv[k] = g.v[k] - pv;
    r[k] = std::sqrt(du[k] * du[k] + dv[k] * dv[k] + z2);
  }

  // Edge terms: S = Σ h_k Q_k - z D, ∂S/∂u = -Σ m_u Q_k, ∂S/∂v = -Σ m_v Q_k,
  // m_k = (ev, -eu) the outward normal of the anticlockwise polygon; and the
  // half solid angle of the triangle (foot of the perpendicular from x, V_k,
  // V_k+1) as the argument of E_k + i c_k (header, eq. 4).
  const bool off_plane = std::abs(z) > g.plane_tolerance;
  const double az = std::abs(z);
  double edge_sum = 0.0, gu = 0.0, gv = 0.0;
  double E[4], C[4];
  for (int k = 0; k < n; ++k) {
    const int k1 = k + 1 == n ? 0 : k + 1;
    const double eu = g.eu[k], ev = g.ev[k], len = g.length[k];
    const double h = du[k] * ev - dv[k] * eu;
    const double t1 = du[k] * eu + dv[k] * ev;
    const double t2 = du[k1] * eu + dv[k1] * ev;
    const double delta2 = h * h + z2;
    if (off_plane) {
      // van Oosterom & Strackee for the triangle (foot, V_k, V_k+1) with
      // R_foot = (0, 0, -z): tan(Ω_k/2) = -z c_k / (|z| E_k), c_k = h_k d_k,
      // E_k = r_k r_k+1 + R_k·R_k+1 + |z| (r_k + r_k+1) >= 0. The first two terms
      // cancel when x is close above the edge; then they are rewritten as
      // |R_k x R_k+1|^2 / (r_k r_k+1 - R_k·R_k+1), |R_k x R_k+1|^2 = z^2 d^2 + c^2.
      const double c = h * len;
      const double rr = r[k] * r[k1];
      const double dot = du[k] * du[k1] + dv[k] * dv[k1] + z2;
      const double e = dot >= 0.0 ? rr + dot : (z2 * len * len + c * c) / (rr - dot);
      E[k] = e + az * (r[k] + r[k1]);
      C[k] = c;
    }
    const double smd = sum_minus_length(r[k], t1, r[k1], t2, delta2);
    if (!(smd > 0.0)) continue;  // x on the edge: h = z = 0, h Q -> 0; the gradient's log singularity is left out
    const double q = std::log1p(2.0 * len / smd);  // log((r_k + r_k+1 + d) / (r_k + r_k+1 - d))
    edge_sum += h * q;
    gu -= ev * q;
    gv += eu * q;
  }

  // D = 2 sign(z) Σ_k arg(E_k + i c_k), each argument in [-π/2, π/2], the sum
  // in (-π, π). The sum is the argument of the product of the E_k + i c_k; one
  // atan2 of the product is unambiguous when its real part is positive (|sum| <
  // π/2); otherwise (x close to the panel, |D| > π) the two products of adjacent
  // edges, each of argument in (-π, π), are added.
  double dipole = 0.0;
  if (off_plane) {
    const double re01 = E[0] * E[1] - C[0] * C[1], im01 = E[0] * C[1] + C[0] * E[1];
    const double re23 = n == 4 ? E[2] * E[3] - C[2] * C[3] : E[2];
    const double im23 = n == 4 ? E[2] * C[3] + C[2] * E[3] : C[2];
    const double re = re01 * re23 - im01 * im23, im = re01 * im23 + im01 * re23;
    const double half = re > 0.0 ? std::atan2(im, re) : std::atan2(im01, re01) + std::atan2(im23, re23);
    dipole = z > 0.0 ? 2.0 * half : -2.0 * half;
  }

  out.source = edge_sum - z * dipole;
  out.source_gradient = gu * g.e1 + gv * g.e2 - dipole * g.normal;
  out.dipole = dipole;
  return out;
}

RankineIntegrals rankine_far(const PanelGeometry& g, const Eigen::Vector3d& x) {
  RankineIntegrals out;
  if (g.vertex_count == 0) return out;
  const Eigen::Vector3d d = x - g.centre;
  const double X = d.dot(g.e1), Y = d.dot(g.e2), Z = d.dot(g.normal);
  const double R2 = X * X + Y * Y + Z * Z;
  const double iR2 = 1.0 / R2;
  const double iR = std::sqrt(iR2);
  const double iR3 = iR * iR2, iR5 = iR3 * iR2, iR7 = iR5 * iR2, iR9 = iR7 * iR2;

  // Monopole.
  double s = g.area * iR;
  double gx = -g.area * X * iR3, gy = -g.area * Y * iR3, gz = -g.area * Z * iR3;

  // Quadrupole: (3 R·M·R - tr M R^2) / (2 R^5); M in-plane.
  const double mu = g.m_uu * X + g.m_uv * Y, mv = g.m_uv * X + g.m_vv * Y;  // M R
  const double q = mu * X + mv * Y;                                         // R·M·R
  const double tr = g.m_uu + g.m_vv;
  const double b2 = 3.0 * q - tr * R2;
  s += 0.5 * b2 * iR5;
  // ∇: (3 M R - tr R) / R^5 - 5 b2 R / (2 R^7)
  const double c2 = 2.5 * b2 * iR7;
  gx += (3.0 * mu - tr * X) * iR5 - c2 * X;
  gy += (3.0 * mv - tr * Y) * iR5 - c2 * Y;
  gz += -tr * Z * iR5 - c2 * Z;

  // Octupole: (5 T(R,R,R) - 3 R^2 t·R) / (2 R^7), t_k = T_iik.
  const double tu = g.t_uuu * X * X + 2.0 * g.t_uuv * X * Y + g.t_uvv * Y * Y;  // T(R,R,.)_u
  const double tv = g.t_uuv * X * X + 2.0 * g.t_uvv * X * Y + g.t_vvv * Y * Y;  // T(R,R,.)_v
  const double c = tu * X + tv * Y;                                             // T(R,R,R)
  const double wu = g.t_uuu + g.t_uvv, wv = g.t_uuv + g.t_vvv;                  // t
  const double w = wu * X + wv * Y;                                             // t·R
  const double b3 = 5.0 * c - 3.0 * R2 * w;
  s += 0.5 * b3 * iR7;
  // ∇: (15 T(R,R,.) - 6 w R - 3 R^2 t) / (2 R^7) - 7 b3 R / (2 R^9)
  const double c3 = 3.5 * b3 * iR9;
  gx += 0.5 * (15.0 * tu - 6.0 * w * X - 3.0 * R2 * wu) * iR7 - c3 * X;
  gy += 0.5 * (15.0 * tv - 6.0 * w * Y - 3.0 * R2 * wv) * iR7 - c3 * Y;
  gz += 0.5 * (-6.0 * w * Z) * iR7 - c3 * Z;

  // Fourth order: (35 Q4 - 30 R^2 Q22 + 3 R^4 m4) / (8 R^9), Q4 = ∫(η·R)^4,
  // Q22 = ∫(η·R)^2 |η|^2, m4 = ∫|η|^4 (|η|^4 P4(cos γ) = (35 c^4 - 30 c^2 + 3)|η|^4 / 8).
  const double X2 = X * X, Y2 = Y * Y, XY = X * Y;
  const double q4 =
      g.f_40 * X2 * X2 + 4.0 * g.f_31 * X2 * XY + 6.0 * g.f_22 * X2 * Y2 + 4.0 * g.f_13 * XY * Y2 + g.f_04 * Y2 * Y2;
  const double q4u = 4.0 * (g.f_40 * X2 * X + 3.0 * g.f_31 * X2 * Y + 3.0 * g.f_22 * X * Y2 + g.f_13 * Y2 * Y);
  const double q4v = 4.0 * (g.f_31 * X2 * X + 3.0 * g.f_22 * X2 * Y + 3.0 * g.f_13 * X * Y2 + g.f_04 * Y2 * Y);
  const double g20 = g.f_40 + g.f_22, g11 = g.f_31 + g.f_13, g02 = g.f_22 + g.f_04;
  const double q22 = g20 * X2 + 2.0 * g11 * XY + g02 * Y2;
  const double q22u = 2.0 * (g20 * X + g11 * Y), q22v = 2.0 * (g11 * X + g02 * Y);
  const double m4 = g.f_40 + 2.0 * g.f_22 + g.f_04;
  const double b4 = 35.0 * q4 - 30.0 * R2 * q22 + 3.0 * R2 * R2 * m4;
  const double iR11 = iR9 * iR2;
  s += 0.125 * b4 * iR9;
  // ∇: ∇b4 / (8 R^9) - 9 b4 R / (8 R^11), ∇b4 = 35 ∇Q4 - 30 (2 Q22 R + R^2 ∇Q22) + 12 R^2 m4 R.
  const double c4 = 1.125 * b4 * iR11;
  const double k4 = -60.0 * q22 + 12.0 * R2 * m4;  // coefficient of R in ∇b4
  gx += 0.125 * (35.0 * q4u - 30.0 * R2 * q22u + k4 * X) * iR9 - c4 * X;
  gy += 0.125 * (35.0 * q4v - 30.0 * R2 * q22v + k4 * Y) * iR9 - c4 * Y;
  gz += 0.125 * (k4 * Z) * iR9 - c4 * Z;

  out.source = s;
  out.source_gradient = gx * g.e1 + gy * g.e2 + gz * g.normal;
  out.dipole = -gz;
  return out;
}

RankineIntegrals rankine(const PanelGeometry& g, const Eigen::Vector3d& x, double far_ratio) {
  const double lim = far_ratio * g.diameter;
  if ((x - g.centre).squaredNorm() < lim * lim) return rankine_exact(g, x);
  return rankine_far(g, x);
}

RankineIntegrals rankine_exact(const Panel& panel, const Eigen::Vector3d& x) {
  return rankine_exact(make_panel_geometry(panel), x);
}

RankineIntegrals rankine_far(const Panel& panel, const Eigen::Vector3d& x) {
  return rankine_far(make_panel_geometry(panel), x);
}

RankineIntegrals rankine(const Panel& panel, const Eigen::Vector3d& x, double far_ratio) {
  return rankine(make_panel_geometry(panel), x, far_ratio);
}

Panel mirrored_in_free_surface(const Panel& panel) {
  const int n = panel.vertex_count == 3 ? 3 : 4;
  std::array<Vec3, 4> v;
  for (int i = 0; i < n; ++i) {
    v[i] = panel.vertices[n - 1 - i];
    v[i].z() = -v[i].z();
  }
  if (n == 3) v[3] = v[2];
  return make_panel(v, n, panel.source_line);
}

}  // namespace hydra::bem

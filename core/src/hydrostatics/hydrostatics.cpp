#include "hydra/hydrostatics/hydrostatics.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace hydra {

namespace {

// Integrals over the wetted surface S_b of the quadratic moments that
// hydrostatics needs. Each panel is split into triangles (0,1,2), (0,2,3)
// with their own area vectors, so the sums are exact for the triangulated
// surface.
struct SurfaceMoments {
  Vec3 x_n = Vec3::Zero();        // ∫ x n_x, ∫ y n_y, ∫ z n_z          (volume estimates)
  Vec3 half_sq_n = Vec3::Zero();  // ∫ x²/2 n_x, ∫ y²/2 n_y, ∫ z²/2 n_z  (V times centre of buoyancy)
  double nz = 0.0;                // ∫ n_z                 (= -A_wp)
  double x_nz = 0.0, y_nz = 0.0;  // ∫ x n_z, ∫ y n_z      (= -first moments of the waterplane)
  double xx_nz = 0.0, yy_nz = 0.0, xy_nz = 0.0;  // second moments (negated)
};

// Adds ∫_T f n dA for a triangle T; the edge-midpoint rule is exact for the
// quadratic integrands (Strang & Fix 1973, Table 4.1).
void add_triangle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& r, SurfaceMoments& m) {
  const Vec3 area_vector = 0.5 * (b - a).cross(c - a);  // n dA
  const std::array<Vec3, 3> q = {0.5 * (a + b), 0.5 * (b + c), 0.5 * (c + a)};
  for (const Vec3& p : q) {
    const Vec3 w = area_vector / 3.0;
    const Vec3 d = p - r;  // waterplane moments about the reference point
    m.x_n += p.cwiseProduct(w);
    m.half_sq_n += 0.5 * p.cwiseProduct(p).cwiseProduct(w);
    m.nz += w.z();
    m.x_nz += d.x() * w.z();
    m.y_nz += d.y() * w.z();
    m.xx_nz += d.x() * d.x() * w.z();
    m.yy_nz += d.y() * d.y() * w.z();
    m.xy_nz += d.x() * d.y() * w.z();
  }
}

SurfaceMoments surface_moments(const Mesh& mesh, const Vec3& r) {
  SurfaceMoments m;
  for (const auto& p : mesh.panels()) {
    const auto& v = p.vertices;
    add_triangle(v[0], v[1], v[2], r, m);
    if (p.vertex_count == 4) add_triangle(v[0], v[2], v[3], r, m);
  }
  return m;
}

Mat3 skew(const Vec3& d) {
  Mat3 s;
  s << 0, -d.z(), d.y(), d.z(), 0, -d.x(), -d.y(), d.x(), 0;
  return s;
}

}  // namespace

double Hydrostatics::volume_spread() const {
  const double hi = volume_estimates.maxCoeff(), lo = volume_estimates.minCoeff();
  return volume != 0.0 ? (hi - lo) / std::abs(volume) : 0.0;
}

Mat6 rigid_body_mass_matrix(const MassProperties& mass, const Vec3& reference_point) {
  const Vec3 d = mass.cog - reference_point;
  const Mat3 s = skew(d);
  Mat6 m = Mat6::Zero();
  m.topLeftCorner<3, 3>() = mass.mass * Mat3::Identity();
  m.topRightCorner<3, 3>() = -mass.mass * s;
  m.bottomLeftCorner<3, 3>() = mass.mass * s;
  // Parallel-axis theorem: I_r = I_G + m (|d|² 1 - d dᵀ).
  m.bottomRightCorner<3, 3>() = mass.inertia + mass.mass * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());
  return m;
}

Hydrostatics compute_hydrostatics(const Mesh& mesh, const MassProperties& mass, double rho, double g,
                                  const Vec3& reference_point) {
  const SurfaceMoments m = surface_moments(mesh, reference_point);
  Hydrostatics h;
  h.reference_point = reference_point;
  h.mass = mass.mass;
  h.volume_estimates = m.x_n;
  h.volume = m.x_n.mean();
  h.cob = h.volume != 0.0 ? Vec3(m.half_sq_n / h.volume) : Vec3::Zero();
  h.waterplane_area = -m.nz;
  // Waterplane integrals from the divergence theorem on the closed body.
  const double Sx = -m.x_nz, Sy = -m.y_nz, Ixx = -m.yy_nz, Iyy = -m.xx_nz, Ixy = -m.xy_nz;
  h.waterplane_centroid = h.waterplane_area > 0.0 ? Vec3(reference_point.x() + Sx / h.waterplane_area,
                                                         reference_point.y() + Sy / h.waterplane_area, 0.0)
                                                  : Vec3::Zero();
  const Vec3 b = h.cob - reference_point;
  const Vec3 G = mass.cog - reference_point;
  const double rg = rho * g, V = h.volume, mg = mass.mass * g;
  Mat6& C = h.restoring;
  C(2, 2) = rg * h.waterplane_area;
  C(2, 3) = C(3, 2) = rg * Sy;
  C(2, 4) = C(4, 2) = -rg * Sx;
  C(3, 3) = rg * Ixx + rg * V * b.z() - mg * G.z();
  C(3, 4) = C(4, 3) = -rg * Ixy;
  C(3, 5) = -rg * V * b.x() + mg * G.x();
  C(4, 4) = rg * Iyy + rg * V * b.z() - mg * G.z();
  C(4, 5) = -rg * V * b.y() + mg * G.y();
  h.mass_matrix = rigid_body_mass_matrix(mass, reference_point);
  return h;
}

}  // namespace hydra

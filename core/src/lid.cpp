#include "hydra/bem/lid.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "hydra/error.hpp"

namespace hydra {

namespace {

using Quad = std::array<Vec3, 4>;

[[noreturn]] void refuse(const Mesh& hull, const std::string& body, const std::string& why) {
  throw InputError(SourceLocation{hull.source()},
                   fmt::format("body '{}': no automatic lid: {}; give one with lid: {{file: ..., format: ...}}",
                               body, why));
}

// The waterline segments chained into one closed polygon, anticlockwise seen from above.
std::vector<Vec3> waterline_polygon(const Mesh& hull, const std::string& body) {
  const double tol = 1e-6 * hull.characteristic_length();
  std::vector<WaterlineSegment> segments = hull.waterline(tol);
  if (segments.size() < 3) refuse(hull, body, "the mesh has no waterline (a submerged body has no irregular frequencies)");
  std::vector<Vec3> polygon{segments[0].start};
  Vec3 end = segments[0].end;
  std::vector<bool> used(segments.size(), false);
  used[0] = true;
  for (std::size_t n = 1; n < segments.size(); ++n) {
    std::size_t next = segments.size();
    for (std::size_t s = 0; s < segments.size() && next == segments.size(); ++s)
      if (!used[s] && (segments[s].start - end).norm() < tol) next = s;
    if (next == segments.size()) break;
    used[next] = true;
    polygon.push_back(segments[next].start);
    end = segments[next].end;
  }
  if ((end - polygon.front()).norm() >= tol)
    refuse(hull, body, "the waterline is not one closed loop (a gap, or an open mesh)");
  if (std::count(used.begin(), used.end(), false) > 0)
    refuse(hull, body, "the waterline has several loops (several hulls, or a moonpool)");
  double area = 0.0;  // shoelace: positive when anticlockwise seen from above
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const Vec3& a = polygon[k];
    const Vec3& b = polygon[(k + 1) % polygon.size()];
    area += a.x() * b.y() - b.x() * a.y();
  }
  if (area < 0.0) std::reverse(polygon.begin(), polygon.end());
  for (auto& p : polygon) p.z() = 0.0;
  return polygon;
}

double cross_z(const Vec3& a, const Vec3& b, const Vec3& c) {
  return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
}

// Angular stride (a power of 2) of ring t in (0, 1]: the chord between
// stride-separated points about the hull's waterline spacing (t s <= 1.5),
// and at least 4 sectors left.
int stride_at(double t, int vertices) {
  int s = 1;
  while (t * 2 * s <= 1.5 && vertices / (2 * s) >= 4) s *= 2;
  return s;
}

}  // namespace

Mesh make_lid(const Mesh& hull, const std::string& body) {
  const std::vector<Vec3> polygon = waterline_polygon(hull, body);
  const int m = static_cast<int>(polygon.size());
  Vec3 c = Vec3::Zero();
  double perimeter = 0.0, radius = 0.0;
  for (int k = 0; k < m; ++k) c += polygon[k] / m;
  for (int k = 0; k < m; ++k) {
    perimeter += (polygon[(k + 1) % m] - polygon[k]).norm();
    radius += (polygon[k] - c).norm() / m;
    if (cross_z(c, polygon[k], polygon[(k + 1) % m]) <= 0.0)
      refuse(hull, body, "the waterplane is not star-shaped about the waterline's centroid");
  }
  const int rings = std::max(1, static_cast<int>(std::lround(radius / (perimeter / m))));
  auto point = [&](int ring, int k) -> Vec3 {  // ring 0 the centroid, `rings` the waterline itself
    if (ring == rings) return polygon[k % m];
    return c + (double(ring) / rings) * (polygon[k % m] - c);
  };
  std::vector<Quad> quads;
  auto add = [&](const Vec3& a, const Vec3& b, const Vec3& d, const Vec3& e) {
    if (cross_z(a, b, d) <= 0.0 || (e != d && cross_z(a, d, e) <= 0.0))
      refuse(hull, body, "a lid panel would fold (the waterplane is too far from convex)");
    quads.push_back({a, b, d, e});
  };
  for (int j = rings; j >= 1; --j) {
    const int outer = stride_at(double(j) / rings, m);
    const int inner = j == 1 ? 0 : stride_at(double(j - 1) / rings, m);
    for (int k = 0; k < m; k += std::max(inner, outer)) {
      const int next = std::min(k + std::max(inner, outer), m);
      if (inner == 0) {  // the innermost ring: a fan of triangles about the centroid
        for (int a = k; a < next; a += outer) {
          const int b = std::min(a + outer, m);
          add(c, point(j, a), point(j, b), point(j, b));
        }
      } else if (inner == outer) {
        add(point(j - 1, k), point(j, k), point(j, next), point(j - 1, next));
      } else {  // inner = 2 outer: three triangles join the halved count (always planar, here all on z = 0)
        const int mid = k + outer;
        if (mid >= next) {
          add(point(j - 1, k), point(j, k), point(j, next), point(j - 1, next));
          continue;
        }
        add(point(j - 1, k), point(j, k), point(j, mid), point(j, mid));
        add(point(j - 1, k), point(j, mid), point(j - 1, next), point(j - 1, next));
        add(point(j - 1, next), point(j, mid), point(j, next), point(j, next));
      }
    }
  }
  Mesh lid = Mesh::from_quads(quads);
  lid.set_source("automatic lid of body '" + body + "'");
  return lid;
}

void check_lid(const Mesh& lid, const Mesh& hull, const std::string& body) {
  const double tol = 1e-6 * hull.characteristic_length();
  Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
  for (const auto& p : hull.panels())
    for (int v = 0; v < p.vertex_count; ++v) lo = lo.cwiseMin(p.vertices[v]), hi = hi.cwiseMax(p.vertices[v]);
  if (lid.size() == 0) throw InputError(SourceLocation{lid.source()}, "body '" + body + "': the lid mesh has no panels");
  for (const auto& p : lid.panels())
    for (int v = 0; v < p.vertex_count; ++v) {
      const Vec3& x = p.vertices[v];
      if (std::abs(x.z()) > tol)
        throw InputError(SourceLocation{lid.source(), p.source_line},
                         fmt::format("body '{}': lid vertex at z = {:.6g}: a lid lies on the free surface z = 0", body, x.z()));
      if (x.x() < lo.x() - tol || x.x() > hi.x() + tol || x.y() < lo.y() - tol || x.y() > hi.y() + tol)
        throw InputError(SourceLocation{lid.source(), p.source_line},
                         fmt::format("body '{}': lid vertex ({:.6g}, {:.6g}) outside the hull's waterplane", body, x.x(), x.y()));
    }
}

}  // namespace hydra

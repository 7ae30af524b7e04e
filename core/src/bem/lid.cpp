#include "bem/lid.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "hydra/error.hpp"

namespace hydra {

namespace {

using Quad = std::array<Vec3, 4>;

[[noreturn]] void refuse(const Mesh& hull, const std::string& body, const std::string& why) {
  throw InputError(
      SourceLocation{hull.source()},
      fmt::format("body '{}': no automatic lid: {}; give one with lid: {{file: ..., format: ...}}", body, why));
}

// The waterline segments chained into one closed polygon, anticlockwise seen from above.
std::vector<Vec3> waterline_polygon(const Mesh& hull, const std::string& body) {
  const double tol = 1e-6 * hull.characteristic_length();
  std::vector<WaterlineSegment> segments = hull.waterline(tol);
  if (segments.size() < 3)
    refuse(hull, body, "the mesh has no waterline (a submerged body has no irregular frequencies)");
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
// stride-separated points, t s times the waterline spacing, about the lid's
// panel size, `coarsening` times that spacing (t s <= 1.5 coarsening), and at
// least 4 sectors left.
int stride_at(double t, int vertices, double coarsening) {
  int s = 1;
  while (t * 2 * s <= 1.5 * coarsening && vertices / (2 * s) >= 4) s *= 2;
  return s;
}

// The lid's panel size: the hull's mean one (sqrt of its mean panel area),
// as Capytaine's generate_lid takes, and not below the waterline spacing. A
// hull graded toward its waterline (the KCS's: 1.8 times as many lid panels
// as hull panels from that spacing) does not make the lid fine too: the lid
// only has to resolve the interior modes it suppresses, whose lengths are
// the waterplane's, not the waterline's panels.
double lid_panel_size(const Mesh& hull, double waterline_spacing) {
  double area = 0.0;
  for (const auto& p : hull.panels()) area += p.area;
  return std::max(waterline_spacing, std::sqrt(area / static_cast<double>(hull.size())));
}

// The planes x = 0, y = 0 about which the polygon is mirror-symmetric
// (every vertex's image a vertex, within tol).
Symmetry polygon_symmetry(const std::vector<Vec3>& polygon, double tol) {
  auto symmetric = [&](int reflection) {
    for (const auto& p : polygon) {
      const Vec3 image = reflect(p, reflection);
      if (std::none_of(polygon.begin(), polygon.end(), [&](const Vec3& q) { return (q - image).norm() < tol; }))
        return false;
    }
    return true;
  };
  return Symmetry{symmetric(kReflectX), symmetric(kReflectY)};
}

// The part of the polygon in the fundamental region of `planes` (x >= 0 for
// the plane x = 0, y >= 0 for y = 0), anticlockwise from where it enters the
// region to where it leaves it: each edge clipped to the region, crossings
// exactly on the planes. The region is a half-plane or a quadrant, the
// polygon star-shaped about a point on its boundary: the part is one arc.
std::vector<Vec3> fundamental_arc(std::vector<Vec3> polygon, const Symmetry& planes, double tol) {
  const int m = static_cast<int>(polygon.size());
  const std::vector<int> axes =
      planes.x_plane && planes.y_plane ? std::vector<int>{0, 1} : std::vector<int>{planes.x_plane ? 0 : 1};
  for (auto& p : polygon)
    for (int axis : axes)
      if (std::abs(p[axis]) <= tol) p[axis] = 0.0;
  std::vector<std::array<Vec3, 2>> piece(m);
  std::vector<bool> has(m, false);
  for (int k = 0; k < m; ++k) {
    const Vec3 &a = polygon[k], &b = polygon[(k + 1) % m];
    double t0 = 0.0, t1 = 1.0;
    for (int axis : axes) {
      if (a[axis] < 0.0 && b[axis] < 0.0)
        t1 = -1.0;
      else if (a[axis] < 0.0)
        t0 = std::max(t0, a[axis] / (a[axis] - b[axis]));
      else if (b[axis] < 0.0)
        t1 = std::min(t1, a[axis] / (a[axis] - b[axis]));
    }
    if (t1 - t0 <= 1e-12) continue;
    piece[k] = {a + t0 * (b - a), a + t1 * (b - a)};
    for (auto& p : piece[k])
      for (int axis : axes)
        if (std::abs(p[axis]) <= tol) p[axis] = 0.0;
    has[k] = true;
  }
  int first = 0;
  while (first < m && !(has[first] && !has[(first + m - 1) % m])) ++first;
  if (first == m) return {};  // no arc: not star-shaped about the planes' crossing
  std::vector<Vec3> arc{piece[first][0]};
  for (int k = first; has[k % m] && arc.size() <= static_cast<std::size_t>(m); ++k) arc.push_back(piece[k % m][1]);
  return arc;
}

// The y range [lo, hi] where the line X = x crosses the polygon; nullopt
// unless it crosses it at two points (or, at the polygon's ends, touches it
// at a point or along an edge, within tol).
std::optional<std::array<double, 2>> crossing(const std::vector<Vec3>& polygon, double x, double tol) {
  const auto m = polygon.size();
  std::vector<double> ys;
  for (std::size_t k = 0; k < m; ++k) {
    const Vec3 &a = polygon[k], &b = polygon[(k + 1) % m];
    if (std::abs(a.x() - x) <= tol) ys.push_back(a.y());
    if ((a.x() - x > tol && b.x() - x < -tol) || (a.x() - x < -tol && b.x() - x > tol))
      ys.push_back(a.y() + (x - a.x()) / (b.x() - a.x()) * (b.y() - a.y()));
  }
  if (ys.empty()) return std::nullopt;
  std::sort(ys.begin(), ys.end());
  const int distinct =
      1 + static_cast<int>(std::count_if(ys.begin() + 1, ys.end(), [&, prev = ys.front()](double y) mutable {
        const bool next = y - prev > tol;
        prev = y;
        return next;
      }));
  if (distinct > 2) return std::nullopt;
  return std::array<double, 2>{ys.front(), ys.back()};
}

// The lid of a slender waterplane (a ship's, length at least twice the
// beam): columns of width about `size` along x, each cut into cells of about
// `size` across y, built on the fundamental part about the symmetry planes
// (x >= 0, y >= 0) and reflected. Column edges lie on the waterline, and the
// lid's edge is the chords between them (short of the waterline by size^2
// times its curvature / 8). The ring lid of make_lid is spaced along rays
// from the centroid, and a ray across the beam is length / beam times
// shorter than one to the bow: its panels there were that much narrower
// than needed (the KCS's: 4,524 lid panels for 2,558 on the hull). Empty if
// a line x = const crosses the waterline more than twice.
std::vector<Quad> column_lid(const std::vector<Vec3>& polygon, const Symmetry& planes, double size, double tol) {
  double x_lo = INFINITY, x_hi = -INFINITY;
  for (const auto& p : polygon) x_lo = std::min(x_lo, p.x()), x_hi = std::max(x_hi, p.x());
  if (planes.x_plane) x_lo = 0.0;
  const int columns = std::max(1, static_cast<int>(std::lround((x_hi - x_lo) / size)));
  std::vector<std::array<double, 3>> edges;  // x, y_lo, y_hi of each column edge
  for (int i = 0; i <= columns; ++i) {
    const double x = i == columns ? x_hi : x_lo + (x_hi - x_lo) * i / columns;
    const auto y = crossing(polygon, x, tol);
    if (!y) return {};
    edges.push_back({x, planes.y_plane ? 0.0 : (*y)[0], (*y)[1]});
  }
  std::vector<Quad> quads;
  for (int i = 0; i < columns; ++i) {
    const auto &a = edges[static_cast<std::size_t>(i)], &b = edges[static_cast<std::size_t>(i) + 1];
    const int cells = std::max(1, static_cast<int>(std::lround(std::max(a[2] - a[1], b[2] - b[1]) / size)));
    auto at = [&](const std::array<double, 3>& e, int k) { return Vec3(e[0], e[1] + (e[2] - e[1]) * k / cells, 0.0); };
    for (int k = 0; k < cells; ++k) quads.push_back({at(a, k), at(b, k), at(b, k + 1), at(a, k + 1)});
  }
  return quads;
}

// The lid built on the fundamental part, reflected about the symmetry planes.
Mesh finish_lid(Mesh lid, const Symmetry& planes, int order, const std::string& body) {
  if (order > 1) {
    lid.set_stored_symmetry(planes);
    lid = lid.reflected();
  }
  lid.set_source("automatic lid of body '" + body + "'");
  return lid;
}

}  // namespace

// A waterline symmetric about x = 0 or y = 0 gets a lid built on the
// fundamental part (the rings' sectors from the arc fundamental_arc() gives,
// centred on the planes) and reflected: its panels are exact mirror images in
// pairs, as the solver's symmetry classes need (solver.hpp), whatever the
// angular count or where the waterline's vertices lie; the same lid whether or
// not the hull declares its symmetry.
Mesh make_lid(const Mesh& hull, const std::string& body) {
  const std::vector<Vec3> polygon = waterline_polygon(hull, body);
  const int m = static_cast<int>(polygon.size());
  const double tol = 1e-6 * hull.characteristic_length();
  const Symmetry planes = polygon_symmetry(polygon, tol);
  const int order = (planes.x_plane ? 2 : 1) * (planes.y_plane ? 2 : 1);
  Vec3 c = Vec3::Zero();
  double perimeter = 0.0, radius = 0.0;
  for (int k = 0; k < m; ++k) c += polygon[k] / m;
  if (planes.x_plane) c.x() = 0.0;  // round-off off the plane otherwise
  if (planes.y_plane) c.y() = 0.0;
  for (int k = 0; k < m; ++k) {
    perimeter += (polygon[(k + 1) % m] - polygon[k]).norm();
    radius += (polygon[k] - c).norm() / m;
    if (cross_z(c, polygon[k], polygon[(k + 1) % m]) <= 0.0)
      refuse(hull, body, "the waterplane is not star-shaped about the waterline's centroid");
  }
  const double spacing = perimeter / m, size = lid_panel_size(hull, spacing);
  Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
  for (const auto& p : polygon) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  if (hi.x() - lo.x() >= 2 * (hi.y() - lo.y())) {
    std::vector<Quad> quads = column_lid(polygon, planes, size, tol);
    if (!quads.empty()) return finish_lid(Mesh::from_quads(quads), planes, order, body);
  }
  const int rings = std::max(1, static_cast<int>(std::lround(radius / size)));
  // The sectors' outer points, pts[k] to pts[k + 1] (the closed polygon, or
  // the fundamental arc), and the sector count of the whole lid (strides).
  std::vector<Vec3> pts = order > 1 ? fundamental_arc(polygon, planes, tol) : polygon;
  if (order == 1) pts.push_back(polygon.front());
  if (pts.size() < 2) refuse(hull, body, "the waterplane is not star-shaped about its symmetry planes' crossing");
  const int sectors = static_cast<int>(pts.size()) - 1;
  const int full_sectors = order > 1 ? order * sectors : m;
  auto point = [&](int ring, int k) -> Vec3 {  // ring 0 the centroid, `rings` the waterline itself
    if (ring == rings) return pts[k];
    return c + (double(ring) / rings) * (pts[k] - c);
  };
  // Each ring's stride: 1 on the waterline itself (the lid's edge is the
  // hull's), then at most doubling from one ring to the next inward (the
  // transition below joins a stride to twice it).
  std::vector<int> stride(static_cast<std::size_t>(rings) + 1, 1);
  for (int j = rings - 1; j >= 1; --j)
    stride[static_cast<std::size_t>(j)] = std::min(stride_at(double(j) / rings, full_sectors, size / spacing),
                                                   2 * stride[static_cast<std::size_t>(j) + 1]);
  std::vector<Quad> quads;
  auto add = [&](const Vec3& a, const Vec3& b, const Vec3& d, const Vec3& e) {
    if (cross_z(a, b, d) <= 0.0 || (e != d && cross_z(a, d, e) <= 0.0))
      refuse(hull, body, "a lid panel would fold (the waterplane is too far from convex)");
    quads.push_back({a, b, d, e});
  };
  for (int j = rings; j >= 1; --j) {
    const int outer = stride[static_cast<std::size_t>(j)];
    const int inner = j == 1 ? 0 : stride[static_cast<std::size_t>(j - 1)];
    for (int k = 0; k < sectors; k += std::max(inner, outer)) {
      const int next = std::min(k + std::max(inner, outer), sectors);
      if (inner == 0) {  // the innermost ring: a fan of triangles about the centroid
        for (int a = k; a < next; a += outer) {
          const int b = std::min(a + outer, sectors);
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
  return finish_lid(Mesh::from_quads(quads), planes, order, body);
}

void check_lid(const Mesh& lid, const Mesh& hull, const std::string& body) {
  const double tol = 1e-6 * hull.characteristic_length();
  Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
  for (const auto& p : hull.panels())
    for (int v = 0; v < p.vertex_count; ++v) lo = lo.cwiseMin(p.vertices[v]), hi = hi.cwiseMax(p.vertices[v]);
  if (lid.size() == 0)
    throw InputError(SourceLocation{lid.source()}, "body '" + body + "': the lid mesh has no panels");
  for (const auto& p : lid.panels())
    for (int v = 0; v < p.vertex_count; ++v) {
      const Vec3& x = p.vertices[v];
      if (std::abs(x.z()) > tol)
        throw InputError(
            SourceLocation{lid.source(), p.source_line},
            fmt::format("body '{}': lid vertex at z = {:.6g}: a lid lies on the free surface z = 0", body, x.z()));
      if (x.x() < lo.x() - tol || x.x() > hi.x() + tol || x.y() < lo.y() - tol || x.y() > hi.y() + tol)
        throw InputError(
            SourceLocation{lid.source(), p.source_line},
            fmt::format("body '{}': lid vertex ({:.6g}, {:.6g}) outside the hull's waterplane", body, x.x(), x.y()));
    }
}

}  // namespace hydra

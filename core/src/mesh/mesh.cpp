#include "hydra/mesh/mesh.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <Eigen/Geometry>

namespace hydra {

namespace {

// Two vertices closer than this fraction of the panel size are one vertex
// (GDF stores a triangle as a quadrilateral with a repeated vertex).
constexpr double kSameVertex = 1e-12;

// Number of distinct vertices after removing a repeated one, reordering so
// the distinct ones come first. Returns 3 or 4 (2 or fewer: degenerate, kept as 4).
int collapse_repeated_vertex(std::array<Vec3, 4>& v) {
  double size = 0.0;
  for (int i = 0; i < 4; ++i) size = std::max(size, (v[i] - v[(i + 1) % 4]).norm());
  // Capped at 1e6 m (MeshCheckOptions::max_coordinate): a vertex given far
  // off by mistake (1e300) would otherwise make the panel's other vertices
  // "repeated", and drop one of them before check_mesh could name it.
  const double tol = kSameVertex * std::clamp(size, 1.0, 1e6);
  for (int i = 0; i < 4; ++i) {
    if ((v[i] - v[(i + 1) % 4]).norm() <= tol) {
      std::array<Vec3, 4> t;
      int n = 0;
      for (int k = 0; k < 4; ++k)
        if (k != (i + 1) % 4) t[n++] = v[k];
      t[3] = t[2];
      v = t;
      return 3;
    }
  }
  return 4;
}

}  // namespace

Panel make_panel(const std::array<Vec3, 4>& vertices, int vertex_count, int source_line) {
  Panel p;
  p.vertices = vertices;
  p.vertex_count = vertex_count;
  p.source_line = source_line;
  const auto& v = p.vertices;
  // Hess & Smith (1964): the normal of a quadrilateral is the cross product of
  // its diagonals, whose half-length is the area of the projected panel.
  Vec3 n = vertex_count == 3 ? Vec3((v[1] - v[0]).cross(v[2] - v[0])) : Vec3((v[2] - v[0]).cross(v[3] - v[1]));
  const double twice_area = n.norm();
  p.area = 0.5 * twice_area;
  p.normal = twice_area > 0.0 ? Vec3(n / twice_area) : Vec3::Zero();
  // Centroid: area-weighted centroids of the triangles (0,1,2) and (0,2,3).
  const double a1 = 0.5 * (v[1] - v[0]).cross(v[2] - v[0]).norm();
  const double a2 = vertex_count == 4 ? 0.5 * (v[2] - v[0]).cross(v[3] - v[0]).norm() : 0.0;
  const Vec3 c1 = (v[0] + v[1] + v[2]) / 3.0;
  const Vec3 c2 = (v[0] + v[2] + v[3]) / 3.0;
  if (a1 + a2 > 0.0) {
    p.centroid = (a1 * c1 + a2 * c2) / (a1 + a2);
  } else {
    p.centroid = Vec3::Zero();
    for (int i = 0; i < vertex_count; ++i) p.centroid += v[i] / vertex_count;
  }
  Vec3 mean = Vec3::Zero();
  for (int i = 0; i < vertex_count; ++i) mean += v[i] / vertex_count;
  for (int i = 0; i < vertex_count; ++i)
    p.non_planarity = std::max(p.non_planarity, std::abs((v[i] - mean).dot(p.normal)));
  return p;
}

Mesh Mesh::from_quads(const std::vector<std::array<Vec3, 4>>& quads, const std::vector<int>& source_lines) {
  Mesh mesh;
  mesh.panels_.reserve(quads.size());
  for (std::size_t i = 0; i < quads.size(); ++i) {
    std::array<Vec3, 4> v = quads[i];
    const int count = collapse_repeated_vertex(v);
    const int line = i < source_lines.size() ? source_lines[i] : 0;
    mesh.panels_.push_back(make_panel(v, count, line));
  }
  return mesh;
}

namespace {

// Mirror image of a panel in the plane x = 0 (axis 0) or y = 0 (axis 1); the
// vertex order is reversed so that the normal still points into the fluid.
// Vertex 0 stays first (0, n-1, ..., 1): the centroid's split into triangles
// (0,1,2) + (0,2,3) then uses the mirrored diagonal, so that centroid, normal
// and area of the image are the exact mirrors even of a non-planar quad, as
// the symmetric solver assumes (its images are the fundamental panel seen
// from reflected field points).
Panel mirrored(const Panel& p, int axis) {
  std::array<Vec3, 4> v;
  const int n = p.vertex_count;
  for (int i = 0; i < n; ++i) {
    v[i] = p.vertices[(n - i) % n];
    v[i][axis] = -v[i][axis];
  }
  if (n == 3) v[3] = v[2];
  Panel image = make_panel(v, n, p.source_line);
  // The same values up to round-off; taken exactly so that the full mesh is
  // symmetric to the last bit, and so is its full-mesh solution.
  image.centroid = p.centroid;
  image.centroid[axis] = -image.centroid[axis];
  image.normal = p.normal;
  image.normal[axis] = -image.normal[axis];
  image.area = p.area;
  return image;
}

}  // namespace

Mesh Mesh::reflected() const {
  Mesh full = *this;
  auto reflect = [&full](int axis) {
    const std::size_t n = full.panels_.size();
    for (std::size_t i = 0; i < n; ++i) full.panels_.push_back(mirrored(full.panels_[i], axis));
  };
  if (stored_symmetry_.x_plane) reflect(0);
  if (stored_symmetry_.y_plane) reflect(1);
  full.symmetry_.x_plane = symmetry_.x_plane || stored_symmetry_.x_plane;
  full.symmetry_.y_plane = symmetry_.y_plane || stored_symmetry_.y_plane;
  full.stored_symmetry_ = Symmetry{};
  return full;
}

Mesh Mesh::scaled(double factor) const {
  Mesh out = *this;
  for (auto& p : out.panels_) {
    auto v = p.vertices;
    for (auto& x : v) x *= factor;
    p = make_panel(v, p.vertex_count, p.source_line);
  }
  return out;
}

Mesh Mesh::translated(const Vec3& offset) const {
  Mesh out = *this;
  for (auto& p : out.panels_) {
    auto v = p.vertices;
    for (auto& x : v) x += offset;
    p = make_panel(v, p.vertex_count, p.source_line);
  }
  return out;
}

std::vector<WaterlineSegment> Mesh::waterline(double tolerance) const {
  std::vector<WaterlineSegment> segments;
  for (std::size_t i = 0; i < panels_.size(); ++i) {
    const Panel& p = panels_[i];
    for (int k = 0; k < p.vertex_count; ++k) {
      const Vec3& a = p.vertices[k];
      const Vec3& b = p.vertices[(k + 1) % p.vertex_count];
      if (std::abs(a.z()) > tolerance || std::abs(b.z()) > tolerance) continue;
      const Vec3 t = b - a;
      if (t.norm() <= tolerance) continue;
      // Horizontal normal perpendicular to the edge, on the fluid side of the panel.
      Vec3 n(t.y(), -t.x(), 0.0);
      n.normalize();
      if (n.dot(p.normal) < 0.0) n = -n;
      WaterlineSegment s;
      s.start = Vec3(a.x(), a.y(), 0.0);
      s.end = Vec3(b.x(), b.y(), 0.0);
      s.panel = static_cast<int>(i);
      s.normal = n;
      segments.push_back(s);
    }
  }
  return segments;
}

namespace {

std::string panel_name(const Panel& p, std::size_t index) {
  return p.source_line > 0 ? fmt::format("panel {} (line {})", index + 1, p.source_line)
                           : fmt::format("panel {}", index + 1);
}

std::string plane_names(int reflection) {
  if (reflection == (kReflectX | kReflectY)) return "x = 0 and y = 0";
  return reflection == kReflectX ? "x = 0" : "y = 0";
}

// Side of a plane (axis 0: x = 0, 1: y = 0) a panel is on: +1, -1, or 0 for
// one lying across it with its normal in it (a candidate to be its own image);
// a panel across the plane but leaning out of it is on its normal's side.
int side(const Panel& p, int axis, double tolerance) {
  const double c = p.centroid[axis];
  if (std::abs(c) > tolerance) return c > 0.0 ? 1 : -1;
  if (std::abs(p.normal[axis]) <= 1e-6) return 0;
  return p.normal[axis] > 0.0 ? 1 : -1;
}

// Whether q is the mirror image of p under `reflection`.
bool is_mirror(const Panel& p, const Panel& q, int reflection, double tolerance) {
  if ((q.centroid - reflect(p.centroid, reflection)).norm() > tolerance) return false;
  if ((q.normal - reflect(p.normal, reflection)).norm() > 1e-6) return false;
  if (std::abs(q.area - p.area) > 1e-6 * p.area || q.vertex_count != p.vertex_count) return false;
  for (int k = 0; k < p.vertex_count; ++k) {
    const Vec3 v = reflect(p.vertices[k], reflection);
    bool found = false;
    for (int l = 0; l < q.vertex_count && !found; ++l) found = (q.vertices[l] - v).norm() <= tolerance;
    if (!found) return false;
  }
  return true;
}

}  // namespace

std::string match_symmetry_images(const Mesh& mesh, const Symmetry& planes, double tolerance, SymmetryImages& out) {
  const int mask = reflection_mask(planes);
  const auto& panels = mesh.panels();
  out = SymmetryImages{};
  out.planes = planes;
  std::vector<bool> taken(panels.size(), false);
  for (std::size_t i = 0; i < panels.size(); ++i) {
    bool fundamental = true;
    for (int axis = 0; axis < 2; ++axis)
      if (mask & (1 << axis)) fundamental = fundamental && side(panels[i], axis, tolerance) >= 0;
    if (!fundamental) continue;
    out.images[0].push_back(static_cast<int>(i));
    taken[i] = true;
  }
  // Panels sorted by centroid x, to look for an image among those within tolerance in x.
  std::vector<int> by_x(panels.size());
  for (std::size_t i = 0; i < panels.size(); ++i) by_x[i] = static_cast<int>(i);
  std::sort(by_x.begin(), by_x.end(), [&](int a, int b) { return panels[a].centroid.x() < panels[b].centroid.x(); });
  for (int g = 1; g < 4; ++g) {
    if ((g & ~mask) != 0) continue;
    for (std::size_t o = 0; o < out.images[0].size(); ++o) {
      const Panel& p = panels[static_cast<std::size_t>(out.images[0][o])];
      int found = -1;
      // Its own orbit first: a panel across a plane is its own image there.
      for (int h = 0; h < g && found < 0; ++h)
        if ((h & ~mask) == 0 && is_mirror(p, panels[out.images[h][o]], g, tolerance)) found = out.images[h][o];
      const double x = reflect(p.centroid, g).x();
      auto k = std::lower_bound(by_x.begin(), by_x.end(), x - tolerance,
                                [&](int a, double v) { return panels[a].centroid.x() < v; });
      for (; found < 0 && k != by_x.end() && panels[*k].centroid.x() <= x + tolerance; ++k)
        if (!taken[*k] && is_mirror(p, panels[*k], g, tolerance)) found = *k;
      if (found < 0)
        return fmt::format(
            "{} has no mirror image in {} (centroid and vertices within {:.3g} m, same normal "
            "and area)",
            panel_name(p, static_cast<std::size_t>(out.images[0][o])), plane_names(g), tolerance);
      taken[static_cast<std::size_t>(found)] = true;
      out.images[g].push_back(found);
    }
  }
  for (std::size_t i = 0; i < panels.size(); ++i)
    if (!taken[i])
      return fmt::format(
          "{} is not the mirror image of a panel on the other side (the mesh is not symmetric "
          "about {})",
          panel_name(panels[i], i), plane_names(mask));
  return "";
}

double Mesh::characteristic_length() const {
  if (panels_.empty()) return 0.0;
  Vec3 lo = panels_[0].vertices[0], hi = lo;
  for (const auto& p : panels_)
    for (int k = 0; k < p.vertex_count; ++k) {
      lo = lo.cwiseMin(p.vertices[k]);
      hi = hi.cwiseMax(p.vertices[k]);
    }
  return (hi - lo).norm();
}

}  // namespace hydra

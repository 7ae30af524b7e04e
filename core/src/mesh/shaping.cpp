#include "mesh/shaping.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <tuple>
#include <vector>

#include <fmt/format.h>

#include "hydra/util/log.hpp"
#include "mesh/repair.hpp"
#include "mesh/surface_topology.hpp"

namespace hydra {

namespace {

constexpr double kSurfaceTolerance = 1e-6;  // of the size: the mesh checks' z = 0 (checks.hpp)
constexpr double kSnap = 1e-3;              // of the median edge: vertices put on a cut plane

// A mesh of `quads` carrying `like`'s symmetry, length scale and source.
Mesh rebuilt(const Mesh& like, const std::vector<std::array<Vec3, 4>>& quads, const std::vector<int>& lines) {
  Mesh m = Mesh::from_quads(quads, lines);
  m.set_stored_symmetry(like.stored_symmetry());
  m.set_symmetry(like.symmetry());
  m.set_length_scale(like.length_scale());
  m.set_source(like.source());
  return m;
}

// A panel's vertices as from_quads takes them (a triangle's last repeated).
std::array<Vec3, 4> quad_of(const std::array<Vec3, 4>& v, int count) {
  return {v[0], v[1], v[2], count == 4 ? v[3] : v[2]};
}

// `mesh` with every vertex mapped by `f`; `reverse`: each panel's vertex
// order reversed (a reflection turns the normals inside out otherwise).
template <class F>
Mesh mapped(const Mesh& mesh, F f, bool reverse) {
  std::vector<std::array<Vec3, 4>> quads;
  std::vector<int> lines;
  quads.reserve(mesh.size());
  lines.reserve(mesh.size());
  for (const Panel& p : mesh.panels()) {
    std::array<Vec3, 4> v = p.vertices;
    for (int k = 0; k < p.vertex_count; ++k) v[k] = f(p.vertices[k]);
    if (reverse) std::reverse(v.begin() + 1, v.begin() + p.vertex_count);
    quads.push_back(quad_of(v, p.vertex_count));
    lines.push_back(p.source_line);
  }
  return rebuilt(mesh, quads, lines);
}

// cos and sin of `degrees`, exact at multiples of 90 degrees (a CAD hull
// turned by 180 degrees keeps its keel at exactly z = 0).
std::pair<double, double> cos_sin(double degrees) {
  const double turns = degrees / 90.0;
  if (turns == std::round(turns)) {
    switch (((static_cast<long long>(std::round(turns)) % 4) + 4) % 4) {
      case 0:
        return {1.0, 0.0};
      case 1:
        return {0.0, 1.0};
      case 2:
        return {-1.0, 0.0};
      default:
        return {0.0, -1.0};
    }
  }
  const double a = degrees * std::acos(-1.0) / 180.0;
  return {std::cos(a), std::sin(a)};
}

double median_edge(const Mesh& mesh) {
  std::vector<double> lengths;
  for (const Panel& p : mesh.panels())
    for (int k = 0; k < p.vertex_count; ++k)
      lengths.push_back((p.vertices[k] - p.vertices[(k + 1) % p.vertex_count]).norm());
  if (lengths.empty()) return 0.0;
  std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
  return lengths[lengths.size() / 2];
}

bool lexicographically_less(const Vec3& a, const Vec3& b) {
  return std::tie(a.x(), a.y(), a.z()) < std::tie(b.x(), b.y(), b.z());
}

// The half space `sign` * x[axis] <= 0 of a mesh, cut exactly on the plane
// x[axis] = 0 (clip_at_waterline: z, +1; cut_at_plane_y0: y, -1).
Mesh keep_half_space(const Mesh& mesh, int axis, double sign, ClipReport& report) {
  const double snap = kSnap * median_edge(mesh);
  const auto side = [&](const Vec3& v) { return sign * v[axis]; };
  // Vertices near the plane are put on it: the same coordinates give the
  // same result in every panel, so the surface stays watertight.
  const auto snapped = [&](Vec3 v) {
    if (std::abs(v[axis]) <= snap) v[axis] = 0.0;
    return v;
  };
  // Where edge a-b crosses the plane, from its lower end (same bits for both panels).
  const auto crossing = [&](Vec3 a, Vec3 b) {
    if (lexicographically_less(b, a)) std::swap(a, b);
    const double s = side(a) / (side(a) - side(b));
    Vec3 x = a + s * (b - a);
    x[axis] = 0.0;
    return x;
  };
  std::vector<std::array<Vec3, 4>> quads;
  std::vector<int> lines;
  for (const Panel& p : mesh.panels()) {
    const int n = p.vertex_count;
    std::array<Vec3, 4> v;
    int below = 0, over = 0;
    for (int k = 0; k < n; ++k) {
      v[k] = snapped(p.vertices[k]);
      below += side(v[k]) < 0.0;
      over += side(v[k]) > 0.0;
    }
    if (below == 0) {
      (over == 0 ? report.deck : report.above)++;
      continue;
    }
    if (over == 0) {
      ++report.kept;
      quads.push_back(quad_of(v, n));
      lines.push_back(p.source_line);
      continue;
    }
    std::vector<Vec3> polygon;  // the part below, in the panel's order: up to n + 1 vertices
    for (int k = 0; k < n; ++k) {
      const Vec3 &a = v[k], &b = v[(k + 1) % n];
      if (side(a) <= 0.0) polygon.push_back(a);
      if ((side(a) < 0.0 && side(b) > 0.0) || (side(a) > 0.0 && side(b) < 0.0)) polygon.push_back(crossing(a, b));
    }
    ++report.cut;
    if (polygon.size() == 5) {
      // A quadrilateral with one corner across: a quadrilateral and a
      // triangle, split along the shorter diagonal (the fatter pieces).
      std::size_t best = 0;
      for (std::size_t i = 1; i < 5; ++i)
        if ((polygon[i] - polygon[(i + 2) % 5]).norm() < (polygon[best] - polygon[(best + 2) % 5]).norm()) best = i;
      const auto at = [&](std::size_t i) { return polygon[(best + i) % 5]; };
      quads.push_back({at(0), at(1), at(2), at(2)});
      quads.push_back({at(2), at(3), at(4), at(0)});
      lines.insert(lines.end(), 2, p.source_line);
      report.pieces += 2;
      continue;
    }
    quads.push_back({polygon[0], polygon[1], polygon[2], polygon.size() == 4 ? polygon[3] : polygon[2]});
    lines.push_back(p.source_line);
    ++report.pieces;
  }
  return rebuilt(mesh, quads, lines);
}

double highest(const Mesh& mesh) {
  double z = -std::numeric_limits<double>::infinity();
  for (const Panel& p : mesh.panels())
    for (int k = 0; k < p.vertex_count; ++k) z = std::max(z, p.vertices[k].z());
  return z;
}

// Whether the vertical planes x = 0 and y = 0 stay where they are: a shift
// in z (the draft), a scale, a mirror in z = 0.
bool keeps_vertical_planes(const MeshTransform& t) {
  switch (t.kind) {
    case MeshTransform::Kind::translate:
      return t.offset.x() == 0.0 && t.offset.y() == 0.0;
    case MeshTransform::Kind::scale:
      return true;
    case MeshTransform::Kind::mirror:
      return t.axis == 2;
    case MeshTransform::Kind::rotate:
      return false;
  }
  return false;
}

}  // namespace

Mesh apply_transform(const Mesh& stored, const MeshTransform& t) {
  // A half mesh is made whole first when its planes would move (a rotation,
  // a shift in x or y); the planes the config declares are checked afterwards.
  Mesh mesh = stored;
  if (reflection_mask(stored.stored_symmetry()) != 0 && !keeps_vertical_planes(t)) {
    mesh = stored.reflected();
    mesh.set_symmetry(stored.symmetry());
  }
  switch (t.kind) {
    case MeshTransform::Kind::rotate: {
      const auto [c, s] = cos_sin(t.degrees);
      const int i = (t.axis + 1) % 3, j = (t.axis + 2) % 3;  // (y, z) about x, (z, x) about y, (x, y) about z
      return mapped(
          mesh,
          [&, c = c, s = s](const Vec3& v) {
            Vec3 r = v;
            r[i] = c * v[i] - s * v[j];
            r[j] = s * v[i] + c * v[j];
            return r;
          },
          false);
    }
    case MeshTransform::Kind::translate:
      return mapped(
          mesh, [&](const Vec3& v) { return Vec3(v + t.offset); }, false);
    case MeshTransform::Kind::scale:
      return mapped(
          mesh, [&](const Vec3& v) { return Vec3(t.factor * v); }, false);
    case MeshTransform::Kind::mirror:
      return mapped(
          mesh,
          [&](Vec3 v) {
            v[t.axis] = -v[t.axis];
            return v;
          },
          true);
  }
  return mesh;
}

Mesh put_at_draft(const Mesh& mesh, double draft) {
  double lowest = std::numeric_limits<double>::infinity();
  for (const Panel& p : mesh.panels())
    for (int k = 0; k < p.vertex_count; ++k) lowest = std::min(lowest, p.vertices[k].z());
  MeshTransform shift;
  shift.offset = Vec3(0.0, 0.0, -draft - lowest);
  return apply_transform(mesh, shift);
}

Mesh clip_at_waterline(const Mesh& mesh, ClipReport* report) {
  ClipReport local;
  ClipReport& r = report ? *report : local;
  r = ClipReport{};
  if (mesh.size() == 0 || highest(mesh) <= kSurfaceTolerance * mesh.characteristic_length()) {
    r.kept = mesh.size();
    return mesh;  // wetted already: unchanged, bit for bit
  }
  return keep_half_space(mesh, 2, 1.0, r);
}

Mesh cut_at_plane_y0(const Mesh& mesh, ClipReport* report) {
  ClipReport local;
  ClipReport& r = report ? *report : local;
  r = ClipReport{};
  return keep_half_space(mesh, 1, -1.0, r);
}

namespace {

// `repair: true`: what CAD exports break, mended before the transforms (so
// that the orientation check after them passes) and reported line by line.
Mesh repaired(Mesh mesh, const std::string& body) {
  RepairReport report;
  mesh = repair_surface(mesh, report);
  if (!report.changed()) log::info(fmt::format("{}{}: repair changed nothing", body, mesh.source()));
  for (const std::string& line : report.lines()) log::info(fmt::format("{}{}: repair {}", body, mesh.source(), line));
  return mesh;
}

// `remesh`: the wetted surface (its half at y >= 0 for a body symmetric about
// y = 0, stored as a half mesh that the run reflects) to the remesher plugin.
Mesh remeshed(Mesh mesh, const MeshShaping& spec, const RemeshStep& step, const std::string& body) {
  if (step.remesher == nullptr)
    throw InputError(spec.remesh->where, body + "remesh: the tool '" + spec.remesh->tool + "' was not made (internal)");
  if (spec.half_y && !mesh.stored_symmetry().y_plane) {
    mesh = cut_at_plane_y0(mesh);
    Symmetry stored = mesh.stored_symmetry();
    stored.y_plane = true;
    mesh.set_stored_symmetry(stored);
  }
  const std::size_t before = mesh.size();
  Mesh out = step.remesher->remesh(mesh, step.context);
  log::info(fmt::format("{}{}: remeshed by '{}': {} panels in, {} out{}", body, mesh.source(), spec.remesh->tool,
                        before, out.size(), mesh.stored_symmetry().y_plane ? " (the half y >= 0)" : ""));
  return out;
}

}  // namespace

Mesh shape_mesh(Mesh mesh, const MeshShaping& spec, const std::string& name, const RemeshStep& remesh) {
  const std::string body = name.empty() ? "" : fmt::format("body '{}': ", name);
  if (spec.repair) mesh = repaired(std::move(mesh), body);
  for (const MeshTransform& t : spec.transforms) mesh = apply_transform(mesh, t);
  if (spec.draft) mesh = put_at_draft(mesh, *spec.draft);
  // Orientation is unchanged by the transforms (a mirror reverses every
  // panel); checked once the mesh is placed, so that what lies on z = 0 is
  // a lid or a deck, not a CAD keel in its own frame.
  bool closed = false;
  if (spec.check_orientation) closed = check_orientation(mesh);
  ClipReport clip;
  const std::size_t read = mesh.size();
  mesh = clip_at_waterline(mesh, &clip);
  if (mesh.size() == 0)
    throw InputError(SourceLocation{mesh.source()},
                     body +
                         "no part of the mesh lies below z = 0; place the body in the water (z up, free surface "
                         "z = 0): `draft` or `transform` in the body's mesh (--draft, --translate, --rotate)");
  if (clip.clipped())
    log::info(fmt::format(
        "{}{}: {}surface of {} panels clipped at z = 0: {} kept, {} cut at the waterline (into {} panels), {} "
        "above dropped, {} on z = 0 (a deck) dropped",
        body, mesh.source(), spec.check_orientation ? (closed ? "closed " : "open ") : "", read, clip.kept, clip.cut,
        clip.pieces, clip.above, clip.deck));
  if (spec.remesh) mesh = remeshed(std::move(mesh), spec, remesh, body);
  return mesh;
}

}  // namespace hydra

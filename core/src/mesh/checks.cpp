#include "mesh/checks.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <optional>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "hydra/error.hpp"

namespace hydra {

namespace {

SourceLocation where_of(const Mesh& mesh, const Panel& panel) {
  return SourceLocation{mesh.source(), panel.source_line, 0};
}

std::string panel_name(std::size_t index) { return fmt::format("panel {}", index + 1); }

// Enclosed volume by the divergence theorem, ∫_Sb z n_z dS (the waterplane
// z = 0 contributes nothing). Negative when normals point into the body.
double enclosed_volume(const Mesh& mesh) {
  double v = 0.0;
  for (const auto& p : mesh.panels()) v += p.centroid.z() * p.normal.z() * p.area;
  return v;
}

// ---- open edges --------------------------------------------------------------------

// A panel edge, from vertex k of `panel` to the next.
struct Edge {
  Vec3 a, b;
  std::size_t panel = 0;
  int k = 0;
};

bool operator<(const Edge& e, const Edge& f) { return e.panel != f.panel ? e.panel < f.panel : e.k < f.k; }

// Where a wetted surface may end: the free surface, the planes a half mesh
// is reflected in, the sea bed (both ends of the edge within the tolerance).
struct SurfaceEnds {
  double tolerance = 0.0;
  bool x_plane = false, y_plane = false;
  double sea_bed = -std::numeric_limits<double>::infinity();  // its z
  double sea_bed_tolerance = 0.0;

  bool allow(const Edge& e) const {
    const auto on = [](double u, double v, double c, double tol) {
      return std::abs(u - c) <= tol && std::abs(v - c) <= tol;
    };
    return on(e.a.z(), e.b.z(), 0.0, tolerance) || (x_plane && on(e.a.x(), e.b.x(), 0.0, tolerance)) ||
           (y_plane && on(e.a.y(), e.b.y(), 0.0, tolerance)) ||
           (std::isfinite(sea_bed) && on(e.a.z(), e.b.z(), sea_bed, sea_bed_tolerance));
  }
};

// Pairs the edges whose ends have the same ids (either direction); returns
// the indices of those of no pair (an edge of more than two panels counts as
// shared), in increasing order.
std::vector<std::size_t> unpaired(const std::vector<std::array<std::size_t, 2>>& ends) {
  std::vector<std::pair<std::pair<std::size_t, std::size_t>, std::size_t>> keyed;  // (ends, lower first), edge
  keyed.reserve(ends.size());
  for (std::size_t i = 0; i < ends.size(); ++i)  // a collapsed edge (a triangle as a quadrilateral) bounds nothing
    if (ends[i][0] != ends[i][1]) keyed.push_back({std::minmax(ends[i][0], ends[i][1]), i});
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::size_t> out;
  for (std::size_t first = 0, last = 0; first < keyed.size(); first = last) {
    for (last = first + 1; last < keyed.size() && keyed[last].first == keyed[first].first;) ++last;
    if (last - first == 1) out.push_back(keyed[first].second);
  }
  std::sort(out.begin(), out.end());
  return out;
}

// The mesh's edges that no other panel shares: first by equal coordinates
// (the ends of shared edges usually are the same numbers), then, among
// those left, by ends within `tolerance` of each other.
std::vector<Edge> unshared_edges(const Mesh& mesh, double tolerance) {
  const auto& panels = mesh.panels();
  // The corners (4 per panel, a triangle's fourth its first) by coordinates: equal ones one vertex.
  std::vector<std::pair<std::array<double, 3>, std::size_t>> corners;
  corners.reserve(4 * panels.size());
  for (std::size_t p = 0; p < panels.size(); ++p)
    for (int k = 0; k < 4; ++k) {
      const Vec3& v = panels[p].vertices[k < panels[p].vertex_count ? k : 0];
      corners.push_back(
          {{v.x() == 0.0 ? 0.0 : v.x(), v.y() == 0.0 ? 0.0 : v.y(), v.z() == 0.0 ? 0.0 : v.z()}, 4 * p + k});
    }
  std::sort(corners.begin(), corners.end());
  std::vector<std::size_t> vertex_of(corners.size());
  for (std::size_t i = 0, id = 0; i < corners.size(); ++i) {
    if (i > 0 && corners[i].first != corners[i - 1].first) ++id;
    vertex_of[corners[i].second] = id;
  }
  std::vector<std::array<std::size_t, 2>> ends;
  std::vector<std::pair<std::size_t, int>> refs;  // panel, vertex k of each edge
  ends.reserve(corners.size());
  refs.reserve(corners.size());
  for (std::size_t p = 0; p < panels.size(); ++p)
    for (int k = 0, n = panels[p].vertex_count; k < n; ++k) {
      ends.push_back({vertex_of[4 * p + k], vertex_of[4 * p + (k + 1) % n]});
      refs.emplace_back(p, k);
    }
  std::vector<Edge> left;
  for (std::size_t i : unpaired(ends)) {
    const auto [p, k] = refs[i];
    left.push_back({panels[p].vertices[k], panels[p].vertices[(k + 1) % panels[p].vertex_count], p, k});
  }
  if (left.empty() || tolerance <= 0.0) return left;
  // Ends within the tolerance welded: a grid of cells of that size, each end
  // compared with the ends already welded in its cell and the 26 around it.
  std::map<std::array<long long, 3>, std::vector<std::pair<Vec3, std::size_t>>> cells;
  std::size_t welded = 0;
  const auto weld = [&](const Vec3& v) {
    const std::array<long long, 3> c{std::llround(v.x() / tolerance), std::llround(v.y() / tolerance),
                                     std::llround(v.z() / tolerance)};
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy)
        for (long long dz = -1; dz <= 1; ++dz) {
          const auto it = cells.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == cells.end()) continue;
          for (const auto& [w, id] : it->second)
            if ((w - v).norm() <= tolerance) return id;
        }
    cells[c].emplace_back(v, welded);
    return welded++;
  };
  std::vector<std::array<std::size_t, 2>> welded_ends;
  for (const Edge& e : left) welded_ends.push_back({weld(e.a), weld(e.b)});
  std::vector<Edge> out;
  for (std::size_t i : unpaired(welded_ends)) out.push_back(left[i]);
  return out;
}

// The point of triangle (a, b, c) nearest to p (Ericson, Real-Time Collision
// Detection, 5.1.5).
Vec3 nearest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  if (!(ab.cross(ac).squaredNorm() > 0.0)) {  // degenerate (a triangle given as a quadrilateral): its edges
    const auto on_segment = [&](const Vec3& u, const Vec3& v) {
      const double l2 = (v - u).squaredNorm();
      return l2 > 0.0 ? Vec3(u + std::clamp((p - u).dot(v - u) / l2, 0.0, 1.0) * (v - u)) : u;
    };
    Vec3 best = on_segment(a, b);
    for (const Vec3& q : {on_segment(b, c), on_segment(c, a)})
      if ((q - p).squaredNorm() < (best - p).squaredNorm()) best = q;
    return best;
  }
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denominator = 1.0 / (va + vb + vc);
  return a + ab * (vb * denominator) + ac * (vc * denominator);
}

double distance_to_panel(const Vec3& x, const Panel& p) {
  const auto& v = p.vertices;
  double d = (nearest_on_triangle(x, v[0], v[1], v[2]) - x).norm();
  if (p.vertex_count == 4) d = std::min(d, (nearest_on_triangle(x, v[0], v[2], v[3]) - x).norm());
  return d;
}

// The panels by the cells of a uniform grid that their bounding boxes overlap.
class PanelGrid {
 public:
  explicit PanelGrid(const Mesh& mesh) {
    double area = 0.0;
    for (const auto& p : mesh.panels()) area += p.area;
    cell_ = 2.0 * std::sqrt(area / static_cast<double>(mesh.size()));
    const auto& panels = mesh.panels();
    for (std::size_t i = 0; i < panels.size(); ++i) {
      Vec3 lo = panels[i].vertices[0], hi = lo;
      for (int k = 1; k < panels[i].vertex_count; ++k)
        lo = lo.cwiseMin(panels[i].vertices[k]), hi = hi.cwiseMax(panels[i].vertices[k]);
      for_cells(lo, hi, [&](const std::array<long long, 3>& c) { cells_[c].push_back(i); });
    }
  }

  // Calls f(i) for every panel i whose bounding box may be within r of x (some twice).
  template <class F>
  void near(const Vec3& x, double r, F&& f) const {
    for_cells(x - Vec3::Constant(r), x + Vec3::Constant(r), [&](const std::array<long long, 3>& c) {
      if (const auto it = cells_.find(c); it != cells_.end())
        for (std::size_t i : it->second) f(i);
    });
  }

 private:
  template <class F>
  void for_cells(const Vec3& lo, const Vec3& hi, F&& f) const {
    const auto a = cell(lo), b = cell(hi);
    for (long long x = a[0]; x <= b[0]; ++x)
      for (long long y = a[1]; y <= b[1]; ++y)
        for (long long z = a[2]; z <= b[2]; ++z) f(std::array<long long, 3>{x, y, z});
  }
  std::array<long long, 3> cell(const Vec3& v) const {
    return {static_cast<long long>(std::floor(v.x() / cell_)), static_cast<long long>(std::floor(v.y() / cell_)),
            static_cast<long long>(std::floor(v.z() / cell_))};
  }
  double cell_ = 1.0;
  std::map<std::array<long long, 3>, std::vector<std::size_t>> cells_;
};

double diameter(const Panel& p) {
  double d = 0.0;
  for (int i = 0; i < p.vertex_count; ++i)
    for (int j = i + 1; j < p.vertex_count; ++j) d = std::max(d, (p.vertices[i] - p.vertices[j]).norm());
  return d;
}

// An edge of one panel only where the surface may not end, and how far its
// midpoint is from every other panel (within the largest panel's size;
// farther: infinity).
struct OpenEdge {
  Edge edge;
  double gap = 0.0;
};

// The edges of one panel only where `ends` do not allow the surface to end,
// but those along which other panels lie (within a hundredth of their
// length: T-junctions, a face tiled by panels of different sizes), in
// panel order.
std::vector<OpenEdge> open_edges(const Mesh& mesh, const SurfaceEnds& ends) {
  std::vector<Edge> candidates;
  for (const Edge& e : unshared_edges(mesh, ends.tolerance))
    if (!ends.allow(e)) candidates.push_back(e);
  if (candidates.empty()) return {};
  std::sort(candidates.begin(), candidates.end());
  const PanelGrid grid(mesh);
  double longest = 0.0;
  for (const auto& p : mesh.panels()) longest = std::max(longest, diameter(p));
  const auto& panels = mesh.panels();
  const auto gap = [&](const Vec3& x, std::size_t own, double reach) {
    double d = std::numeric_limits<double>::infinity();
    grid.near(x, reach, [&](std::size_t i) {
      if (i != own) d = std::min(d, distance_to_panel(x, panels[i]));
    });
    return d <= reach ? d : std::numeric_limits<double>::infinity();
  };
  std::vector<OpenEdge> out;
  for (const Edge& e : candidates) {
    const double tight = 0.01 * (e.b - e.a).norm() + ends.tolerance;
    bool along_others = true;
    for (double t : {0.25, 0.5, 0.75})
      along_others = along_others && gap(e.a + t * (e.b - e.a), e.panel, tight) <= tight;
    if (!along_others) out.push_back({e, gap(0.5 * (e.a + e.b), e.panel, longest)});
  }
  return out;
}

// The divergence theorem's three volumes of the body, ∫ x n_x, ∫ y n_y and
// ∫ z n_z over its panels: equal for a surface closed by the waterplane
// (where x n_x, y n_y and z n_z vanish) and by the planes of a half mesh;
// the sea bed under a bottom-mounted body adds depth x its footprint to
// ∫ z n_z (the footprint from the edges on the bed, `bed`).
Vec3 volumes(const Mesh& mesh, const std::vector<Edge>& bed, double depth) {
  Vec3 v = Vec3::Zero();
  for (const auto& p : mesh.panels()) v += (p.centroid.array() * p.normal.array()).matrix() * p.area;
  double footprint = 0.0;
  for (const Edge& e : bed) footprint += 0.5 * (e.a.x() * e.b.y() - e.b.x() * e.a.y());
  if (std::isfinite(depth)) v.z() += depth * std::abs(footprint);
  return v;
}

// Where the surface may end, an open surface's volumes may differ by this
// much (relative), and its areas projected on x = 0 and y = 0 cancel to
// this: the gaps of meshes that do not conform where parts meet, as a
// pontoon a faceted column (volumes within 0.07% on the HAMS mesh of the OC4
// semi-submersible, 0.08% on WAMIT's of the IEA-15 VolturnUS-S). A surface
// cut off below the waterline, missing a face, or a half mesh without its
// plane (ISX, ISY) is off by far more.
constexpr double kOpenDefect = 0.01;

// Why the open surface's integrals say it is open ("" if they do not: the
// gaps of panels that do not conform).
std::string open_integrals(const Mesh& mesh, const SurfaceEnds& ends, const std::vector<Edge>& bed, double depth) {
  const Vec3 v = volumes(mesh, bed, depth);
  Vec3 area = Vec3::Zero(), projected = Vec3::Zero();
  for (const auto& p : mesh.panels()) area += p.area * p.normal, projected += p.area * p.normal.cwiseAbs();
  const double spread = (v.maxCoeff() - v.minCoeff()) / std::max(v.cwiseAbs().maxCoeff(), 1e-300);
  if (spread > kOpenDefect)
    return fmt::format("its volume by the divergence theorem is {:.6g}, {:.6g} or {:.6g} m^3 from x, y or z", v.x(),
                       v.y(), v.z());
  for (int axis = 0; axis < 2; ++axis) {
    if (axis == 0 ? ends.x_plane : ends.y_plane) continue;
    if (std::abs(area[axis]) > kOpenDefect * projected[axis])
      return fmt::format(
          "its panels' areas projected on {0} = 0 do not cancel: the integral of n_{0} is {1:.6g} m^2 "
          "of {2:.6g} m^2{3}",
          axis == 0 ? "x" : "y", area[axis], projected[axis], " (a half mesh must say so: ISX or ISY)");
  }
  spdlog::debug(
      "{}: open edges where the surface goes on (volumes within {:.2g}%): taken for the gaps of panels "
      "that do not conform",
      mesh.source(), 100.0 * spread);
  return "";
}

void check_closed(const Mesh& mesh, const MeshCheckOptions& options, double tolerance) {
  SurfaceEnds ends;
  ends.tolerance = tolerance;
  ends.x_plane = mesh.stored_symmetry().x_plane;
  ends.y_plane = mesh.stored_symmetry().y_plane;
  if (std::isfinite(options.sea_bed_depth)) {
    ends.sea_bed = -options.sea_bed_depth;
    ends.sea_bed_tolerance = std::max(tolerance, 1e-9 * options.sea_bed_depth);
  }
  const std::vector<OpenEdge> open = open_edges(mesh, ends);
  if (open.empty()) return;
  std::vector<Edge> bed;
  if (std::isfinite(ends.sea_bed)) {
    SurfaceEnds bed_only = ends;
    bed_only.tolerance = -1.0;  // z = 0 and the half planes excluded
    bed_only.x_plane = bed_only.y_plane = false;
    for (const Edge& e : unshared_edges(mesh, tolerance))
      if (bed_only.allow(e)) bed.push_back(e);
  }
  const std::string why = open_integrals(mesh, ends, bed, options.sea_bed_depth);
  if (why.empty()) return;
  const OpenEdge& widest =
      *std::max_element(open.begin(), open.end(), [](const OpenEdge& a, const OpenEdge& b) { return a.gap < b.gap; });
  const Edge& e = widest.edge;
  double top = -std::numeric_limits<double>::infinity();
  for (const auto& p : mesh.panels())
    for (int k = 0; k < p.vertex_count; ++k) top = std::max(top, p.vertices[k].z());
  std::vector<std::string> where = {"at the waterline z = 0"};
  if (ends.x_plane) where.push_back("on x = 0 (the mesh's half plane, ISX)");
  if (ends.y_plane) where.push_back("on y = 0 (the mesh's half plane, ISY)");
  if (std::isfinite(ends.sea_bed)) where.push_back(fmt::format("on the sea bed z = {:.6g} m", ends.sea_bed));
  std::string planes = where[0];
  for (std::size_t i = 1; i < where.size(); ++i) planes += (i + 1 == where.size() ? " or " : ", ") + where[i];
  throw InputError(
      where_of(mesh, mesh.panels()[e.panel]),
      fmt::format("{} has an open edge, from ({:.6g}, {:.6g}, {:.6g}) to ({:.6g}, {:.6g}, {:.6g}), that no other panel "
                  "shares: the wetted surface is open below the free surface ({}{}); a wetted surface may end "
                  "only {}: close it, or mesh the whole wetted surface up to z = 0",
                  panel_name(e.panel), e.a.x(), e.a.y(), e.a.z(), e.b.x(), e.b.y(), e.b.z(),
                  top < -tolerance
                      ? fmt::format("the mesh has no waterline, its highest vertex is at z = {:.6g} m; ", top)
                      : std::string(),
                  why, planes));
}

}  // namespace

void check_coordinates(const Mesh& mesh, const MeshCheckOptions& options) {
  const auto& panels = mesh.panels();
  for (std::size_t i = 0; i < panels.size(); ++i)
    for (int k = 0; k < panels[i].vertex_count; ++k)
      if (!panels[i].vertices[k].allFinite())
        throw InputError(where_of(mesh, panels[i]),
                         panel_name(i) + " has a non-finite (NaN or infinite) vertex coordinate; fix the mesh file");
      else if (panels[i].vertices[k].cwiseAbs().maxCoeff() > options.max_coordinate)
        throw InputError(
            where_of(mesh, panels[i]),
            fmt::format("{} has a vertex coordinate of {:.6g} m, beyond {:.6g} m from the origin; "
                        "give the mesh in metres about the body (check its units and ULEN)",
                        panel_name(i), panels[i].vertices[k].cwiseAbs().maxCoeff(), options.max_coordinate));
}

std::vector<std::string> check_mesh(const Mesh& mesh, const MeshCheckOptions& options) {
  const std::string& source = mesh.source();
  if (mesh.size() == 0) throw InputError(SourceLocation{source}, "the mesh has no panels");
  check_coordinates(mesh, options);
  const auto& panels = mesh.panels();
  const double length = mesh.characteristic_length();
  const double tol = options.relative_tolerance * length;
  for (std::size_t i = 0; i < panels.size(); ++i) {
    if (panels[i].area <= tol * tol)
      throw InputError(
          where_of(mesh, panels[i]),
          fmt::format("{} has zero area ({:.3g} m^2); remove it or fix its vertices", panel_name(i), panels[i].area));
    for (int k = 0; k < panels[i].vertex_count; ++k)
      if (panels[i].vertices[k].z() > tol)
        throw InputError(where_of(mesh, panels[i]),
                         fmt::format("{} has a vertex above the free surface (z = {:.6g} m); "
                                     "give only the wetted surface, z <= 0",
                                     panel_name(i), panels[i].vertices[k].z()));
  }
  // Two panels with the same centroid (a panel given twice, or two sides of
  // one surface) make the boundary-integral system singular.
  std::vector<std::size_t> order(panels.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return panels[a].centroid.x() < panels[b].centroid.x(); });
  const double same = 1e-3 * options.relative_tolerance * length;  // far below any panel's size
  std::size_t first = 0, second = 0;
  bool duplicate = false;
  for (std::size_t a = 0; a < order.size(); ++a)
    for (std::size_t b = a + 1; b < order.size(); ++b) {
      const Panel &pa = panels[order[a]], &pb = panels[order[b]];
      if (pb.centroid.x() - pa.centroid.x() > same) break;
      if ((pa.centroid - pb.centroid).norm() > same) continue;
      const std::size_t i = std::min(order[a], order[b]), j = std::max(order[a], order[b]);
      if (!duplicate || j < second) first = i, second = j, duplicate = true;
    }
  if (duplicate)
    throw InputError(
        where_of(mesh, panels[second]),
        fmt::format("{} duplicates {} (line {}): both have their centroid at ({:.6g}, {:.6g}, {:.6g}); "
                    "remove one of them",
                    panel_name(second), panel_name(first), panels[first].source_line, panels[second].centroid.x(),
                    panels[second].centroid.y(), panels[second].centroid.z()));

  if (options.closed_surface) check_closed(mesh, options, tol);

  const double volume = enclosed_volume(mesh);
  if (volume < 0.0)
    throw InputError(SourceLocation{source},
                     fmt::format("the normals point into the body (enclosed volume {:.6g} m^3 is negative); "
                                 "order each panel's vertices anticlockwise seen from the fluid "
                                 "(reverse the vertex order)",
                                 volume));

  std::vector<std::string> warnings;
  std::size_t non_planar = 0, worst = 0;
  double worst_ratio = 0.0;
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const double ratio = panels[i].non_planarity / std::sqrt(panels[i].area);
    if (ratio > options.planarity_warning) ++non_planar;
    if (ratio > worst_ratio) worst_ratio = ratio, worst = i;
  }
  if (non_planar > 0)
    warnings.push_back(
        fmt::format("{}: {} panels are not planar (worst: {}, line {}, off-plane distance {:.3g} x its size); "
                    "results assume flat panels",
                    source, non_planar, panel_name(worst), panels[worst].source_line, worst_ratio));
  return warnings;
}

}  // namespace hydra

// The gmsh_remesh plugin's engine: the remesher (hydra/mesh/remesher.hpp)
// built on Gmsh's C++ API (docs/meshing.md), in a library of its own that the
// plugin loads on its first remesh (gmsh_remesh.cpp, engine.hpp). The wetted surface's triangles become one
// discrete Gmsh surface; classifySurfaces splits it at its sharp edges into
// patches Gmsh can parametrise, createGeometry builds the geometry, and the
// patches are meshed anew (Frontal-Delaunay for quads, Blossom recombination)
// with a size field graded toward the waterline and the ends of the body.
// Before Gmsh, `condition` regularises the triangles with CGAL's isotropic
// remeshing (condition.cpp): a CAD tessellation's slivers defeat Gmsh's
// reparametrisation.
//
// Gmsh is GPL-2+: it stays in this optional plugin, loaded at run time, and
// only when a mesh is remeshed (with OpenCASCADE and FLTK, libgmsh takes 0.4 s
// and 40 MB to load, which every `hydra` command paid when the plugin linked it).
// Gmsh is one global state: every call holds one mutex, and gmsh::finalize
// runs on every path (Session).

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <mutex>
#include <numbers>
#include <string>
#include <unordered_map>
#include <vector>

#include <fmt/format.h>
#include <gmsh.h>

#include "condition.hpp"
#include "engine.hpp"
#include "hydra/error.hpp"
#include "hydra/mesh/remesher.hpp"
#include "hydra/util/log.hpp"

namespace {

using hydra::Mesh;
using hydra::Vec3;

constexpr double kPi = std::numbers::pi;

// ---- the input surface as welded triangles ------------------------------------------

struct Triangles {
  std::vector<Vec3> nodes;
  std::vector<std::array<int, 3>> tris;
  std::vector<Vec3> normals;  // unit, into the fluid (the input's orientation)
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max());
  Vec3 hi = Vec3::Constant(-std::numeric_limits<double>::max());
  double area = 0.0;
  bool cut_at_y0 = false;  // a boundary edge lies on y = 0 (a half body)
  std::size_t flaps = 0;   // folded slivers dropped
};

// Welds vertices closer than `tol` (a hash grid of cells `tol` wide, the 27
// cells around a point searched).
class Welder {
 public:
  Welder(double tol, std::vector<Vec3>& nodes) : tol_(tol), nodes_(nodes) {}
  int add(const Vec3& p) {
    const auto c = cell(p);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = grid_.find(key({c[0] + dx, c[1] + dy, c[2] + dz}));
          if (it == grid_.end()) continue;
          for (int i : it->second)
            if ((nodes_[i] - p).norm() <= tol_) return i;
        }
    nodes_.push_back(p);
    grid_[key(c)].push_back(static_cast<int>(nodes_.size()) - 1);
    return static_cast<int>(nodes_.size()) - 1;
  }

 private:
  std::array<std::int64_t, 3> cell(const Vec3& p) const {
    return {static_cast<std::int64_t>(std::floor(p.x() / tol_)), static_cast<std::int64_t>(std::floor(p.y() / tol_)),
            static_cast<std::int64_t>(std::floor(p.z() / tol_))};
  }
  static std::uint64_t key(const std::array<std::int64_t, 3>& c) {
    return static_cast<std::uint64_t>(c[0]) * 73856093u ^ static_cast<std::uint64_t>(c[1]) * 19349663u ^
           static_cast<std::uint64_t>(c[2]) * 83492791u;
  }
  double tol_;
  std::vector<Vec3>& nodes_;
  std::unordered_map<std::uint64_t, std::vector<int>> grid_;
};

Triangles triangles_of(const Mesh& surface, double weld_tol, double plane_tol) {
  Triangles t;
  Welder welder(weld_tol, t.nodes);
  for (const auto& p : surface.panels()) {
    if (p.vertex_count != 3 && p.vertex_count != 4) continue;
    std::array<int, 4> v{};
    for (int k = 0; k < p.vertex_count; ++k) v[k] = welder.add(p.vertices[k]);
    const int fans = p.vertex_count - 2;  // a quad: (0, 1, 2) and (0, 2, 3)
    for (int f = 0; f < fans; ++f) {
      const std::array<int, 3> tri{v[0], v[f + 1], v[f + 2]};
      if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) continue;
      const Vec3 n = (t.nodes[tri[1]] - t.nodes[tri[0]]).cross(t.nodes[tri[2]] - t.nodes[tri[0]]);
      const double a = 0.5 * n.norm();
      if (!(a > 0.0) || !std::isfinite(a)) continue;
      t.tris.push_back(tri);
      t.normals.push_back(n.normalized());
    }
  }
  for (const auto& tri : t.tris)
    for (int i : tri) t.lo = t.lo.cwiseMin(t.nodes[i]), t.hi = t.hi.cwiseMax(t.nodes[i]);
  // A half body: stored as the half y >= 0, or open along y = 0 over a tenth
  // of its length.
  std::map<std::pair<int, int>, int> uses;
  for (const auto& tri : t.tris)
    for (int k = 0; k < 3; ++k) ++uses[std::minmax(tri[k], tri[(k + 1) % 3])];
  double cut_length = 0.0;
  for (const auto& [e, n] : uses)
    if (n == 1 && std::abs(t.nodes[e.first].y()) <= plane_tol && std::abs(t.nodes[e.second].y()) <= plane_tol)
      cut_length += (t.nodes[e.first] - t.nodes[e.second]).norm();
  t.cut_at_y0 = surface.stored_symmetry().y_plane || cut_length > 0.1 * (t.hi.x() - t.lo.x());
  // Flaps: a triangle on an edge of three or more triangles with an open
  // edge off the planes the surface may end on (a CAD sliver folded onto its
  // neighbours, as KCS.stl has at its stem) is dropped; Gmsh cannot
  // parametrise a surface with one.
  const auto on_planes = [&](int a, int b) {
    const Vec3 &p = t.nodes[a], &q = t.nodes[b];
    return (std::abs(p.z()) <= plane_tol && std::abs(q.z()) <= plane_tol) ||
           (t.cut_at_y0 && std::abs(p.y()) <= plane_tol && std::abs(q.y()) <= plane_tol);
  };
  for (int pass = 0; pass < 4; ++pass) {
    uses.clear();
    for (const auto& tri : t.tris)
      for (int k = 0; k < 3; ++k) ++uses[std::minmax(tri[k], tri[(k + 1) % 3])];
    std::vector<std::array<int, 3>> kept;
    std::vector<Vec3> kept_normals;
    for (std::size_t i = 0; i < t.tris.size(); ++i) {
      const auto& tri = t.tris[i];
      bool shared_by_many = false, open_elsewhere = false;
      for (int k = 0; k < 3; ++k) {
        const int n = uses[std::minmax(tri[k], tri[(k + 1) % 3])];
        shared_by_many = shared_by_many || n > 2;
        open_elsewhere = open_elsewhere || (n == 1 && !on_planes(tri[k], tri[(k + 1) % 3]));
      }
      if (shared_by_many && open_elsewhere) continue;
      kept.push_back(tri), kept_normals.push_back(t.normals[i]);
    }
    if (kept.size() == t.tris.size()) break;
    t.flaps += t.tris.size() - kept.size();
    t.tris = std::move(kept), t.normals = std::move(kept_normals);
  }
  for (const auto& tri : t.tris)
    t.area += 0.5 * (t.nodes[tri[1]] - t.nodes[tri[0]]).cross(t.nodes[tri[2]] - t.nodes[tri[0]]).norm();
  return t;
}

// ---- the size field -----------------------------------------------------------------

struct SizeField {
  double h = 1.0;            // the mean panel size, away from the waterline and the ends
  double h_max = 0.0;        // the largest size allowed (shortest wavelength / panels_per_wavelength; 0: none)
  double waterline = 1.0;    // size factor at z = 0: 1 / waterline_refinement
  double depth = 1.0;        // over which the waterline grading returns to 1 [m]
  double ends = 1.0;         // size factor at x_min and x_max: 1 / ends_refinement
  double ends_length = 1.0;  // over which the ends' grading returns to 1 [m]
  double x_min = 0.0, x_max = 0.0;

  // The grading factor (<= 1) at a point: linear in the distance below z = 0
  // and from each end, the smaller of the two.
  double factor(const Vec3& p) const {
    const double sw = std::min(1.0, waterline + (1.0 - waterline) * std::max(0.0, -p.z()) / depth);
    const double dx = std::max(0.0, std::min(p.x() - x_min, x_max - p.x()));
    const double se = std::min(1.0, ends + (1.0 - ends) * dx / ends_length);
    return std::min(sw, se);
  }
  double size(const Vec3& p) const {
    const double s = h * factor(p);
    return h_max > 0.0 ? std::min(s, h_max) : s;
  }
};

// ---- Gmsh ---------------------------------------------------------------------------

std::mutex& gmsh_mutex() {
  static std::mutex m;
  return m;
}

// One Gmsh session: initialised quietly, finalised on every path.
class Session {
 public:
  Session() {
    gmsh::initialize(0, nullptr, false);
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::option::setNumber("General.Verbosity", 1);
    gmsh::option::setNumber("General.NumThreads", 1);
    gmsh::option::setNumber("Mesh.MaxNumThreads2D", 1);
    // Errors are logged, not thrown: an exception thrown inside Gmsh's OpenMP
    // regions ends the process (std::terminate). check() reads them instead.
    gmsh::option::setNumber("General.AbortOnError", 0);
    // Gmsh's last error (logger::getLastError) outlives gmsh::finalize: a
    // failed remesh's error would fail the next one. The errors of this
    // session are read from its own log instead (at verbosity 1, errors only).
    gmsh::logger::start();
  }
  ~Session() {
    try {
      gmsh::logger::stop();
      gmsh::finalize();
    } catch (...) {
    }
  }
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  // The first error Gmsh logged since the last call ("" when none).
  std::string new_error() {
    std::vector<std::string> log;
    gmsh::logger::get(log);
    std::string first;
    for (std::size_t i = seen_; i < log.size() && first.empty(); ++i)
      if (log[i].rfind("Error", 0) == 0) {
        const auto colon = log[i].find(':');
        first = colon == std::string::npos ? log[i] : log[i].substr(colon + 1);
        first.erase(0, first.find_first_not_of(' '));
      }
    seen_ = log.size();
    return first;
  }

 private:
  std::size_t seen_ = 0;
};

struct GmshMesh {
  std::vector<Vec3> nodes;
  std::unordered_map<std::size_t, int> index;  // Gmsh node tag -> nodes
  struct Element {
    std::array<int, 4> v{};
    int count = 3;
    int surface = 0;
  };
  std::vector<Element> elements;
};

// A half body's open edges are its waterline (on z = 0) and its cut along
// y = 0; each vertex of a cut edge is put on y = 0. Gmsh's reparametrised
// boundary curve can end off the plane where the cut meets the waterline at
// a sharp stem: the KCS half remeshed to 1,650 triangles ended its waterline
// 0.047 m off y = 0, and the mirrored waterline did not close (no automatic
// lid). A vertex farther off the plane than half its cut edge is left alone:
// that is a hole, for check_mesh to name, not a stray corner.
void snap_cut_to_plane(GmshMesh& m) {
  std::map<std::pair<int, int>, int> uses;
  for (const auto& el : m.elements)
    for (int k = 0; k < el.count; ++k) {
      const int a = el.v[k], b = el.v[(k + 1) % el.count];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  for (const auto& [edge, count] : uses) {
    Vec3 &a = m.nodes[edge.first], &b = m.nodes[edge.second];
    if (count != 1 || (a.z() == 0.0 && b.z() == 0.0)) continue;
    const double half_length = 0.5 * (a - b).norm();
    for (Vec3* v : {&a, &b})
      if (std::abs(v->y()) <= half_length) v->y() = 0.0;
  }
}

GmshMesh read_gmsh_mesh(double scale) {
  GmshMesh m;
  std::vector<std::size_t> tags;
  std::vector<double> coord, param;
  gmsh::model::mesh::getNodes(tags, coord, param, -1, -1, true, false);
  for (std::size_t i = 0; i < tags.size(); ++i) {
    m.index[tags[i]] = static_cast<int>(m.nodes.size());
    m.nodes.emplace_back(scale * coord[3 * i], scale * coord[3 * i + 1], scale * coord[3 * i + 2]);
  }
  gmsh::vectorpair surfaces;
  gmsh::model::getEntities(surfaces, 2);
  for (const auto& [dim, tag] : surfaces)
    for (const int type : {2, 3}) {
      std::vector<std::size_t> element_tags, node_tags;
      gmsh::model::mesh::getElementsByType(type, element_tags, node_tags, tag);
      const int n = type == 2 ? 3 : 4;
      for (std::size_t e = 0; e < element_tags.size(); ++e) {
        GmshMesh::Element el;
        el.count = n, el.surface = tag;
        for (int k = 0; k < n; ++k) el.v[k] = m.index.at(node_tags[n * e + k]);
        m.elements.push_back(el);
      }
    }
  return m;
}

// The point of triangle (a, b, c) nearest to p (Ericson, Real-Time Collision
// Detection, 5.1.5).
Vec3 closest_point(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

// The nearest input triangle of points, through a uniform grid of the
// triangles' bounding boxes.
class NearestTriangle {
 public:
  explicit NearestTriangle(const Triangles& t) : t_(t) {
    const Vec3 extent = (t.hi - t.lo).cwiseMax(1e-12);
    const double cells = std::cbrt(std::max<double>(1.0, static_cast<double>(t.tris.size())));
    cell_ = extent.maxCoeff() / std::max(1.0, cells);
    for (int k = 0; k < 3; ++k) n_[k] = std::max(1, static_cast<int>(std::ceil(extent[k] / cell_)));
    grid_.resize(static_cast<std::size_t>(n_[0]) * n_[1] * n_[2]);
    for (std::size_t i = 0; i < t.tris.size(); ++i) {
      Vec3 lo = t.nodes[t.tris[i][0]], hi = lo;
      for (int v : t.tris[i]) lo = lo.cwiseMin(t.nodes[v]), hi = hi.cwiseMax(t.nodes[v]);
      const auto a = cell(lo), b = cell(hi);
      for (int x = a[0]; x <= b[0]; ++x)
        for (int y = a[1]; y <= b[1]; ++y)
          for (int z = a[2]; z <= b[2]; ++z) grid_[flat({x, y, z})].push_back(static_cast<int>(i));
    }
  }
  int operator()(const Vec3& p) const {
    const auto c = cell(p);
    int best = -1;
    double best_d2 = std::numeric_limits<double>::max();
    for (int ring = 0; ring <= std::max({n_[0], n_[1], n_[2]}); ++ring) {
      for (int x = c[0] - ring; x <= c[0] + ring; ++x)
        for (int y = c[1] - ring; y <= c[1] + ring; ++y)
          for (int z = c[2] - ring; z <= c[2] + ring; ++z) {
            if (std::max({std::abs(x - c[0]), std::abs(y - c[1]), std::abs(z - c[2])}) != ring) continue;
            if (x < 0 || y < 0 || z < 0 || x >= n_[0] || y >= n_[1] || z >= n_[2]) continue;
            for (int i : grid_[flat({x, y, z})]) {
              const auto& tri = t_.tris[i];
              const double d2 =
                  (closest_point(p, t_.nodes[tri[0]], t_.nodes[tri[1]], t_.nodes[tri[2]]) - p).squaredNorm();
              if (d2 < best_d2) best_d2 = d2, best = i;
            }
          }
      // Every triangle within `ring` cells has been seen: done when the best
      // is nearer than the ring's inner distance.
      if (best >= 0 && std::sqrt(best_d2) <= ring * cell_) break;
    }
    return best;
  }

 private:
  std::array<int, 3> cell(const Vec3& p) const {
    std::array<int, 3> c{};
    for (int k = 0; k < 3; ++k)
      c[k] = std::clamp(static_cast<int>(std::floor((p[k] - t_.lo[k]) / cell_)), 0, n_[k] - 1);
    return c;
  }
  std::size_t flat(const std::array<int, 3>& c) const {
    return (static_cast<std::size_t>(c[0]) * n_[1] + c[1]) * n_[2] + c[2];
  }
  const Triangles& t_;
  double cell_ = 1.0;
  std::array<int, 3> n_{1, 1, 1};
  std::vector<std::vector<int>> grid_;
};

// ---- the remesher -------------------------------------------------------------------

class Engine {
 public:
  explicit Engine(const GmshRemeshOptions& o)
      : panels_(o.panels),
        quads_(o.quads),
        waterline_refinement_(o.waterline_refinement),
        ends_refinement_(o.ends_refinement),
        ends_length_(o.ends_length),
        feature_angle_(o.feature_angle),
        panels_per_wavelength_(o.panels_per_wavelength),
        keep_volume_(o.keep_volume),
        condition_(o.condition) {}

  Mesh remesh(const Mesh& surface, const hydra::RemeshContext& context) const;

 private:
  std::string advice() const {
    return fmt::format(
        "try another feature_angle than {} deg or another panels than {}; a CAD tessellation with slivers or "
        "folds may need repair or a finer, cleaner export first{}",
        feature_angle_, panels_, condition_ ? "" : " (condition: true regularises it with CGAL)");
  }
  [[noreturn]] void fail(const Mesh& surface, const std::string& what) const {
    throw hydra::InputError(hydra::SourceLocation{surface.source()}, "remeshing with Gmsh (gmsh_remesh): " + what);
  }

  long long panels_;
  bool quads_;
  double waterline_refinement_, ends_refinement_, ends_length_, feature_angle_, panels_per_wavelength_;
  bool keep_volume_;
  bool condition_;
};

Mesh Engine::remesh(const Mesh& surface, const hydra::RemeshContext& context) const {
  const auto start = std::chrono::steady_clock::now();
  if (surface.size() == 0) fail(surface, "the surface has no panels");
  const double length = surface.characteristic_length();
  if (!(length > 0.0) || !std::isfinite(length))
    fail(surface, "the surface has no extent (every vertex in one point, or not finite)");
  const double weld_tol = 1e-9 * length, plane_tol = 1e-7 * length;
  const Triangles input = triangles_of(surface, weld_tol, plane_tol);
  if (input.tris.empty() || !(input.area > 0.0))
    fail(surface, fmt::format("none of its {} panels has an area (all degenerate)", surface.size()));

  // The size field: the mean size h follows from the area and the target
  // count, each triangle weighed by the grading (a panel at factor f has
  // area (f h)^2 for a quad, sqrt(3)/4 (f h)^2 for a triangle).
  SizeField field;
  field.waterline = 1.0 / waterline_refinement_;
  field.ends = 1.0 / ends_refinement_;
  field.x_min = input.lo.x(), field.x_max = input.hi.x();
  field.ends_length = std::max(ends_length_ * (field.x_max - field.x_min), 1e-12 * length);
  const double draft = std::max(-input.lo.z(), 0.0);
  double weighted = 0.0;  // sum of area / factor^2
  {
    const double h0 = std::sqrt(input.area / static_cast<double>(panels_));
    field.depth = std::max({0.25 * draft, 3.0 * h0, 1e-12 * length});
    for (std::size_t i = 0; i < input.tris.size(); ++i) {
      const auto& tri = input.tris[i];
      const Vec3 a = input.nodes[tri[0]], b = input.nodes[tri[1]], c = input.nodes[tri[2]];
      const double f = field.factor((a + b + c) / 3.0);
      weighted += 0.5 * (b - a).cross(c - a).norm() / (f * f);
    }
  }
  const double panel_area = quads_ ? 1.0 : std::sqrt(3.0) / 4.0;  // in units of size^2
  field.h = std::sqrt(weighted / (panel_area * static_cast<double>(panels_)));
  if (context.shortest_wavelength > 0.0) field.h_max = context.shortest_wavelength / panels_per_wavelength_;

  // The conditioning pass: the triangles remeshed uniformly, a little finer
  // than the smallest size the field asks for, so that Gmsh parametrises
  // well-shaped triangles and its mesh is not limited by theirs. The input
  // stays what the orientation and keep_volume measure against.
  Triangles conditioned;
  hydra_gmsh_remesh::ConditionStats condition_stats;
  double condition_seconds = 0.0, condition_edge = 0.0;
  if (condition_) {
    const auto condition_start = std::chrono::steady_clock::now();
    double smallest = field.h / std::max(waterline_refinement_, ends_refinement_);
    if (field.h_max > 0.0) smallest = std::min(smallest, field.h_max);
    condition_edge = smallest / 1.5;
    hydra_gmsh_remesh::Soup soup;
    soup.points.reserve(input.nodes.size());
    for (const auto& v : input.nodes) soup.points.push_back({v.x(), v.y(), v.z()});
    soup.triangles = input.tris;
    hydra_gmsh_remesh::ConditionOptions options;
    options.target_edge_length = condition_edge;
    options.iterations = 4;
    options.feature_angle = feature_angle_;
    options.plane_tol = plane_tol;
    options.cut_at_y0 = input.cut_at_y0;
    try {
      soup = hydra_gmsh_remesh::condition(soup, options, condition_stats);
    } catch (const std::exception& e) {
      fail(surface, fmt::format("conditioning the triangles with CGAL failed: {} (try condition: false)", e.what()));
    }
    for (const auto& p : soup.points) conditioned.nodes.emplace_back(p[0], p[1], p[2]);
    conditioned.tris = std::move(soup.triangles);
    if (conditioned.tris.empty()) fail(surface, "conditioning the triangles with CGAL left none");
    condition_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - condition_start).count();
  }
  const Triangles& meshed = condition_ ? conditioned : input;  // what Gmsh parametrises

  std::lock_guard<std::mutex> lock(gmsh_mutex());
  GmshMesh out;
  int runs = 0;
  try {
    Session session;
    // Gmsh works on the surface scaled into the unit box: a model added
    // through the API keeps Gmsh's default model size, 1, which bounds every
    // mesh size (BGM_MeshSize: the minimum of it, the fields and the
    // callback), so that a 230 m hull would get panels of 1 m whatever the
    // size field asks.
    const double scale = std::max((input.hi - input.lo).maxCoeff(), 1e-12 * length);
    std::vector<std::size_t> node_tags(meshed.nodes.size());
    std::vector<double> coords;
    coords.reserve(3 * meshed.nodes.size());
    for (std::size_t i = 0; i < meshed.nodes.size(); ++i) {
      node_tags[i] = i + 1;
      for (int k = 0; k < 3; ++k) coords.push_back(meshed.nodes[i][k] / scale);
    }
    std::vector<std::size_t> tri_nodes;
    tri_nodes.reserve(3 * meshed.tris.size());
    for (const auto& tri : meshed.tris)
      for (int v : tri) tri_nodes.push_back(static_cast<std::size_t>(v) + 1);
    // Gmsh's errors (logged, not thrown: Session) fail the step they happen in.
    const auto check = [&session](const char* step) {
      const std::string error = session.new_error();
      if (!error.empty()) throw std::runtime_error(fmt::format("{}: {}", step, error));
    };
    // Patches split at edges sharper than feature_angle, each parametrisable;
    // their boundary curves split at corners sharper than 60 deg, whatever
    // feature_angle is, so that the corners of the waterline and the cut
    // plane y = 0 (about 90 deg at a ship's stem) stay vertices: a boundary
    // curve through them has its panels cut the corner, off both planes.
    const double angle = feature_angle_ * kPi / 180.0, curve_angle = std::min(angle, 60.0 * kPi / 180.0);
    // Patches of more than 25,000 triangles are split (METIS) before they
    // are parametrised: the conditioned KCS hull (40,000 triangles) mapped
    // onto one disc is so distorted that Frontal-Delaunay fails at some sizes
    // and Gmsh falls back to MeshAdapt, for minutes. (8,000 also works on the
    // KCS but splits the hemisphere, whose panels then get worse.)
    gmsh::option::setNumber("Mesh.ReparamMaxTriangles", 25000);
    // Frontal-Delaunay (6), then Blossom recombination for quads. (Algorithm
    // 8, Frontal-Delaunay for quads, crashes in Gmsh 4.8.4 on these
    // reparametrised surfaces: a null background mesh in
    // backgroundMesh::getAngle.)
    gmsh::option::setNumber("Mesh.Algorithm", 6);
    gmsh::option::setNumber("Mesh.RecombineAll", quads_ ? 1 : 0);
    gmsh::option::setNumber("Mesh.RecombinationAlgorithm", 1);  // Blossom
    gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
    gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 0);
    gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
    // Mesh, then correct h once or twice when the count is off by more than
    // 8 %. Each run builds the model anew: meshing again after
    // gmsh::model::mesh::clear() fails in Gmsh 4.8.4 on reparametrised
    // surfaces ("Unable to recover the edge", then MeshAdapt for minutes).
    for (runs = 1; runs <= 3; ++runs) {
      if (runs > 1) gmsh::model::remove();
      gmsh::model::add("hydra_remesh");
      const int tag = gmsh::model::addDiscreteEntity(2);
      gmsh::model::mesh::addNodes(2, tag, node_tags, coords);
      gmsh::model::mesh::addElementsByType(tag, 2, {}, tri_nodes);
      gmsh::model::mesh::classifySurfaces(angle, true, true, curve_angle);
      check("classifySurfaces");
      gmsh::model::mesh::createGeometry();
      check("createGeometry");
      gmsh::model::mesh::setSizeCallback([&field, scale](int, int, double x, double y, double z) {
        return field.size(scale * Vec3(x, y, z)) / scale;
      });
      gmsh::model::mesh::generate(2);
      check("generate");
      out = read_gmsh_mesh(scale);
      const double ratio = static_cast<double>(out.elements.size()) / static_cast<double>(panels_);
      if (out.elements.empty() || std::abs(ratio - 1.0) <= 0.08 || runs == 3) break;
      if (field.h_max > 0.0 && field.h >= field.h_max && ratio > 1.0) break;  // the wavelength bound rules
      field.h *= std::sqrt(ratio);
    }
  } catch (const hydra::Error&) {
    throw;
  } catch (const std::exception& e) {
    fail(surface, fmt::format("Gmsh failed in {} ({})", e.what(), advice()));
  } catch (const std::string& e) {
    fail(surface, fmt::format("Gmsh failed: {} ({})", e, advice()));
  } catch (...) {
    fail(surface, fmt::format("Gmsh failed ({})", advice()));
  }
  if (out.elements.empty())
    fail(surface, fmt::format("Gmsh made no panels of the {} triangles given ({})", meshed.tris.size(), advice()));

  // Waterline and cut-plane vertices exactly on their planes.
  const double snap = 1e-6 * length;
  for (auto& v : out.nodes) {
    if (std::abs(v.z()) <= snap) v.z() = 0.0;
    if (input.cut_at_y0 && std::abs(v.y()) <= snap) v.y() = 0.0;
  }
  if (input.cut_at_y0) snap_cut_to_plane(out);

  // Orientation: each Gmsh surface as a whole agrees with the input's
  // normals at its panels (area-weighted vote against the nearest input
  // triangle); a single panel disagreeing clearly with its surface (|cos| >
  // 0.5 the other way, e.g. on a thin edge) is flipped on its own.
  const NearestTriangle nearest(input);
  auto corners = [&](const GmshMesh::Element& el) {
    std::array<Vec3, 4> v;
    for (int k = 0; k < 4; ++k) v[k] = out.nodes[el.v[std::min(k, el.count - 1)]];
    return v;
  };
  auto centroid = [](const std::array<Vec3, 4>& v, int count) {
    return count == 3 ? Vec3((v[0] + v[1] + v[2]) / 3.0) : Vec3((v[0] + v[1] + v[2] + v[3]) / 4.0);
  };
  auto area_normal = [](const std::array<Vec3, 4>& v, int count) {  // |n| = 2 area
    return count == 3 ? Vec3((v[1] - v[0]).cross(v[2] - v[0])) : Vec3((v[2] - v[0]).cross(v[3] - v[1]));
  };
  std::map<int, double> vote;
  std::vector<double> agreement(out.elements.size(), 0.0);
  std::vector<int> near(out.elements.size(), -1);
  for (std::size_t e = 0; e < out.elements.size(); ++e) {
    const auto& el = out.elements[e];
    const auto v = corners(el);
    const Vec3 n = area_normal(v, el.count);
    near[e] = nearest(centroid(v, el.count));
    if (near[e] < 0 || !(n.norm() > 0.0)) continue;
    agreement[e] = n.normalized().dot(input.normals[near[e]]);
    vote[el.surface] += 0.5 * n.norm() * agreement[e];
  }
  long long flipped = 0;
  for (std::size_t e = 0; e < out.elements.size(); ++e) {
    auto& el = out.elements[e];
    bool flip = vote[el.surface] < 0.0;  // Gmsh reversed the surface
    if ((flip ? -agreement[e] : agreement[e]) < -0.5) flip = !flip;
    if (flip) {
      std::reverse(el.v.begin(), el.v.begin() + el.count);
      ++flipped;
    }
  }

  // keep_volume: the panels' vertices lie on the input surface, so each
  // panel cuts under it by its chordal gap (about a^2 / 8R for a panel of
  // size a on a radius R). Each vertex moves along its normal by the mean gap
  // of its panels (a parabolic cap's mean gap is 2/3 of the gap at a quad's
  // centroid, 3/4 at a triangle's), so that the panels straddle the surface
  // and keep its volume and area; waterline vertices move only horizontally,
  // those on the cut plane only within it.
  double largest_shift = 0.0;
  if (keep_volume_) {
    std::vector<Vec3> normal(out.nodes.size(), Vec3::Zero());
    std::vector<double> gap(out.nodes.size(), 0.0), weight(out.nodes.size(), 0.0);
    for (std::size_t e = 0; e < out.elements.size(); ++e) {
      const auto& el = out.elements[e];
      if (near[e] < 0) continue;
      const auto v = corners(el);
      const Vec3 n = area_normal(v, el.count);
      const double a = 0.5 * n.norm();
      if (!(a > 0.0)) continue;
      const Vec3 c = centroid(v, el.count);
      const auto& tri = input.tris[near[e]];
      const Vec3 q = closest_point(c, input.nodes[tri[0]], input.nodes[tri[1]], input.nodes[tri[2]]);
      const double g = (q - c).dot(n.normalized()) * (el.count == 4 ? 2.0 / 3.0 : 3.0 / 4.0);
      for (int k = 0; k < el.count; ++k) {
        normal[el.v[k]] += n;
        gap[el.v[k]] += a * g;
        weight[el.v[k]] += a;
      }
    }
    for (std::size_t i = 0; i < out.nodes.size(); ++i) {
      if (!(weight[i] > 0.0) || !(normal[i].norm() > 0.0)) continue;
      Vec3 shift = normal[i].normalized() * (gap[i] / weight[i]);
      if (out.nodes[i].z() == 0.0) shift.z() = 0.0;
      if (input.cut_at_y0 && out.nodes[i].y() == 0.0) shift.y() = 0.0;
      // Never across the cut plane: on a thin skeg (the KCS's stern, 0.1 m
      // from y = 0) a vertex's normal is nearly horizontal and its shift of
      // 0.2 m took it to y < 0, into its own mirror image. At most halfway.
      if (input.cut_at_y0 && out.nodes[i].y() > 0.0 && out.nodes[i].y() + shift.y() < 0.5 * out.nodes[i].y())
        shift *= 0.5 * out.nodes[i].y() / -shift.y();
      largest_shift = std::max(largest_shift, shift.norm());
      out.nodes[i] += shift;
    }
  }

  std::vector<std::array<Vec3, 4>> quads;
  quads.reserve(out.elements.size());
  long long quad_count = 0;
  for (const auto& el : out.elements) {
    quads.push_back(corners(el));
    quad_count += el.count == 4;
  }
  Mesh result = Mesh::from_quads(quads);
  result.set_stored_symmetry(surface.stored_symmetry());
  result.set_symmetry(surface.symmetry());
  result.set_length_scale(surface.length_scale());
  result.set_source(surface.source());

  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  hydra::log::info(fmt::format(
      "{}: remeshed by Gmsh: {} panels in, {} out ({} quadrilaterals, {} triangles; target {}, mean size {:.4g} m, "
      "{}{} meshing run{}{}{}{}) in {:.2f} s",
      surface.source().empty() ? "surface" : surface.source(), surface.size(), result.size(), quad_count,
      static_cast<long long>(result.size()) - quad_count, panels_, field.h,
      condition_ ? fmt::format("conditioned by CGAL into {} triangles of {:.3g} m ({} border edges constrained, {} "
                               "corners kept) in {:.2f} s, ",
                               conditioned.tris.size(), condition_edge, condition_stats.border_edges,
                               condition_stats.fixed_vertices, condition_seconds)
                 : std::string(),
      runs, runs == 1 ? "" : "s", flipped ? fmt::format(", {} reoriented", flipped) : std::string(),
      input.flaps ? fmt::format(", {} folded sliver triangles of the input dropped", input.flaps) : std::string(),
      keep_volume_ ? fmt::format(", vertices moved by up to {:.3g} m to keep the volume", largest_shift)
                   : std::string(),
      seconds));
  return result;
}

}  // namespace

extern "C" BOOST_SYMBOL_EXPORT void hydra_gmsh_remesh_run(const GmshRemeshOptions& options, const hydra::Mesh& surface,
                                                          const hydra::RemeshContext& context, hydra::Mesh& result) {
  result = Engine(options).remesh(surface, context);
}

#include "mesh/repair.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <queue>
#include <unordered_map>

#include <fmt/format.h>

namespace hydra {

namespace {

// A panel as a polygon of welded vertex ids (3 or 4), in the input's order.
struct Face {
  std::vector<int> v;
  int line = 0;
  bool alive = true;
  bool flipped = false;  // relative to the input
};

struct Surface {
  std::vector<Vec3> points;
  std::vector<Face> faces;
};

// Vertices within `tol` are one: a hash grid of cell `tol`, so that a
// point's twin is in its cell or a neighbouring one.
class Welder {
 public:
  explicit Welder(double tol) : tol_(tol) {}
  int id(const Vec3& p, std::vector<Vec3>& points) {
    const std::int64_t i = cell(p.x()), j = cell(p.y()), k = cell(p.z());
    for (std::int64_t a = i - 1; a <= i + 1; ++a)
      for (std::int64_t b = j - 1; b <= j + 1; ++b)
        for (std::int64_t c = k - 1; c <= k + 1; ++c) {
          const auto it = grid_.find(key(a, b, c));
          if (it == grid_.end()) continue;
          for (int q : it->second)
            if ((points[q] - p).norm() <= tol_) return q;
        }
    points.push_back(p);
    grid_[key(i, j, k)].push_back(static_cast<int>(points.size()) - 1);
    return static_cast<int>(points.size()) - 1;
  }

 private:
  std::int64_t cell(double x) const { return static_cast<std::int64_t>(std::floor(x / tol_)); }
  static std::int64_t key(std::int64_t i, std::int64_t j, std::int64_t k) {
    return (i * 73856093) ^ (j * 19349663) ^ (k * 83492791);
  }
  double tol_;
  std::unordered_map<std::int64_t, std::vector<int>> grid_;
};

// Counts a change, keeping the smallest input line of its kind for the report.
void note(RepairReport::Change& c, int line) {
  if (c.count++ == 0 || (line > 0 && (c.first_line == 0 || line < c.first_line))) c.first_line = line;
}

// Welds the panels' vertices; a polygon whose vertices collapse below three
// distinct ones has no area: a sliver, dropped.
Surface weld(const Mesh& mesh, double tol, RepairReport& report) {
  Surface s;
  Welder welder(tol);
  for (const Panel& p : mesh.panels()) {
    Face f;
    f.line = p.source_line;
    for (int k = 0; k < p.vertex_count; ++k) {
      const int id = welder.id(p.vertices[k], s.points);
      if (std::find(f.v.begin(), f.v.end(), id) == f.v.end()) f.v.push_back(id);
    }
    if (f.v.size() < 3) {
      note(report.slivers, f.line);
      continue;
    }
    s.faces.push_back(std::move(f));
  }
  return s;
}

// Undirected edge key of two vertex ids.
std::uint64_t edge_key(int a, int b) {
  const auto lo = static_cast<std::uint64_t>(std::min(a, b)), hi = static_cast<std::uint64_t>(std::max(a, b));
  return (hi << 32) | lo;
}

// For every edge of a live face: the faces using it and whether each runs it
// from the smaller vertex id to the larger.
struct EdgeUse {
  int face;
  bool forward;
};
using EdgeMap = std::unordered_map<std::uint64_t, std::vector<EdgeUse>>;

EdgeMap edge_map(const Surface& s) {
  EdgeMap m;
  for (int f = 0; f < static_cast<int>(s.faces.size()); ++f) {
    const Face& face = s.faces[f];
    if (!face.alive) continue;
    const int n = static_cast<int>(face.v.size());
    for (int k = 0; k < n; ++k) {
      const int a = face.v[k], b = face.v[(k + 1) % n];
      m[edge_key(a, b)].push_back({f, a < b});
    }
  }
  return m;
}

// The vertex cycle from its smallest id, so that two faces with the same
// vertices compare equal when they run them in the same direction.
std::vector<int> canonical(std::vector<int> v) {
  std::rotate(v.begin(), std::min_element(v.begin(), v.end()), v.end());
  return v;
}

// Coincident panels (the same welded vertices): where a CAD program joined
// two mirrored halves it leaves double walls, pairs of opposite orientation
// that enclose nothing; both go. Panels repeated alike keep one copy.
void remove_coincident(Surface& s, RepairReport& report) {
  std::map<std::vector<int>, std::vector<int>> groups;
  for (int f = 0; f < static_cast<int>(s.faces.size()); ++f) {
    std::vector<int> key = s.faces[f].v;
    std::sort(key.begin(), key.end());
    groups[key].push_back(f);
  }
  for (auto& [key, members] : groups) {
    if (members.size() < 2) continue;
    const std::vector<int> first = canonical(s.faces[members[0]].v);
    std::vector<int> alike, opposite;
    for (int f : members) (canonical(s.faces[f].v) == first ? alike : opposite).push_back(f);
    while (!alike.empty() && !opposite.empty()) {
      for (int f : {alike.back(), opposite.back()}) s.faces[f].alive = false;
      note(report.opposite_pairs, s.faces[alike.back()].line);
      alike.pop_back();
      opposite.pop_back();
    }
    for (auto* rest : {&alike, &opposite})
      for (std::size_t i = 1; i < rest->size(); ++i) {
        s.faces[(*rest)[i]].alive = false;
        note(report.duplicates, s.faces[(*rest)[i]].line);
      }
  }
}

int open_edges(const Surface& s, const EdgeMap& m, int f) {
  const Face& face = s.faces[f];
  const int n = static_cast<int>(face.v.size());
  int open = 0;
  for (int k = 0; k < n; ++k) open += m.at(edge_key(face.v[k], face.v[(k + 1) % n])).size() == 1 ? 1 : 0;
  return open;
}

// A fin: a panel on an edge shared by three or more panels whose other
// edges are open (a stray triangle of the export). Removing it can make the
// next one a fin, hence the loop.
void remove_dangling(Surface& s, RepairReport& report) {
  for (bool again = true; again;) {
    again = false;
    const EdgeMap m = edge_map(s);
    for (const auto& [key, uses] : m) {
      if (uses.size() < 3) continue;
      for (const EdgeUse& u : uses) {
        Face& face = s.faces[u.face];
        if (!face.alive || open_edges(s, m, u.face) < static_cast<int>(face.v.size()) - 1) continue;
        face.alive = false;
        note(report.dangling, face.line);
        again = true;
      }
      if (again) break;  // the edge map is stale
    }
  }
}

double signed_volume(const Surface& s, const std::vector<int>& faces) {
  double v = 0.0;
  for (int f : faces) {
    const auto& p = s.faces[f].v;
    for (std::size_t k = 1; k + 1 < p.size(); ++k)  // a fan of triangles: the divergence theorem
      v += s.points[p[0]].dot(s.points[p[k]].cross(s.points[p[k + 1]])) / 6.0;
  }
  return v;
}

void flip(Face& f) {
  std::reverse(f.v.begin(), f.v.end());
  f.flipped = !f.flipped;
}

// Every edge two panels share is run in opposite directions by them (the
// right-hand rule gives one side of the surface): a breadth-first walk from
// a seed panel turns the neighbours that disagree, over each connected part;
// a part whose enclosed volume comes out negative is turned whole, so that
// normals point out of the body.
void orient(Surface& s, RepairReport& report) {
  const EdgeMap m = edge_map(s);
  std::vector<int> part_of(s.faces.size(), -1);
  int parts = 0;
  for (int seed = 0; seed < static_cast<int>(s.faces.size()); ++seed) {
    if (!s.faces[seed].alive || part_of[seed] >= 0) continue;
    std::vector<int> part{seed};
    std::queue<int> todo;
    todo.push(seed);
    part_of[seed] = parts;
    while (!todo.empty()) {
      const int f = todo.front();
      todo.pop();
      const auto& v = s.faces[f].v;
      const int n = static_cast<int>(v.size());
      for (int k = 0; k < n; ++k) {
        const int a = v[k], b = v[(k + 1) % n];
        const auto& uses = m.at(edge_key(a, b));
        if (uses.size() != 2) continue;  // open or non-manifold: no neighbour to agree with
        const int g = uses[0].face == f ? uses[1].face : uses[0].face;
        if (part_of[g] >= 0) continue;
        // g agrees if it runs the edge b -> a.
        const auto& w = s.faces[g].v;
        const int ng = static_cast<int>(w.size());
        bool runs_ab = false;
        for (int j = 0; j < ng; ++j) runs_ab = runs_ab || (w[j] == a && w[(j + 1) % ng] == b);
        if (runs_ab) flip(s.faces[g]);
        part_of[g] = parts;
        part.push_back(g);
        todo.push(g);
      }
    }
    if (signed_volume(s, part) < 0.0)
      for (int f : part) flip(s.faces[f]);
    ++parts;
  }
  for (const Face& f : s.faces)
    if (f.alive && f.flipped) note(report.flipped, f.line);
}

// Loops of open edges, each in the direction the panels run them.
std::vector<std::vector<int>> hole_loops(const Surface& s, int& tangled) {
  const EdgeMap m = edge_map(s);
  std::unordered_map<int, std::vector<int>> next;  // a -> b for each open edge a -> b
  for (const auto& [key, uses] : m) {
    if (uses.size() != 1) continue;
    const Face& face = s.faces[uses[0].face];
    const int n = static_cast<int>(face.v.size());
    for (int k = 0; k < n; ++k) {
      const int a = face.v[k], b = face.v[(k + 1) % n];
      if (edge_key(a, b) == key) next[a].push_back(b);
    }
  }
  std::vector<std::vector<int>> loops;
  tangled = 0;
  std::unordered_map<int, bool> used;
  for (const auto& [start, outs] : next) {
    if (used[start]) continue;
    std::vector<int> loop{start};
    used[start] = true;
    bool ok = outs.size() == 1;
    for (int v = outs[0]; ok && v != start;) {
      const auto it = next.find(v);
      if (it == next.end() || it->second.size() != 1 || used[v]) {
        ok = false;
        break;
      }
      used[v] = true;
      loop.push_back(v);
      v = it->second[0];
    }
    if (ok)
      loops.push_back(std::move(loop));
    else
      ++tangled;  // a vertex where two holes touch: left to the checks
  }
  return loops;
}

// Closes small holes with a fan about the hole's centroid (a triangle for a
// three-edge hole), each new panel running the open edge a -> b as b -> a.
void fill_holes(Surface& s, const RepairOptions& o, double size, RepairReport& report) {
  int tangled = 0;
  for (const auto& loop : hole_loops(s, tangled)) {
    const int n = static_cast<int>(loop.size());
    double perimeter = 0.0;
    for (int k = 0; k < n; ++k) perimeter += (s.points[loop[(k + 1) % n]] - s.points[loop[k]]).norm();
    if (n > o.hole_edges || perimeter > o.hole_perimeter * size) {
      ++report.holes_left;
      continue;
    }
    note(report.holes, 0);
    if (n == 3) {
      s.faces.push_back(Face{{loop[2], loop[1], loop[0]}});
      ++report.hole_panels;
      continue;
    }
    Vec3 c = Vec3::Zero();
    for (int v : loop) c += s.points[v];
    s.points.push_back(c / n);
    const int centre = static_cast<int>(s.points.size()) - 1;
    for (int k = 0; k < n; ++k) s.faces.push_back(Face{{loop[(k + 1) % n], loop[k], centre}});
    report.hole_panels += n;
  }
  report.holes_left += tangled;
}

}  // namespace

bool RepairReport::changed() const {
  return slivers.count + opposite_pairs.count + duplicates.count + dangling.count + flipped.count + holes.count > 0;
}

std::vector<std::string> RepairReport::lines() const {
  std::vector<std::string> out;
  const auto add = [&](const Change& c, const char* what) {
    if (c.count == 0) return;
    out.push_back(c.first_line > 0 ? fmt::format("{} {} (the first: line or triangle {})", what, c.count, c.first_line)
                                   : fmt::format("{} {}", what, c.count));
  };
  add(slivers, "removed slivers of no area once vertices are welded:");
  add(opposite_pairs, "removed double walls, pairs of coincident panels of opposite orientation:");
  add(duplicates, "removed repeated panels:");
  add(dangling, "removed dangling panels hanging off an edge of three or more:");
  add(flipped, "turned panels to agree with their neighbours and face out of the body:");
  if (holes.count > 0) out.push_back(fmt::format("closed {} small holes with {} panels", holes.count, hole_panels));
  if (holes_left > 0)
    out.push_back(
        fmt::format("left {} holes open: too large for a gap of the export (the mesh checks name them)", holes_left));
  if (non_manifold_left > 0)
    out.push_back(fmt::format("left {} edges shared by more than two panels", non_manifold_left));
  return out;
}

Mesh repair_surface(const Mesh& mesh, RepairReport& report, const RepairOptions& options) {
  report = RepairReport{};
  const double size = mesh.characteristic_length();
  Surface s = weld(mesh, options.weld_tolerance * size, report);
  remove_coincident(s, report);
  remove_dangling(s, report);
  orient(s, report);
  fill_holes(s, options, size, report);
  for (const auto& [key, uses] : edge_map(s)) report.non_manifold_left += uses.size() > 2 ? 1 : 0;

  std::vector<std::array<Vec3, 4>> quads;
  std::vector<int> lines;
  for (const Face& f : s.faces) {
    if (!f.alive) continue;
    if (f.v.size() > 4) continue;  // not made: faces come from panels of 3 or 4 vertices, or fans
    std::array<Vec3, 4> q;
    for (int k = 0; k < 4; ++k) q[k] = s.points[f.v[std::min<std::size_t>(k, f.v.size() - 1)]];
    quads.push_back(q);
    lines.push_back(f.line);
  }
  Mesh out = Mesh::from_quads(quads, lines);
  out.set_source(mesh.source());
  out.set_stored_symmetry(mesh.stored_symmetry());
  out.set_symmetry(mesh.symmetry());
  out.set_length_scale(mesh.length_scale());
  return out;
}

}  // namespace hydra

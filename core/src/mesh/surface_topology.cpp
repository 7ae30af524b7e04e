#include "mesh/surface_topology.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <tuple>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "hydra/error.hpp"

namespace hydra {

namespace {

// Vertex ids by equal coordinates (-0 and 0 alike), one per panel corner
// (4 per panel, a triangle's fourth unused): sorting is cheaper than a map.
std::vector<std::size_t> vertex_ids(const Mesh& mesh) {
  const auto& panels = mesh.panels();
  std::vector<std::pair<std::array<double, 3>, std::size_t>> corners;
  corners.reserve(4 * panels.size());
  for (std::size_t p = 0; p < panels.size(); ++p)
    for (int k = 0; k < panels[p].vertex_count; ++k) {
      const Vec3& v = panels[p].vertices[k];
      corners.push_back({{v.x() + 0.0, v.y() + 0.0, v.z() + 0.0}, 4 * p + k});
    }
  std::sort(corners.begin(), corners.end());
  std::vector<std::size_t> id(4 * panels.size(), 0);
  for (std::size_t i = 0, n = 0; i < corners.size(); ++i) {
    if (i > 0 && corners[i].first != corners[i - 1].first) ++n;
    id[corners[i].second] = n;
  }
  return id;
}

}  // namespace

bool check_orientation(const Mesh& mesh) {
  const auto& panels = mesh.panels();
  const std::vector<std::size_t> id = vertex_ids(mesh);
  struct Directed {
    std::size_t lo, hi;  // the edge's vertex ids, lower first
    bool forward;        // the panel runs it lo -> hi
    std::size_t panel;
  };
  // Panels lying on z = 0 are a lid (WAMIT's IRR = 1 layout), whose
  // orientation does not matter (only its sources enter): not judged.
  const double tolerance = 1e-6 * mesh.characteristic_length();
  const auto on_free_surface = [&](const Panel& p) {
    for (int k = 0; k < p.vertex_count; ++k)
      if (std::abs(p.vertices[k].z()) > tolerance) return false;
    return true;
  };
  std::vector<Directed> edges;
  edges.reserve(4 * panels.size());
  for (std::size_t p = 0; p < panels.size(); ++p)
    for (int k = 0, n = on_free_surface(panels[p]) ? 0 : panels[p].vertex_count; k < n; ++k) {
      const std::size_t a = id[4 * p + k], b = id[4 * p + (k + 1) % n];
      if (a != b) edges.push_back({std::min(a, b), std::max(a, b), a < b, p});
    }
  std::sort(edges.begin(), edges.end(), [](const Directed& e, const Directed& f) {
    return std::tie(e.lo, e.hi, e.panel) < std::tie(f.lo, f.hi, f.panel);
  });
  bool closed = true;
  for (std::size_t first = 0, last = 0; first < edges.size(); first = last) {
    for (last = first + 1;
         last < edges.size() && edges[last].lo == edges[first].lo && edges[last].hi == edges[first].hi;)
      ++last;
    if (last - first == 1) closed = false;
    // Consistently oriented closed surfaces, even several meeting at an edge
    // (two boxes touching), run each edge as often one way as the other.
    std::size_t forward = 0;
    for (std::size_t i = first; i < last; ++i) forward += edges[i].forward;
    if (last - first == 1 || 2 * forward == last - first) continue;
    // Two of them run it the same way (unequal counts of at least two edges).
    std::size_t one = first, two = first + 1;
    for (std::size_t i = first + 1; i < last; ++i)
      if (edges[i].forward == edges[first].forward) {
        two = i;
        break;
      }
    if (edges[two].forward != edges[one].forward) one = first + 1, two = first + 2;  // the other way twice
    const Panel& a = panels[edges[one].panel];
    const Panel& b = panels[edges[two].panel];
    if (a.centroid == b.centroid) continue;  // one panel twice: the mesh checks' duplicate, named as such
    throw InputError(
        SourceLocation{mesh.source(), b.source_line, 0},
        fmt::format("panel {} (line {}) and panel {} (line {}) share an edge run in the same direction: their normals "
                    "point to opposite sides (or the surface folds onto itself); orient all panels alike (e.g. "
                    "'recalculate normals outside' in the CAD tool), or let hydra do it: 'repair: true' in the "
                    "body's mesh (`--repair` with hydra mesh-info and mesh-convert)",
                    edges[one].panel + 1, a.source_line, edges[two].panel + 1, b.source_line));
  }
  return closed;
}

}  // namespace hydra

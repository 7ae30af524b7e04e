#include "mesh/checks.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <fmt/format.h>

#include "hydra/error.hpp"

namespace hydra {

namespace {

SourceLocation where(const Mesh& mesh, const Panel& panel) {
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

}  // namespace

void check_coordinates(const Mesh& mesh, const MeshCheckOptions& options) {
  const auto& panels = mesh.panels();
  for (std::size_t i = 0; i < panels.size(); ++i)
    for (int k = 0; k < panels[i].vertex_count; ++k)
      if (!panels[i].vertices[k].allFinite())
        throw InputError(where(mesh, panels[i]),
                         panel_name(i) + " has a non-finite (NaN or infinite) vertex coordinate; fix the mesh file");
      else if (panels[i].vertices[k].cwiseAbs().maxCoeff() > options.max_coordinate)
        throw InputError(where(mesh, panels[i]),
                         fmt::format("{} has a vertex coordinate of {:.6g} m, beyond {:.6g} m from the origin; "
                                     "give the mesh in metres about the body (check its units and ULEN)",
                                     panel_name(i), panels[i].vertices[k].cwiseAbs().maxCoeff(),
                                     options.max_coordinate));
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
      throw InputError(where(mesh, panels[i]),
                       fmt::format("{} has zero area ({:.3g} m^2); remove it or fix its vertices",
                                   panel_name(i), panels[i].area));
    for (int k = 0; k < panels[i].vertex_count; ++k)
      if (panels[i].vertices[k].z() > tol)
        throw InputError(where(mesh, panels[i]),
                         fmt::format("{} has a vertex above the free surface (z = {:.6g} m); "
                                     "give only the wetted surface, z <= 0",
                                     panel_name(i), panels[i].vertices[k].z()));
  }
  // Two panels with the same centroid (a panel given twice, or two sides of
  // one surface) make the boundary-integral system singular.
  std::vector<std::size_t> order(panels.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return panels[a].centroid.x() < panels[b].centroid.x();
  });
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
    throw InputError(where(mesh, panels[second]),
                     fmt::format("{} duplicates {} (line {}): both have their centroid at ({:.6g}, {:.6g}, {:.6g}); "
                                 "remove one of them", panel_name(second), panel_name(first),
                                 panels[first].source_line, panels[second].centroid.x(),
                                 panels[second].centroid.y(), panels[second].centroid.z()));

  const double volume = enclosed_volume(mesh);
  if (volume < 0.0)
    throw InputError(SourceLocation{source},
                     fmt::format("the normals point into the body (enclosed volume {:.6g} m^3 is negative); "
                                 "order each panel's vertices anticlockwise seen from the fluid "
                                 "(reverse the vertex order)", volume));

  std::vector<std::string> warnings;
  std::size_t non_planar = 0, worst = 0;
  double worst_ratio = 0.0;
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const double ratio = panels[i].non_planarity / std::sqrt(panels[i].area);
    if (ratio > options.planarity_warning) ++non_planar;
    if (ratio > worst_ratio) worst_ratio = ratio, worst = i;
  }
  if (non_planar > 0)
    warnings.push_back(fmt::format(
        "{}: {} panels are not planar (worst: {}, line {}, off-plane distance {:.3g} x its size); "
        "results assume flat panels", source, non_planar, panel_name(worst), panels[worst].source_line,
        worst_ratio));
  return warnings;
}

}  // namespace hydra

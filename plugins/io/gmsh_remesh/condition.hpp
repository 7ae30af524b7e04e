// The gmsh_remesh plugin's conditioning pass (condition.cpp): CGAL's
// isotropic remeshing of the welded input triangles before Gmsh parametrises
// them (docs/meshing.md). The only file of the plugin that includes CGAL.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

namespace hydra_gmsh_remesh {

struct Soup {
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<int, 3>> triangles;  // consistently oriented
};

struct ConditionOptions {
  double target_edge_length = 1.0;  // [m], uniform
  unsigned iterations = 4;
  double feature_angle = 0.0;  // [deg]: a border vertex turning by more is kept; 0: none
  double plane_tol = 0.0;      // a vertex within this of z = 0 (y = 0) is on the plane
  bool cut_at_y0 = false;      // the border on y = 0 is a cut plane
};

struct ConditionStats {
  std::size_t border_edges = 0, fixed_vertices = 0;
};

// The surface remeshed with triangles of about `target_edge_length`, its
// vertices on the input surface. The border edges (the waterline, the cut)
// are constrained: split and collapsed only along themselves, their vertices
// not smoothed, so the border stays on its planes; the border's corners
// (where it leaves a plane or turns by more than feature_angle) are kept. Throws std::runtime_error when CGAL cannot.
Soup condition(const Soup& input, const ConditionOptions& options, ConditionStats& stats);

}  // namespace hydra_gmsh_remesh

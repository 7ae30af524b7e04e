#pragma once
// Mesh sanity checks with messages that say what to fix.

#include <limits>
#include <string>
#include <vector>

#include "hydra/mesh/mesh.hpp"

namespace hydra {

struct MeshCheckOptions {
  double relative_tolerance = 1e-6;  // of the characteristic length, for z > 0 and zero area
  double planarity_warning = 1e-3;   // relative non-planarity that earns a warning
  double max_coordinate = 1e6;       // [m]: farther vertices are a unit mistake, not a body
  // A body's wetted surface (a run's hull, not a lid) must be closed: it may
  // end only at the waterline z = 0, on a plane the stored panels are half
  // of (Mesh::stored_symmetry) and on the sea bed z = -sea_bed_depth (a
  // bottom-mounted body). Where it ends elsewhere its enclosed volume, and
  // the sign that tells the normals' direction, mean nothing.
  bool closed_surface = false;
  double sea_bed_depth = std::numeric_limits<double>::infinity();  // [m]
};

// Checks, in order, and throws hydra::InputError naming `mesh.source()` and the
// panel's input line for the first failure:
//   - an empty mesh,
//   - a non-finite vertex coordinate, or one beyond max_coordinate,
//   - a zero-area panel,
//   - a panel above z = 0 beyond the tolerance,
//   - two panels with the same centroid (a duplicate panel),
//   - with closed_surface, an open edge elsewhere than where the surface may
//     end (an edge no other panel shares, nor covers with several edges
//     along it as meshes with T-junctions have),
//   - normals pointing into the body (negative enclosed volume).
// Returns warnings (non-planar panels) for the caller to log.
std::vector<std::string> check_mesh(const Mesh& mesh, const MeshCheckOptions& options = {});

// The coordinate checks of check_mesh alone (finite, within max_coordinate),
// for callers that use the mesh's size before check_mesh runs.
void check_coordinates(const Mesh& mesh, const MeshCheckOptions& options = {});

}  // namespace hydra

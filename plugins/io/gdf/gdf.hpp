#pragma once
// WAMIT low-order Geometric Data File (GDF): reader and writer.
//
// Format (WAMIT User Manual v7, section 6.1, "The geometric data file"):
//   line 1   free text (title)
//   line 2   ULEN GRAV       (anything after the two numbers is a comment)
//   line 3   ISX ISY         (0 or 1: x = 0 / y = 0 is a plane of symmetry and
//                             only the half x >= 0 / y >= 0 is given)
//   line 4   NPAN            (number of panels given)
//   then NPAN panels, each 4 vertices x 3 coordinates, anticlockwise seen from
//   the fluid; a triangle repeats one vertex.
//
// Coordinates are dimensional and are returned exactly as written. ULEN is
// NOT a scale factor for them: the manual (6.1) defines it as the dimensional
// length characterising the body, i.e. the L by which WAMIT nondimensionalises
// its outputs ("Definition of quantities evaluated by WAMIT"), given in the
// same unit as the coordinates. It is therefore handed back, not applied:
// as GdfFile::ulen and as Mesh::length_scale().

#include <filesystem>
#include <string>

#include "hydra/mesh/mesh.hpp"

namespace hydra::gdf {

// Standard gravity [m/s^2], WAMIT's usual GRAV for SI input.
inline constexpr double kStandardGravity = 9.80665;

// Everything a low-order GDF holds.
struct GdfFile {
  Mesh mesh;                          // as stored (half/quarter if isx/isy), source = file path,
                                      // length_scale() = ulen
  double ulen = 1.0;                  // WAMIT length scale L for nondimensional output
  double gravity = kStandardGravity;  // GRAV, in the length unit of the file per s^2
  bool isx = false;                   // x = 0 is a plane of symmetry (also mesh.stored_symmetry())
  bool isy = false;                   // y = 0 is a plane of symmetry
  std::string header;                 // line 1, without the line end
};

// Reads a low-order GDF. Throws hydra::InputError naming the file, the line
// (and column) and what to fix, for any malformed or inconsistent content.
GdfFile read_gdf(const std::filesystem::path& file);

// Writes `mesh` as a low-order GDF, one vertex per line, with enough digits
// (17 significant) that read_gdf gives back the same doubles. ISX/ISY come
// from mesh.stored_symmetry(). An empty header writes "HydRA mesh: <source>".
// (The plugin's MeshWriter passes ulen = mesh.length_scale().)
void write_gdf(const Mesh& mesh, const std::filesystem::path& file, double ulen = 1.0,
               double gravity = kStandardGravity, std::string header = {});

}  // namespace hydra::gdf

#pragma once
// A panel mesh's quality as a panel code's user judges it: how many panels,
// how even, how slender, and how fine against the shortest wave of a run.
// `hydra mesh-info` prints it; a run warns when the waves are under-resolved.

#include <optional>
#include <string>
#include <vector>

#include "hydra/environment.hpp"
#include "hydra/mesh/mesh.hpp"

namespace hydra {

// A panel's size is its longest edge [m] (sqrt(area) would call a sliver
// small). Its aspect ratio is its longest edge over its width: for a
// triangle the shortest altitude, 2 area / longest edge, for a
// quadrilateral area / longest edge (a rectangle's shorter side); 1 for a
// square, 1.15 for an equilateral triangle, 2 for a right isosceles one.
struct MeshQuality {
  std::size_t panels = 0, quadrilaterals = 0, triangles = 0;
  double area_min = 0.0, area_mean = 0.0, area_max = 0.0;  // [m^2]
  double aspect_max = 0.0, aspect_p95 = 0.0;               // 95th percentile: the nearest rank
  double size_max = 0.0, size_mean = 0.0;                  // [m], longest edges
  // Mean size of the panels with an edge on the waterline z = 0 (0 when
  // none), and its ratio to size_mean: < 1 where the mesh is graded finer
  // at the free surface, as wave loads want.
  double size_waterline = 0.0, waterline_grading = 0.0;
};

MeshQuality mesh_quality(const Mesh& mesh);

double panel_size(const Panel& p);          // longest edge [m]
double panel_aspect_ratio(const Panel& p);  // longest edge / width

// Panels per wavelength: `wavelength` / the largest panel size.
double panels_per_wavelength(const MeshQuality& q, double wavelength);

// The shortest wavelength of `omegas` [rad/s] (0 and infinity, the limits,
// left out): 2 pi / k with k the real root of omega^2 = g k tanh(k h)
// (deep water: 2 pi g / omega^2). Infinity when there is none.
double shortest_wavelength(const std::vector<double>& omegas, const Environment& environment);

// WAMIT's and Capytaine's users' rule of thumb: 5 to 8 panels per wavelength.
inline constexpr double kMinPanelsPerWavelength = 5.0;

// The warning a run logs for body `name` when its panels per wavelength
// are fewer than kMinPanelsPerWavelength at the shortest wave; none otherwise.
std::optional<std::string> wavelength_warning(const std::string& name, const MeshQuality& q, double wavelength);

}  // namespace hydra

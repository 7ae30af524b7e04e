#include "mesh/quality.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "hydra/bem/waves.hpp"

namespace hydra {

double panel_size(const Panel& p) {
  double longest = 0.0;
  for (int k = 0; k < p.vertex_count; ++k)
    longest = std::max(longest, (p.vertices[(k + 1) % p.vertex_count] - p.vertices[k]).norm());
  return longest;
}

double panel_aspect_ratio(const Panel& p) {
  const double longest = panel_size(p);
  const double width = (p.vertex_count == 3 ? 2.0 : 1.0) * p.area / longest;
  return width > 0.0 ? longest / width : std::numeric_limits<double>::infinity();
}

MeshQuality mesh_quality(const Mesh& mesh) {
  MeshQuality q;
  q.panels = mesh.size();
  if (q.panels == 0) return q;
  const double tolerance = 1e-6 * mesh.characteristic_length();
  std::vector<double> aspects;
  aspects.reserve(q.panels);
  q.area_min = std::numeric_limits<double>::infinity();
  double area_sum = 0.0, size_sum = 0.0, waterline_sum = 0.0;
  std::size_t waterline_count = 0;
  for (const Panel& p : mesh.panels()) {
    (p.vertex_count == 4 ? q.quadrilaterals : q.triangles)++;
    q.area_min = std::min(q.area_min, p.area);
    q.area_max = std::max(q.area_max, p.area);
    area_sum += p.area;
    const double size = panel_size(p);
    q.size_max = std::max(q.size_max, size);
    size_sum += size;
    aspects.push_back(panel_aspect_ratio(p));
    bool on_waterline = false;
    for (int k = 0; k < p.vertex_count; ++k)
      on_waterline = on_waterline || (std::abs(p.vertices[k].z()) <= tolerance &&
                                      std::abs(p.vertices[(k + 1) % p.vertex_count].z()) <= tolerance);
    if (on_waterline) waterline_sum += size, ++waterline_count;
  }
  const double n = static_cast<double>(q.panels);
  q.area_mean = area_sum / n;
  q.size_mean = size_sum / n;
  std::sort(aspects.begin(), aspects.end());
  q.aspect_max = aspects.back();
  q.aspect_p95 = aspects[static_cast<std::size_t>(std::ceil(0.95 * n)) - 1];
  if (waterline_count > 0) {
    q.size_waterline = waterline_sum / static_cast<double>(waterline_count);
    q.waterline_grading = q.size_waterline / q.size_mean;
  }
  return q;
}

double panels_per_wavelength(const MeshQuality& q, double wavelength) {
  return q.size_max > 0.0 ? wavelength / q.size_max : std::numeric_limits<double>::infinity();
}

double shortest_wavelength(const std::vector<double>& omegas, const Environment& environment) {
  double shortest = std::numeric_limits<double>::infinity();
  for (double omega : omegas) {
    if (!(omega > 0.0) || !std::isfinite(omega)) continue;  // the limits have no wave to resolve
    shortest = std::min(shortest, 2.0 * std::numbers::pi / wavenumber(omega, environment));
  }
  return shortest;
}

std::optional<std::string> wavelength_warning(const std::string& name, const MeshQuality& q, double wavelength) {
  const double per = panels_per_wavelength(q, wavelength);
  if (!(per < kMinPanelsPerWavelength)) return std::nullopt;
  return fmt::format(
      "body '{}': {:.3g} panels per wavelength (the largest panel, {:.4g} m, against the shortest wavelength "
      "of the frequencies, {:.4g} m): below {:g}, the results at the highest frequencies are not resolved "
      "(the rule of thumb of WAMIT's and Capytaine's users is 5 to 8 panels per wavelength); refine the mesh "
      "or lower the highest frequency",
      name, per, q.size_max, wavelength, kMinPanelsPerWavelength);
}

}  // namespace hydra

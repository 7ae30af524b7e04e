#include "run/memory.hpp"

#include <unistd.h>

#include <algorithm>
#include <bit>
#include <fstream>
#include <string>

#include "hydra/mesh/mesh.hpp"

namespace hydra {

FrequencySize frequency_size(int hull_panels, int lid_panels, const Symmetry& planes, bool velocities) {
  const double complex_bytes = 16.0, real_bytes = 8.0, margin = 1.25;
  const int unknowns = hull_panels + lid_panels;
  const int classes = 1 << std::popcount(static_cast<unsigned>(reflection_mask(planes)));
  const double m = (unknowns + classes - 1) / classes, hull = (hull_panels + classes - 1) / classes;
  const double matrices = classes * m * m * (velocities ? 3.0 : 2.0) + 0.5 * m * m;
  const double rankine = classes * (m * m + m * hull + (velocities ? hull * m : 0.0));
  return {static_cast<int>(m), margin * complex_bytes * matrices, real_bytes * rankine};
}

double available_memory_bytes() {
  double available = static_cast<double>(sysconf(_SC_AVPHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGESIZE));
  std::ifstream meminfo("/proc/meminfo");
  for (std::string line; std::getline(meminfo, line);)
    if (line.rfind("MemAvailable:", 0) == 0) available = 1024.0 * std::stod(line.substr(13));
  std::ifstream max("/sys/fs/cgroup/memory.max"), current("/sys/fs/cgroup/memory.current");
  std::string limit;
  double used = 0.0;
  if (max >> limit && limit != "max" && current >> used) available = std::min(available, std::stod(limit) - used);
  return std::max(available, 0.0);
}

}  // namespace hydra

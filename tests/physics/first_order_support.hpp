#pragma once
// Shared set-up of the first-order physics tests: meshes from the primitives
// plugin, the deep_water Green function, the solver.
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include <gtest/gtest.h>

#include "../unit/test_support.hpp"
#include "bem/solver.hpp"
#include "hydra/greens/green_function.hpp"
#include "hydra/testing/meshes.hpp"

namespace hydra::test {

using hydra::testing::generate_mesh;

inline std::shared_ptr<GreenFunction> deep_water() {
  auto& r = shipped_plugins();
  const auto& p = r.get("deep_water", PluginKind::green);
  return r.create_as<GreenFunction>(p, ParamSet::defaults(p.descriptor.params));
}

inline Environment water() {
  Environment e;
  e.rho = 1000.0;
  e.g = 9.81;
  return e;
}

inline SolverBody body(const std::string& name, Mesh mesh, const Vec3& reference = Vec3::Zero()) {
  return SolverBody{name, std::move(mesh), reference, false, {}};
}

// Hulme (1982) table from tests/data/reference: mode -> (ka, A_nd, B_nd) rows.
struct HulmeRow {
  double ka, added_mass, damping;  // B may be NaN where the table has none
};

inline std::map<std::string, std::vector<HulmeRow>> hulme_table() {
  std::map<std::string, std::vector<HulmeRow>> table;
  std::ifstream in(HYDRA_REFERENCE_DATA "/hulme_hemisphere/hulme_hemisphere.csv");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("mode,", 0) == 0) continue;
    std::stringstream s(line);
    std::string mode, ka, a, b;
    std::getline(s, mode, ','), std::getline(s, ka, ','), std::getline(s, a, ','), std::getline(s, b, ',');
    if (ka == "inf") continue;
    table[mode].push_back({std::stod(ka), std::stod(a), b == "NA" ? NAN : std::stod(b)});
  }
  return table;
}

}  // namespace hydra::test

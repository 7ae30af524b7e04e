#pragma once
// Meshes for tests: from a generator of an I/O plugin (the primitives
// plugin's hemisphere, cylinder, barge, ...: `hydra describe primitives`),
// or a box built here, independently of any plugin.
#include <string>

#include "hydra/mesh/mesh.hpp"
#include "hydra/testing/plugins.hpp"

namespace hydra::testing {

// generator's defaults overridden by `values`, e.g.
// generate_mesh("cylinder", {{"radius", 1.0}, {"draft", 2.0}, {"panels", 600LL}}).
Mesh generate_mesh(const std::string& generator, const ParamValues& values = {},
                   const PluginDirectories& dirs = plugin_directories());

// The floating hemisphere of radius `radius` [m], centre on z = 0, about
// `panels` panels (primitives plugin).
Mesh hemisphere_mesh(double radius, long long panels, const PluginDirectories& dirs = plugin_directories());

// The box -L/2..L/2 x -B/2..B/2 x -T..0 with n x n panels per face, open at
// z = 0 (the wetted surface), normals out of the box; y_min_fraction > 0
// keeps y >= -B/2 + y_min_fraction B only (0.5: the half y >= 0, without a
// face at y = 0).
Mesh box_mesh(double length, double beam, double draft, int n, double y_min_fraction = 0.0);

}  // namespace hydra::testing

#include "hydra/testing/meshes.hpp"

#include <array>
#include <utility>
#include <vector>

#include "internal.hpp"

namespace hydra::testing {

Mesh generate_mesh(const std::string& generator, const ParamValues& values, const PluginDirectories& dirs) {
  const PluginRegistry& registry = registry_of(dirs);
  const LoadedPlugin& plugin = registry.generator(generator);
  ParamSet params = ParamSet::defaults(std::get<GeneratorSpec>(plugin.descriptor.spec).params);
  for (const auto& [k, v] : values) params.set(k, v);
  return registry.create_as<MeshGenerator>(plugin, ParamSet{})->generate(params);
}

Mesh hemisphere_mesh(double radius, long long panels, const PluginDirectories& dirs) {
  return generate_mesh("hemisphere", {{"radius", radius}, {"panels", panels}}, dirs);
}

Mesh box_mesh(double L, double B, double T, int n, double y_min_fraction) {
  const Vec3 lo(-L / 2, -B / 2 + y_min_fraction * B, -T), hi(L / 2, B / 2, 0.0);
  const Vec3 centre = 0.5 * (lo + hi);
  std::vector<std::array<Vec3, 4>> quads;
  // Face with fixed coordinate `axis` at `value`, spanned by axes u, v.
  auto face = [&](int axis, double value) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        std::array<Vec3, 4> q;
        const double us[2] = {lo[u] + (hi[u] - lo[u]) * i / n, lo[u] + (hi[u] - lo[u]) * (i + 1) / n};
        const double vs[2] = {lo[v] + (hi[v] - lo[v]) * j / n, lo[v] + (hi[v] - lo[v]) * (j + 1) / n};
        const int order[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        for (int k = 0; k < 4; ++k) {
          q[k][axis] = value;
          q[k][u] = us[order[k][0]];
          q[k][v] = vs[order[k][1]];
        }
        // Orient the normal out of the box (into the fluid).
        const Vec3 nrm = (q[2] - q[0]).cross(q[3] - q[1]);
        const Vec3 c = 0.25 * (q[0] + q[1] + q[2] + q[3]);
        if (nrm.dot(c - centre) < 0) std::swap(q[1], q[3]);
        quads.push_back(q);
      }
  };
  face(0, lo.x());
  face(0, hi.x());
  if (y_min_fraction == 0.0) face(1, lo.y());  // a half box (y >= 0) has no face at y = 0
  face(1, hi.y());
  face(2, lo.z());
  return Mesh::from_quads(quads);
}

}  // namespace hydra::testing

// Per-frequency assembly time of finite_depth vs deep_water on a hemisphere
// (bench_first_order's set-up): bench_finite_depth PANELS DEPTH [THREADS]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "bem/solver.hpp"
#include "hydra/io/mesh_io.hpp"
#include "plugin/registry.hpp"

int main(int argc, char** argv) {
  if (argc < 3) return std::fprintf(stderr, "usage: bench_finite_depth PANELS DEPTH\n"), 2;
  hydra::PluginRegistry registry;
  registry.add_search_path(HYDRA_PLUGIN_DIR);
  registry.load_all();
  const auto& gen = registry.generator("hemisphere");
  hydra::ParamSet params = hydra::ParamSet::defaults(std::get<hydra::GeneratorSpec>(gen.descriptor.spec).params);
  params.set("panels", std::atoll(argv[1]));
  const hydra::Mesh mesh = registry.create_as<hydra::MeshGenerator>(gen, {})->generate(params);
  for (const std::string name : {"deep_water", "finite_depth"}) {
    const auto& p = registry.get(name, hydra::PluginKind::green);
    hydra::Environment env;
    if (name == "finite_depth") env.depth = std::atof(argv[2]);
    const hydra::FirstOrderSolver solver(
        {hydra::SolverBody{"hemi", mesh, hydra::Vec3::Zero(), false, {}}}, env,
        registry.create_as<hydra::GreenFunction>(p, hydra::ParamSet::defaults(p.descriptor.params)));
    double best = 1e300, total = 1e300;
    for (int r = 0; r < 3; ++r) {
      const double omega = std::sqrt(9.81) * (1.0 + 0.01 * r);  // a new frequency each time (tables rebuilt)
      const auto t0 = std::chrono::steady_clock::now();
      const auto sol = solver.solve(omega, {0.0});
      total = std::min(total, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      best = std::min(best, hydra::FirstOrderAccess::timings(sol).assembly);
    }
    std::printf("%-12s panels %zu: rankine (once) %.3f s, per frequency: assembly %.3f s, total %.3f s\n", name.c_str(),
                mesh.size(), solver.rankine_assembly_seconds(), best, total);
  }
}

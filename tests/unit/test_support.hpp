#pragma once
// Helpers shared by the core tests.
#include <string>

#include <gtest/gtest.h>

#include "hydra/error.hpp"
#include "hydra/io/mesh_io.hpp"
#include "plugin/registry.hpp"

namespace hydra::test {

// A registry holding the shipped plugins (those next to the hydra executable).
inline PluginRegistry& shipped_plugins() {
  static PluginRegistry* registry = [] {
    auto* r = new PluginRegistry();  // lives for the whole test run
    r->add_search_path(HYDRA_PLUGIN_DIR);
    r->load_all();
    return r;
  }();
  return *registry;
}

// A mesh from the primitives plugin, e.g. generate("hemisphere", {{"radius", 1.0}, {"panels", 1024LL}}).
inline Mesh generate(const std::string& generator, const std::vector<std::pair<std::string, ParamValue>>& values) {
  auto& registry = shipped_plugins();
  const LoadedPlugin& plugin = registry.generator(generator);
  ParamSet params = ParamSet::defaults(std::get<GeneratorSpec>(plugin.descriptor.spec).params);
  for (const auto& [k, v] : values) params.set(k, v);
  return registry.create_as<MeshGenerator>(plugin, ParamSet{})->generate(params);
}

// Runs `f`, expecting an InputError whose message contains every fragment.
template <class F>
void expect_input_error(F&& f, const std::vector<std::string>& fragments) {
  try {
    f();
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    for (const auto& frag : fragments)
      EXPECT_NE(std::string(e.what()).find(frag), std::string::npos) << "'" << frag << "' not in: " << e.what();
  }
}

}  // namespace hydra::test

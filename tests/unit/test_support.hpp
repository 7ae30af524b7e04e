#pragma once
// The core tests' registry of the shipped plugins (core/src/plugin/registry.hpp:
// core-internal, so not in hydra::testing, whose headers are SDK only).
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
}  // namespace hydra::test

#pragma once
// Shared by the sources of hydra::testing (not installed).
#include "hydra/testing/plugins.hpp"
#include "plugin/registry.hpp"

namespace hydra::testing {

// The loaded registry of `dirs` (plugins.cpp).
const PluginRegistry& registry_of(const PluginDirectories& dirs);

}  // namespace hydra::testing

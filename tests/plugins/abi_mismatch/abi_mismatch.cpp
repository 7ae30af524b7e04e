// A plugin that claims another plugin ABI: the loader must refuse it before
// calling anything else in it. It exports the entry points by hand, as a
// plugin built against another core version would.
#include <boost/config.hpp>

#include "hydra/plugin/plugin.hpp"

extern "C" BOOST_SYMBOL_EXPORT int hydra_plugin_abi_version() { return hydra::kAbiVersion + 1; }
extern "C" BOOST_SYMBOL_EXPORT const std::vector<hydra::PluginEntry>* hydra_plugin_entries() {
  __builtin_trap();  // must never be called
}

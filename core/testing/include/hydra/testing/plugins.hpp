#pragma once
// Plugins for tests, by name, loaded through HydRA's plugin registry as the
// hydra executable loads them (the ABI check, one library per plugin name).
//
// Where from: the directories `dirs`, by default plugin_directories(): the
// directory the test's plugin was built in (HYDRA_PLUGIN_DIR, defined by
// hydra_add_plugin(... TESTS ...)), then HydRA's own plugin folder
// (hydra_plugin_directory()). Every libhydra_plugin_*.so of those
// directories is loaded once per process and list of directories, and stays
// loaded until the process exits; the objects made keep their library.
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "hydra/drift/drift_method.hpp"
#include "hydra/greens/green_function.hpp"
#include "hydra/io/mesh_io.hpp"
#include "hydra/io/result_io.hpp"
#include "hydra/plugin/plugin.hpp"

namespace hydra::testing {

using PluginDirectories = std::vector<std::filesystem::path>;
// Parameter values by name, e.g. {{"radius", 1.0}, {"panels", 512LL}}.
using ParamValues = std::vector<std::pair<std::string, ParamValue>>;

// HydRA's shipped plugins: in its build tree bin/ (next to the hydra
// executable and this library), installed <prefix>/lib/hydra/plugins.
std::filesystem::path hydra_plugin_directory();

// The test's plugin directory (HYDRA_PLUGIN_DIR), then HydRA's.
inline PluginDirectories plugin_directories() {
  PluginDirectories dirs;
#ifdef HYDRA_PLUGIN_DIR
  dirs.emplace_back(HYDRA_PLUGIN_DIR);
#endif
  dirs.push_back(hydra_plugin_directory());
  return dirs;
}

// The descriptor of plugin `name`, and the library it was loaded from
// (an InputError naming the nearest name when there is none).
const PluginDescriptor& plugin_descriptor(const std::string& name,
                                          const PluginDirectories& dirs = plugin_directories());
std::filesystem::path plugin_library(const std::string& name, const PluginDirectories& dirs = plugin_directories());

// Plugin `name`'s parameter defaults, then `values`.
ParamSet plugin_params(const std::string& name, const ParamValues& values = {},
                       const PluginDirectories& dirs = plugin_directories());

// A new object of plugin `name`'s first entry, which must be of `kind` (an
// InputError otherwise), made with `params` as given (no defaults filled in).
std::shared_ptr<Plugin> create_plugin(const std::string& name, PluginKind kind, const ParamSet& params,
                                      const PluginDirectories& dirs = plugin_directories());

// Typed: the kind's interface, made with the defaults overridden by `values`.
std::shared_ptr<GreenFunction> green_function(const std::string& name, const ParamValues& values = {},
                                              const PluginDirectories& dirs = plugin_directories());
std::shared_ptr<DriftMethod> drift_method(const std::string& name, const ParamValues& values = {},
                                          const PluginDirectories& dirs = plugin_directories());
// The I/O entries by role and format (or generator) name, as the run finds
// them (whichever plugin provides them): a result writer made with its
// plugin's defaults overridden by `values`, the others without parameters.
std::shared_ptr<ResultWriter> result_writer(const std::string& format, const ParamValues& values = {},
                                            const PluginDirectories& dirs = plugin_directories());
std::shared_ptr<ResultReader> result_reader(const std::string& format,
                                            const PluginDirectories& dirs = plugin_directories());
std::shared_ptr<MeshWriter> mesh_writer(const std::string& format,
                                        const PluginDirectories& dirs = plugin_directories());

}  // namespace hydra::testing

#include "hydra/testing/plugins.hpp"

#include <map>
#include <mutex>
#include <system_error>

#include <boost/dll/runtime_symbol_info.hpp>

#include "internal.hpp"
#include "plugin/registry.hpp"

#ifndef HYDRA_TESTING_PLUGIN_DIR_FROM_LIB
#define HYDRA_TESTING_PLUGIN_DIR_FROM_LIB "hydra/plugins"
#endif

namespace fs = std::filesystem;

namespace hydra::testing {

namespace {

// One registry per list of directories, loaded once and kept for the whole
// process (objects made from it may live in static fixtures to the end).
PluginRegistry& registry_for(const PluginDirectories& dirs) {
  static std::mutex mutex;
  static auto* registries = new std::map<PluginDirectories, std::unique_ptr<PluginRegistry>>();
  std::lock_guard lock(mutex);
  auto& slot = (*registries)[dirs];
  if (!slot) {
    auto registry = std::make_unique<PluginRegistry>();
    for (const auto& d : dirs) registry->add_search_path(d);
    registry->load_all();
    slot = std::move(registry);
  }
  return *slot;
}

template <class Interface>
std::shared_ptr<Interface> create_typed(const std::string& name, PluginKind kind, const ParamValues& values,
                                        const PluginDirectories& dirs) {
  const PluginRegistry& registry = registry_for(dirs);
  const LoadedPlugin& plugin = registry.get(name, kind);
  return registry.create_as<Interface>(plugin, plugin_params(name, values, dirs));
}

}  // namespace

fs::path hydra_plugin_directory() {
  // This library's folder: build/bin in HydRA's build tree (the plugins
  // beside it), <prefix>/lib when installed (the plugins in lib/hydra/plugins).
  const fs::path here = boost::dll::this_line_location().parent_path();
  const fs::path installed = (here / HYDRA_TESTING_PLUGIN_DIR_FROM_LIB).lexically_normal();
  std::error_code ec;
  return fs::is_directory(installed, ec) ? installed : here;
}

const PluginDescriptor& plugin_descriptor(const std::string& name, const PluginDirectories& dirs) {
  return registry_for(dirs).get(name).descriptor;
}

fs::path plugin_library(const std::string& name, const PluginDirectories& dirs) {
  return registry_for(dirs).get(name).library;
}

ParamSet plugin_params(const std::string& name, const ParamValues& values, const PluginDirectories& dirs) {
  ParamSet params = ParamSet::defaults(plugin_descriptor(name, dirs).params);
  for (const auto& [k, v] : values) params.set(k, v);
  return params;
}

std::shared_ptr<Plugin> create_plugin(const std::string& name, PluginKind kind, const ParamSet& params,
                                      const PluginDirectories& dirs) {
  const PluginRegistry& registry = registry_for(dirs);
  return registry.create(registry.get(name, kind), params);
}

std::shared_ptr<GreenFunction> green_function(const std::string& name, const ParamValues& values,
                                              const PluginDirectories& dirs) {
  return create_typed<GreenFunction>(name, PluginKind::green, values, dirs);
}

std::shared_ptr<DriftMethod> drift_method(const std::string& name, const ParamValues& values,
                                          const PluginDirectories& dirs) {
  return create_typed<DriftMethod>(name, PluginKind::drift, values, dirs);
}

std::shared_ptr<ResultWriter> result_writer(const std::string& format, const ParamValues& values,
                                            const PluginDirectories& dirs) {
  const PluginRegistry& registry = registry_for(dirs);
  const LoadedPlugin& plugin = registry.result_format(format);
  ParamSet params = ParamSet::defaults(plugin.descriptor.params);
  for (const auto& [k, v] : values) params.set(k, v);
  return registry.create_as<ResultWriter>(plugin, params);
}

std::shared_ptr<ResultReader> result_reader(const std::string& format, const PluginDirectories& dirs) {
  const PluginRegistry& registry = registry_for(dirs);
  return registry.create_as<ResultReader>(registry.result_reader(format), ParamSet{});
}

std::shared_ptr<MeshWriter> mesh_writer(const std::string& format, const PluginDirectories& dirs) {
  const PluginRegistry& registry = registry_for(dirs);
  return registry.create_as<MeshWriter>(registry.mesh_writer(format), ParamSet{});
}

// For mesh_reader.cpp and meshes.cpp: the registry of `dirs`.
const PluginRegistry& registry_of(const PluginDirectories& dirs) { return registry_for(dirs); }

}  // namespace hydra::testing

#pragma once
// Finds, loads and instantiates plugins (Boost.DLL).
//
// Search order (docs/plugins.md): the directory of the hydra executable (and,
// installed, its ../lib/hydra/plugins), then each entry of HYDRA_PLUGIN_PATH (colon separated), then the config's
// plugins.paths. Every file named libhydra_plugin_*.so in those directories is
// loaded. A library stays loaded as long as the registry or any object
// created from it lives.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "hydra/plugin/descriptor.hpp"
#include "hydra/plugin/params.hpp"
#include "hydra/plugin/plugin.hpp"

namespace boost::dll {
class shared_library;
}

namespace hydra {

struct LoadedPlugin {
  PluginDescriptor descriptor;
  std::filesystem::path library;
  std::shared_ptr<boost::dll::shared_library> handle;
  Plugin* (*create)(const ParamSet*) = nullptr;
};

class PluginRegistry {
 public:
  PluginRegistry();
  ~PluginRegistry();
  PluginRegistry(const PluginRegistry&) = delete;
  PluginRegistry& operator=(const PluginRegistry&) = delete;

  // Adds a directory to search (ignored if already present). Call before load_all().
  void add_search_path(const std::filesystem::path& directory);
  // The default search path: the executable's directory, ../lib/hydra/plugins from it if it exists, then HYDRA_PLUGIN_PATH.
  void add_default_search_paths();
  const std::vector<std::filesystem::path>& search_paths() const { return search_paths_; }

  // Loads every plugin library found in the search path (idempotent per file).
  // Throws InputError naming the library for an ABI mismatch, a missing entry
  // symbol, a library that cannot be opened, or a plugin name seen twice.
  void load_all();
  // Loads one library file (same checks).
  void load_library(const std::filesystem::path& file);

  const std::vector<LoadedPlugin>& plugins() const { return plugins_; }

  // The plugin called `name`; InputError suggesting the nearest name otherwise.
  // `kind`, if given, must match.
  const LoadedPlugin& get(const std::string& name) const;
  const LoadedPlugin& get(const std::string& name, PluginKind kind) const;
  const LoadedPlugin* find(const std::string& name) const;

  // I/O plugin offering a mesh format (by name), a file extension, a generator
  // or a result format; InputError listing what exists otherwise.
  const LoadedPlugin& mesh_format(const std::string& format) const;
  const LoadedPlugin& mesh_format_for_extension(const std::string& extension) const;
  const LoadedPlugin& generator(const std::string& name) const;
  const LoadedPlugin& result_format(const std::string& format) const;
  const LoadedPlugin& result_reader(const std::string& format) const;

  // Creates the plugin's object. The returned pointer keeps the library loaded.
  std::shared_ptr<Plugin> create(const LoadedPlugin& plugin, const ParamSet& params) const;

  template <class Interface>
  std::shared_ptr<Interface> create_as(const LoadedPlugin& plugin, const ParamSet& params) const {
    auto object = create(plugin, params);
    auto typed = std::dynamic_pointer_cast<Interface>(object);
    if (!typed) throw_wrong_interface(plugin);
    return typed;
  }

 private:
  [[noreturn]] static void throw_wrong_interface(const LoadedPlugin& plugin);
  std::vector<std::filesystem::path> search_paths_;
  std::vector<std::filesystem::path> loaded_files_;
  std::vector<LoadedPlugin> plugins_;
};

}  // namespace hydra

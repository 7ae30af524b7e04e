#pragma once
// Finds, loads and instantiates plugins (Boost.DLL).
//
// Search order (docs/plugins.md): the directory of the hydra executable (and,
// installed, its ../lib/hydra/plugins), then each entry of HYDRA_PLUGIN_PATH (colon separated), then the config's
// plugins.paths. Every file named libhydra_plugin_*.so in those directories is
// loaded. A library stays loaded as long as the registry or any object
// created from it lives.
//
// The registry holds the libraries' entries (plugin.hpp), keyed by their role
// and their name in it (descriptor.hpp: entry_name): one lookup per role.

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "hydra/plugin/descriptor.hpp"
#include "hydra/plugin/params.hpp"
#include "hydra/plugin/plugin.hpp"

namespace boost::dll {
class shared_library;
}

namespace hydra {

// One entry of a loaded plugin library.
struct LoadedPlugin {
  PluginDescriptor descriptor;
  std::filesystem::path library;
  // Declared before `create`, so destroyed after it: create's code is the library's.
  std::shared_ptr<boost::dll::shared_library> handle;
  std::function<Plugin*(const ParamSet&)> create;
};

class PluginRegistry {
 public:
  PluginRegistry();
  ~PluginRegistry();
  PluginRegistry(const PluginRegistry&) = delete;
  PluginRegistry& operator=(const PluginRegistry&) = delete;

  // Adds a directory to search (ignored if already present). Call before load_all().
  void add_search_path(const std::filesystem::path& directory);
  // The default search path: the executable's directory, ../lib/hydra/plugins from it if it exists, then
  // HYDRA_PLUGIN_PATH.
  void add_default_search_paths();
  const std::vector<std::filesystem::path>& search_paths() const { return search_paths_; }

  // Loads every plugin library found in the search path (idempotent per file).
  // Throws InputError naming the library for an ABI or build mismatch, a
  // missing entry symbol, a library that cannot be opened or has no entries,
  // a plugin name seen in another library, or an entry whose role and name
  // another entry has.
  void load_all();
  // Loads one library file (same checks).
  void load_library(const std::filesystem::path& file);

  // Every entry, by library in load order, each library's in its own order.
  const std::vector<LoadedPlugin>& plugins() const { return plugins_; }

  // The first entry of the plugin called `name` (of `kind`, if given);
  // InputError suggesting the nearest name otherwise.
  const LoadedPlugin& get(const std::string& name) const;
  const LoadedPlugin& get(const std::string& name, PluginKind kind) const;
  const LoadedPlugin* find(const std::string& name) const;
  // The entries of plugin `name` in `role`, in its order.
  std::vector<const LoadedPlugin*> entries(const std::string& name, PluginRole role) const;

  // The entry of `role` named `name` (descriptor.hpp: entry_name); an
  // InputError otherwise, naming the entries of that name in other roles
  // and the names the role has.
  const LoadedPlugin& entry(PluginRole role, const std::string& name) const;

  // The I/O entries by role: a mesh reader of a format (by its name or a
  // file extension), a mesh writer likewise, a generator, a remesher by
  // its tool (config: mesh.remesh.tool), a result writer of an output
  // format, a result reader.
  const LoadedPlugin& mesh_format(const std::string& format) const;
  const LoadedPlugin& mesh_format_for_extension(const std::string& extension) const;
  const LoadedPlugin& mesh_writer(const std::string& format) const;
  const LoadedPlugin& mesh_writer_for_extension(const std::string& extension) const;
  const LoadedPlugin& generator(const std::string& name) const;
  const LoadedPlugin& remesher(const std::string& tool) const;
  const LoadedPlugin& result_format(const std::string& format) const;
  const LoadedPlugin& result_reader(const std::string& format) const;

  // Creates the entry's object. The returned pointer keeps the library loaded.
  std::shared_ptr<Plugin> create(const LoadedPlugin& plugin, const ParamSet& params) const;

  // Creates the entry's object as `Interface`: an InputError, before making
  // anything, if the entry is of another role.
  template <class Interface>
  std::shared_ptr<Interface> create_as(const LoadedPlugin& plugin, const ParamSet& params) const {
    if constexpr (requires { Interface::kRole; })
      if (plugin.descriptor.role != Interface::kRole) throw_wrong_role(plugin, Interface::kRole);
    auto object = create(plugin, params);
    auto typed = std::dynamic_pointer_cast<Interface>(object);
    if (!typed) throw_wrong_interface(plugin);
    return typed;
  }

 private:
  using Key = std::pair<PluginRole, std::string>;
  [[noreturn]] static void throw_wrong_role(const LoadedPlugin& plugin, PluginRole asked);
  [[noreturn]] static void throw_wrong_interface(const LoadedPlugin& plugin);
  void check_new(const std::vector<LoadedPlugin>& entries) const;
  const LoadedPlugin& by_extension(PluginRole role, const std::string& extension) const;
  [[noreturn]] void throw_not_provided(PluginRole role, const std::string& what, const std::string& name,
                                       const std::function<bool(const LoadedPlugin&)>& matches,
                                       std::vector<std::string> known) const;

  std::vector<std::filesystem::path> search_paths_;
  std::vector<std::filesystem::path> loaded_files_;
  std::vector<LoadedPlugin> plugins_;
  std::map<Key, std::size_t> index_;  // (role, entry name) -> plugins_ index
};

}  // namespace hydra

#include "plugin/registry.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <sstream>

#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>
#include <fmt/format.h>

#include "hydra/error.hpp"
#include "hydra/plugin/build_fingerprint.hpp"
#include "hydra/util/suggest.hpp"

namespace fs = std::filesystem;

namespace hydra {

namespace {

bool is_plugin_file(const fs::path& p) {
  const std::string name = p.filename().string();
  return name.rfind("libhydra_plugin_", 0) == 0 && p.extension() == ".so";
}

std::vector<std::string> names_of(const std::vector<LoadedPlugin>& plugins) {
  std::vector<std::string> names;
  for (const auto& p : plugins) names.push_back(p.descriptor.name);
  return names;
}

[[noreturn]] void throw_plugin_error(const fs::path& library, const std::string& what) {
  throw InputError(SourceLocation{library.string()}, what);
}

[[noreturn]] void throw_missing_symbol(const fs::path& library, const char* symbol) {
  throw_plugin_error(library, std::string("not a HydRA plugin: entry symbol '") + symbol +
                                  "' is missing; a plugin must use HYDRA_PLUGIN(describe, create)");
}

// The first difference between a plugin's build and core's, named with both values.
std::optional<std::string> build_mismatch(const BuildFingerprint& plugin, const BuildFingerprint& core) {
  const auto text = [](const char (&s)[32]) { return std::string(s, strnlen(s, sizeof s)); };
  const auto differs = [](const std::string& what, const std::string& p, const std::string& c) {
    return "plugin was built with " + what + " " + p + " but this hydra with " + c;
  };
  if (text(plugin.compiler) != text(core.compiler))
    return differs("compiler", text(plugin.compiler), text(core.compiler));
  if (text(plugin.standard_library) != text(core.standard_library))
    return differs("standard library", text(plugin.standard_library), text(core.standard_library));
  const auto eigen = [](const BuildFingerprint& f) {
    return fmt::format("{}.{}.{}", f.eigen_version[0], f.eigen_version[1], f.eigen_version[2]);
  };
  if (eigen(plugin) != eigen(core)) return differs("Eigen", eigen(plugin), eigen(core));
  if (plugin.eigen_max_align_bytes != core.eigen_max_align_bytes)
    return differs("EIGEN_MAX_ALIGN_BYTES =", std::to_string(plugin.eigen_max_align_bytes),
                   std::to_string(core.eigen_max_align_bytes) + " (-march or Eigen alignment flags differ)");
  if (plugin.ndebug != core.ndebug) {
    const auto mode = [](int ndebug) { return std::string(ndebug ? "NDEBUG defined" : "NDEBUG undefined"); };
    return "plugin was built with " + mode(plugin.ndebug) + " but this hydra with " + mode(core.ndebug) +
           " (a Debug plugin for a Release core, or the reverse)";
  }
  return std::nullopt;
}

}  // namespace

PluginRegistry::PluginRegistry() = default;
PluginRegistry::~PluginRegistry() = default;

void PluginRegistry::add_search_path(const fs::path& directory) {
  std::error_code ec;
  fs::path p = fs::weakly_canonical(directory, ec);
  if (ec) p = directory;
  if (std::find(search_paths_.begin(), search_paths_.end(), p) == search_paths_.end())
    search_paths_.push_back(p);
}

#ifndef HYDRA_INSTALLED_PLUGIN_DIR_FROM_EXE
#define HYDRA_INSTALLED_PLUGIN_DIR_FROM_EXE "../lib/hydra/plugins"
#endif

void PluginRegistry::add_default_search_paths() {
  const fs::path exe_dir = boost::dll::program_location().parent_path();
  add_search_path(exe_dir);
  // An installed hydra (cmake --install, the .deb): bin/hydra finds the
  // plugins in lib/hydra/plugins (CMakeLists.txt); absent in the build tree,
  // where they sit next to the executable, and then not searched.
  std::error_code ec;
  const fs::path installed = exe_dir / HYDRA_INSTALLED_PLUGIN_DIR_FROM_EXE;
  if (fs::is_directory(installed, ec)) add_search_path(installed);
  if (const char* env = std::getenv("HYDRA_PLUGIN_PATH")) {
    std::stringstream list(env);
    std::string entry;
    while (std::getline(list, entry, ':'))
      if (!entry.empty()) add_search_path(entry);
  }
}

void PluginRegistry::load_all() {
  for (const auto& dir : search_paths_) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;  // a missing directory in a path list is not an error
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(dir, ec))
      if (entry.is_regular_file() && is_plugin_file(entry.path())) files.push_back(entry.path());
    std::sort(files.begin(), files.end());  // deterministic order, hence deterministic errors
    for (const auto& f : files) load_library(f);
  }
}

void PluginRegistry::load_library(const fs::path& file) {
  const fs::path path = fs::weakly_canonical(file);
  if (std::find(loaded_files_.begin(), loaded_files_.end(), path) != loaded_files_.end()) return;

  auto lib = std::make_shared<boost::dll::shared_library>();
  boost::dll::fs::error_code ec;
  lib->load(path, ec, boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local);
  if (ec) throw_plugin_error(path, "cannot load plugin library (" + ec.message() +
                                       "); rebuild it or remove it from the plugin path");
  // The ABI version is read before any C++ type crosses the boundary.
  if (!lib->has(HYDRA_PLUGIN_ABI_SYMBOL)) throw_missing_symbol(path, HYDRA_PLUGIN_ABI_SYMBOL);
  const int abi = lib->get<int()>(HYDRA_PLUGIN_ABI_SYMBOL)();
  if (abi != kAbiVersion)
    throw_plugin_error(path, "plugin was built against HydRA plugin ABI " + std::to_string(abi) +
                                 " but this hydra has ABI " + std::to_string(kAbiVersion) +
                                 "; rebuild the plugin against this version of core");
  for (const char* symbol : {HYDRA_PLUGIN_BUILD_SYMBOL, HYDRA_PLUGIN_DESCRIPTOR_SYMBOL, HYDRA_PLUGIN_CREATE_SYMBOL})
    if (!lib->has(symbol)) throw_missing_symbol(path, symbol);
  // Then the build (a plain struct), before the descriptor's C++ types.
  static constexpr BuildFingerprint core_build = build_fingerprint();
  if (const auto what = build_mismatch(*lib->get<const BuildFingerprint*()>(HYDRA_PLUGIN_BUILD_SYMBOL)(), core_build))
    throw_plugin_error(path, *what + "; rebuild the plugin with the compiler, Eigen and flags this hydra was built with");

  LoadedPlugin plugin;
  plugin.descriptor = *lib->get<const PluginDescriptor*()>(HYDRA_PLUGIN_DESCRIPTOR_SYMBOL)();
  plugin.library = path;
  plugin.create = &lib->get<Plugin*(const ParamSet*)>(HYDRA_PLUGIN_CREATE_SYMBOL);
  plugin.handle = lib;
  if (const LoadedPlugin* other = find(plugin.descriptor.name))
    throw_plugin_error(path, "a plugin named '" + plugin.descriptor.name + "' is already loaded from " +
                                 other->library.string() + "; remove one of the two from the plugin path");
  loaded_files_.push_back(path);
  plugins_.push_back(std::move(plugin));
}

const LoadedPlugin* PluginRegistry::find(const std::string& name) const {
  for (const auto& p : plugins_)
    if (p.descriptor.name == name) return &p;
  return nullptr;
}

const LoadedPlugin& PluginRegistry::get(const std::string& name) const {
  if (const LoadedPlugin* p = find(name)) return *p;
  throw InputError("unknown plugin '" + name + "'" + suggestion_suffix(name, names_of(plugins_)) +
                   " (`hydra plugins` lists them; HYDRA_PLUGIN_PATH adds directories)");
}

const LoadedPlugin& PluginRegistry::get(const std::string& name, PluginKind kind) const {
  std::vector<std::string> of_kind;
  for (const auto& p : plugins_)
    if (p.descriptor.kind == kind) of_kind.push_back(p.descriptor.name);
  const LoadedPlugin* p = find(name);
  if (p && p->descriptor.kind == kind) return *p;
  if (p)
    throw InputError("plugin '" + name + "' is a " + to_string(p->descriptor.kind) +
                     " plugin, not a " + to_string(kind) + " plugin" +
                     suggestion_suffix(name, of_kind));
  throw InputError("unknown " + std::string(to_string(kind)) + " plugin '" + name + "'" +
                   suggestion_suffix(name, of_kind) +
                   " (`hydra plugins` lists them; HYDRA_PLUGIN_PATH adds directories)");
}

namespace {

template <class Match, class Names>
const LoadedPlugin& find_io(const std::vector<LoadedPlugin>& plugins, const std::string& what,
                            const std::string& key, Match match, Names names) {
  std::vector<std::string> known;
  for (const auto& p : plugins) {
    if (p.descriptor.kind != PluginKind::io) continue;
    if (match(p.descriptor)) return p;
    for (auto& n : names(p.descriptor)) known.push_back(n);
  }
  throw InputError("no I/O plugin provides " + what + " '" + key + "'" + suggestion_suffix(key, known));
}

}  // namespace

const LoadedPlugin& PluginRegistry::mesh_format(const std::string& format) const {
  return find_io(
      plugins_, "the mesh format", format,
      [&](const PluginDescriptor& d) {
        return std::any_of(d.mesh_formats.begin(), d.mesh_formats.end(),
                           [&](const MeshFormatSpec& f) { return f.name == format; });
      },
      [](const PluginDescriptor& d) {
        std::vector<std::string> n;
        for (const auto& f : d.mesh_formats) n.push_back(f.name);
        return n;
      });
}

const LoadedPlugin& PluginRegistry::mesh_format_for_extension(const std::string& extension) const {
  std::string ext = extension;
  std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
  return find_io(
      plugins_, "a mesh format for the extension", ext,
      [&](const PluginDescriptor& d) {
        for (const auto& f : d.mesh_formats)
          if (std::find(f.extensions.begin(), f.extensions.end(), ext) != f.extensions.end())
            return true;
        return false;
      },
      [](const PluginDescriptor& d) {
        std::vector<std::string> n;
        for (const auto& f : d.mesh_formats) n.insert(n.end(), f.extensions.begin(), f.extensions.end());
        return n;
      });
}

const LoadedPlugin& PluginRegistry::generator(const std::string& name) const {
  return find_io(
      plugins_, "the mesh generator", name,
      [&](const PluginDescriptor& d) {
        return std::any_of(d.generators.begin(), d.generators.end(),
                           [&](const GeneratorSpec& g) { return g.name == name; });
      },
      [](const PluginDescriptor& d) {
        std::vector<std::string> n;
        for (const auto& g : d.generators) n.push_back(g.name);
        return n;
      });
}

const LoadedPlugin& PluginRegistry::result_format(const std::string& format) const {
  return find_io(
      plugins_, "the output format", format,
      [&](const PluginDescriptor& d) {
        return std::find(d.result_formats.begin(), d.result_formats.end(), format) !=
               d.result_formats.end();
      },
      [](const PluginDescriptor& d) { return d.result_formats; });
}

const LoadedPlugin& PluginRegistry::result_reader(const std::string& format) const {
  return find_io(
      plugins_, "the readable result format", format,
      [&](const PluginDescriptor& d) {
        return std::find(d.readable_result_formats.begin(), d.readable_result_formats.end(), format) !=
               d.readable_result_formats.end();
      },
      [](const PluginDescriptor& d) { return d.readable_result_formats; });
}

std::shared_ptr<Plugin> PluginRegistry::create(const LoadedPlugin& plugin, const ParamSet& params) const {
  Plugin* raw = plugin.create(&params);
  if (!raw) throw Error(plugin.library.string() + ": plugin '" + plugin.descriptor.name + "' created no object");
  // The deleter owns a reference to the library: the code of the object's
  // virtual destructor stays mapped until the object is gone.
  auto library = plugin.handle;
  return std::shared_ptr<Plugin>(raw, [library](Plugin* p) { delete p; });
}

void PluginRegistry::throw_wrong_interface(const LoadedPlugin& plugin) {
  throw InputError(SourceLocation{plugin.library.string()},
                   "plugin '" + plugin.descriptor.name + "' does not implement the " +
                       to_string(plugin.descriptor.kind) + " interface it declares; rebuild it");
}

}  // namespace hydra

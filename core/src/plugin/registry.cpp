#include "plugin/registry.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <sstream>
#include <variant>

#include <fmt/format.h>
#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>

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

// The plugins' names, each once, in load order (a library has several entries).
std::vector<std::string> plugin_names(const std::vector<LoadedPlugin>& plugins,
                                      std::optional<PluginKind> kind = std::nullopt) {
  std::vector<std::string> names;
  for (const auto& p : plugins)
    if ((!kind || p.descriptor.kind == *kind) &&
        std::find(names.begin(), names.end(), p.descriptor.name) == names.end())
      names.push_back(p.descriptor.name);
  return names;
}

[[noreturn]] void throw_plugin_error(const fs::path& library, const std::string& what) {
  throw InputError(SourceLocation{library.string()}, what);
}

[[noreturn]] void throw_missing_symbol(const fs::path& library, const char* symbol) {
  throw_plugin_error(library, std::string("not a HydRA plugin: entry symbol '") + symbol +
                                  "' is missing; a plugin must end with HYDRA_PLUGIN(info, entries...)");
}

// The first difference between a plugin's build and core's, named with both values.
std::optional<std::string> build_mismatch(const BuildFingerprint& plugin, const BuildFingerprint& core) {
  const auto text = [](const char(&s)[32]) { return std::string(s, strnlen(s, sizeof s)); };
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
  if (std::find(search_paths_.begin(), search_paths_.end(), p) == search_paths_.end()) search_paths_.push_back(p);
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
  if (ec)
    throw_plugin_error(
        path, "cannot load plugin library (" + ec.message() + "); rebuild it or remove it from the plugin path");
  // The ABI version is read before any C++ type crosses the boundary.
  if (!lib->has(HYDRA_PLUGIN_ABI_SYMBOL)) throw_missing_symbol(path, HYDRA_PLUGIN_ABI_SYMBOL);
  const int abi = lib->get<int()>(HYDRA_PLUGIN_ABI_SYMBOL)();
  if (abi != kAbiVersion)
    throw_plugin_error(path, "plugin was built against HydRA plugin ABI " + std::to_string(abi) +
                                 " but this hydra has ABI " + std::to_string(kAbiVersion) +
                                 "; rebuild the plugin against this version of core");
  for (const char* symbol : {HYDRA_PLUGIN_BUILD_SYMBOL, HYDRA_PLUGIN_ENTRIES_SYMBOL})
    if (!lib->has(symbol)) throw_missing_symbol(path, symbol);
  // Then the build (a plain struct), before the entries' C++ types.
  static constexpr BuildFingerprint core_build = build_fingerprint();
  if (const auto what = build_mismatch(*lib->get<const BuildFingerprint*()>(HYDRA_PLUGIN_BUILD_SYMBOL)(), core_build))
    throw_plugin_error(path,
                       *what + "; rebuild the plugin with the compiler, Eigen and flags this hydra was built with");

  std::vector<LoadedPlugin> entries;
  for (const PluginEntry& e : *lib->get<const std::vector<PluginEntry>*()>(HYDRA_PLUGIN_ENTRIES_SYMBOL)())
    entries.push_back(LoadedPlugin{e.descriptor, path, lib, e.create});
  if (entries.empty())
    throw_plugin_error(path,
                       "the plugin declares no entries; list its classes in HYDRA_PLUGIN as hydra::entry<T>(...)");
  check_new(entries);
  loaded_files_.push_back(path);
  for (auto& e : entries) {
    index_[{e.descriptor.role, entry_name(e.descriptor)}] = plugins_.size();
    plugins_.push_back(std::move(e));
  }
}

// A library is refused whole when its plugin name is another library's, or
// an entry has the role and name of another: a lookup would be ambiguous.
void PluginRegistry::check_new(const std::vector<LoadedPlugin>& entries) const {
  const LoadedPlugin& first = entries.front();
  if (const LoadedPlugin* other = find(first.descriptor.name))
    throw_plugin_error(first.library, "a plugin named '" + first.descriptor.name + "' is already loaded from " +
                                          other->library.string() + "; remove one of the two from the plugin path");
  std::map<Key, const LoadedPlugin*> seen;
  for (const auto& e : entries) {
    const Key key{e.descriptor.role, entry_name(e.descriptor)};
    if (seen.count(key))
      throw_plugin_error(e.library, fmt::format("the plugin declares two {} entries '{}'; give each its own name",
                                                to_string(key.first), key.second));
    seen[key] = &e;
    if (const auto it = index_.find(key); it != index_.end())
      throw_plugin_error(e.library, fmt::format("a {} '{}' is already loaded from {} (plugin '{}'); remove one of "
                                                "the two from the plugin path",
                                                to_string(key.first), key.second, plugins_[it->second].library.string(),
                                                plugins_[it->second].descriptor.name));
  }
}

const LoadedPlugin* PluginRegistry::find(const std::string& name) const {
  for (const auto& p : plugins_)
    if (p.descriptor.name == name) return &p;
  return nullptr;
}

const LoadedPlugin& PluginRegistry::get(const std::string& name) const {
  if (const LoadedPlugin* p = find(name)) return *p;
  throw InputError("unknown plugin '" + name + "'" + suggestion_suffix(name, plugin_names(plugins_)) +
                   " (`hydra plugins` lists them; HYDRA_PLUGIN_PATH adds directories)");
}

const LoadedPlugin& PluginRegistry::get(const std::string& name, PluginKind kind) const {
  for (const auto& p : plugins_)
    if (p.descriptor.name == name && p.descriptor.kind == kind) return p;
  const std::vector<std::string> of_kind = plugin_names(plugins_, kind);
  if (const LoadedPlugin* p = find(name))
    throw InputError("plugin '" + name + "' is a " + to_string(p->descriptor.kind) + " plugin, not a " +
                     to_string(kind) + " plugin" + suggestion_suffix(name, of_kind));
  throw InputError("unknown " + std::string(to_string(kind)) + " plugin '" + name + "'" +
                   suggestion_suffix(name, of_kind) +
                   " (`hydra plugins` lists them; HYDRA_PLUGIN_PATH adds directories)");
}

std::vector<const LoadedPlugin*> PluginRegistry::entries(const std::string& name, PluginRole role) const {
  std::vector<const LoadedPlugin*> out;
  for (const auto& p : plugins_)
    if (p.descriptor.name == name && p.descriptor.role == role) out.push_back(&p);
  return out;
}

namespace {

// What a role's entries are called in a lookup's error.
std::string noun(PluginRole role) {
  switch (role) {
    case PluginRole::mesh_reader:
      return "mesh format";
    case PluginRole::mesh_writer:
      return "writable mesh format";
    case PluginRole::mesh_generator:
      return "mesh generator";
    case PluginRole::result_writer:
      return "output format";
    case PluginRole::result_reader:
      return "readable result format";
    case PluginRole::mesh_remesher:
      return "remeshing tool";
    default:
      return to_string(role);
  }
}

const std::vector<std::string>& extensions_of(const PluginDescriptor& d) {
  static const std::vector<std::string> none;
  if (const auto* r = std::get_if<MeshReaderSpec>(&d.spec)) return r->extensions;
  if (const auto* w = std::get_if<MeshWriterSpec>(&d.spec)) return w->extensions;
  return none;
}

bool contains(const std::vector<std::string>& list, const std::string& s) {
  return std::find(list.begin(), list.end(), s) != list.end();
}

}  // namespace

// "no I/O plugin provides the output format 'x'", naming the entries in
// other roles that `matches` (the reader asked for is a writer), then the
// nearest of `known` or all of them.
void PluginRegistry::throw_not_provided(PluginRole role, const std::string& what, const std::string& name,
                                        const std::function<bool(const LoadedPlugin&)>& matches,
                                        std::vector<std::string> known) const {
  std::vector<std::string> elsewhere;
  for (const auto& p : plugins_)
    if (p.descriptor.role != role && matches(p))
      elsewhere.push_back(fmt::format("a {} of plugin '{}'", to_string(p.descriptor.role), p.descriptor.name));
  std::string message =
      fmt::format("no {} provides {} '{}'", kind_of(role) == PluginKind::io ? "I/O plugin" : "plugin", what, name);
  if (!elsewhere.empty()) message += fmt::format(" (there is {})", fmt::join(elsewhere, " and "));
  throw InputError(message + suggestion_suffix(name, known));
}

const LoadedPlugin& PluginRegistry::entry(PluginRole role, const std::string& name) const {
  if (const auto it = index_.find({role, name}); it != index_.end()) return plugins_[it->second];
  std::vector<std::string> known;
  for (const auto& p : plugins_)
    if (p.descriptor.role == role) known.push_back(entry_name(p.descriptor));
  throw_not_provided(
      role, "the " + noun(role), name, [&](const LoadedPlugin& p) { return entry_name(p.descriptor) == name; }, known);
}

const LoadedPlugin& PluginRegistry::by_extension(PluginRole role, const std::string& extension) const {
  std::string ext = extension;
  std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
  std::vector<std::string> known;
  for (const auto& p : plugins_) {
    if (p.descriptor.role != role) continue;
    const auto& extensions = extensions_of(p.descriptor);
    if (contains(extensions, ext)) return p;
    known.insert(known.end(), extensions.begin(), extensions.end());
  }
  throw_not_provided(
      role, "a " + noun(role) + " for the extension", ext,
      [&](const LoadedPlugin& p) { return contains(extensions_of(p.descriptor), ext); }, known);
}

const LoadedPlugin& PluginRegistry::mesh_format(const std::string& format) const {
  return entry(PluginRole::mesh_reader, format);
}

const LoadedPlugin& PluginRegistry::mesh_format_for_extension(const std::string& extension) const {
  return by_extension(PluginRole::mesh_reader, extension);
}

const LoadedPlugin& PluginRegistry::mesh_writer(const std::string& format) const {
  return entry(PluginRole::mesh_writer, format);
}

const LoadedPlugin& PluginRegistry::mesh_writer_for_extension(const std::string& extension) const {
  return by_extension(PluginRole::mesh_writer, extension);
}

const LoadedPlugin& PluginRegistry::generator(const std::string& name) const {
  return entry(PluginRole::mesh_generator, name);
}

const LoadedPlugin& PluginRegistry::remesher(const std::string& tool) const {
  return entry(PluginRole::mesh_remesher, tool);
}

const LoadedPlugin& PluginRegistry::result_format(const std::string& format) const {
  return entry(PluginRole::result_writer, format);
}

const LoadedPlugin& PluginRegistry::result_reader(const std::string& format) const {
  return entry(PluginRole::result_reader, format);
}

std::shared_ptr<Plugin> PluginRegistry::create(const LoadedPlugin& plugin, const ParamSet& params) const {
  Plugin* raw = plugin.create(params);
  if (!raw) throw Error(plugin.library.string() + ": plugin '" + plugin.descriptor.name + "' created no object");
  // The deleter owns a reference to the library: the code of the object's
  // virtual destructor stays mapped until the object is gone.
  auto library = plugin.handle;
  return std::shared_ptr<Plugin>(raw, [library](Plugin* p) { delete p; });
}

void PluginRegistry::throw_wrong_role(const LoadedPlugin& plugin, PluginRole asked) {
  throw InputError(
      SourceLocation{plugin.library.string()},
      fmt::format("plugin '{}' is a {} '{}': it does not implement the {} interface", plugin.descriptor.name,
                  to_string(plugin.descriptor.role), entry_name(plugin.descriptor), to_string(asked)));
}

void PluginRegistry::throw_wrong_interface(const LoadedPlugin& plugin) {
  throw InputError(SourceLocation{plugin.library.string()},
                   "plugin '" + plugin.descriptor.name + "' does not implement the " +
                       to_string(plugin.descriptor.role) + " interface it declares; rebuild it");
}

}  // namespace hydra

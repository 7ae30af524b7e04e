#pragma once
// Base of every object a plugin creates, the entries a plugin registers and
// the entry points it exports.
//
// A plugin is one shared library exporting three C-linkage functions (see
// HYDRA_PLUGIN below). The loader reads hydra_plugin_abi_version() first and
// refuses the library before touching any C++ type if it differs from
// hydra::kAbiVersion, then hydra_plugin_build() (a plain struct,
// plugin/build_fingerprint.hpp) and refuses a plugin built with another
// compiler, standard library, Eigen, Eigen alignment or NDEBUG than core;
// only then hydra_plugin_entries(), the library's entries (C++ objects).

#include <cstddef>
#include <functional>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include <boost/config.hpp>

#include "hydra/plugin/build_fingerprint.hpp"
#include "hydra/plugin/descriptor.hpp"
#include "hydra/plugin/params.hpp"
#include "hydra/version.hpp"

namespace hydra {

// Each interface (GreenFunction, DriftMethod, MeshReader, ...) derives from
// Plugin and names its role and its role data:
//   using Spec = MeshReaderSpec;
//   static constexpr PluginRole kRole = PluginRole::mesh_reader;
class BOOST_SYMBOL_VISIBLE Plugin {
 public:
  virtual ~Plugin();
};

// One class a plugin library offers: what it is, and how to make an object
// of it from the validated descriptor.params (create may throw InputError).
struct PluginEntry {
  PluginDescriptor descriptor;
  std::function<Plugin*(const ParamSet&)> create;
};

// What every entry of a library shares (the first argument of HYDRA_PLUGIN).
struct PluginInfo {
  std::string name;
  std::string version;
  std::string summary;  // one line
};

namespace detail {
template <class T>
T* construct(const ParamSet& params) {
  if constexpr (std::is_constructible_v<T, const ParamSet&>)
    return new T(params);
  else
    return new T();
}
}  // namespace detail

// The entry of class T, in the role of the interface T derives from (T::kRole;
// a class deriving from two interfaces is ambiguous and does not compile),
// with the role's data `spec` (T::Spec) and the parameters create() receives.
// T is made by make(params), a callable returning T*.
template <class T, class Make>
PluginEntry entry(typename T::Spec spec, std::vector<ParamSpec> params, Make make) {
  static_assert(std::is_base_of_v<Plugin, T>, "an entry's class derives from a plugin interface");
  static_assert(
      std::is_same_v<std::variant_alternative_t<static_cast<std::size_t>(T::kRole), RoleSpec>, typename T::Spec>,
      "an interface's Spec is RoleSpec's alternative of its kRole");
  static_assert(std::is_convertible_v<std::invoke_result_t<Make&, const ParamSet&>, T*>, "make(params) returns a T*");
  PluginEntry e;
  e.descriptor.role = T::kRole;
  e.descriptor.kind = kind_of(T::kRole);
  e.descriptor.params = std::move(params);
  e.descriptor.spec = std::move(spec);
  e.create = [make = std::move(make)](const ParamSet& p) -> Plugin* { return make(p); };
  return e;
}

// Likewise, T made as T(params) if it has that constructor, else as T().
template <class T>
PluginEntry entry(typename T::Spec spec = {}, std::vector<ParamSpec> params = {}) {
  return entry<T>(std::move(spec), std::move(params), &detail::construct<T>);
}

namespace detail {
inline void append(std::vector<PluginEntry>& out, PluginEntry e) { out.push_back(std::move(e)); }
inline void append(std::vector<PluginEntry>& out, std::vector<PluginEntry> entries) {
  for (auto& e : entries) out.push_back(std::move(e));
}
}  // namespace detail

// The library's entries (each an entry, or a vector of them), their
// descriptors completed with the plugin's name, version, summary and ABI.
template <class... Entries>
std::vector<PluginEntry> plugin_entries(const PluginInfo& info, Entries&&... entries) {
  std::vector<PluginEntry> out;
  (detail::append(out, std::forward<Entries>(entries)), ...);
  for (auto& e : out) {
    e.descriptor.name = info.name;
    e.descriptor.version = info.version;
    e.descriptor.summary = info.summary;
    e.descriptor.abi_version = kAbiVersion;
  }
  return out;
}

}  // namespace hydra

// Exported symbol names (kept in one place for the loader and the macro).
#define HYDRA_PLUGIN_ABI_SYMBOL "hydra_plugin_abi_version"
#define HYDRA_PLUGIN_BUILD_SYMBOL "hydra_plugin_build"
#define HYDRA_PLUGIN_ENTRIES_SYMBOL "hydra_plugin_entries"

// Put once in a plugin's .cpp, at global scope (names qualified), e.g.
//   HYDRA_PLUGIN({.name = "gdf", .version = "1.0.0", .summary = "..."},
//                hydra::entry<GdfReader>({.format = "gdf", .extensions = {".gdf"}}),
//                hydra::entry<GdfWriter>({.format = "gdf", .extensions = {".gdf"}}))
// : a hydra::PluginInfo, then the entries (hydra::entry<T>(...) each, or
// vectors of them). The entries are built on the loader's first call.
#define HYDRA_PLUGIN(...)                                                                            \
  extern "C" BOOST_SYMBOL_EXPORT int hydra_plugin_abi_version() { return hydra::kAbiVersion; }       \
  extern "C" BOOST_SYMBOL_EXPORT const hydra::BuildFingerprint* hydra_plugin_build() {               \
    static constexpr hydra::BuildFingerprint fingerprint = hydra::build_fingerprint();               \
    return &fingerprint;                                                                             \
  }                                                                                                  \
  extern "C" BOOST_SYMBOL_EXPORT const std::vector<hydra::PluginEntry>* hydra_plugin_entries() {     \
    static const std::vector<hydra::PluginEntry> hydra_entries = hydra::plugin_entries(__VA_ARGS__); \
    return &hydra_entries;                                                                           \
  }

#pragma once
// Base of every object a plugin creates, and the entry points a plugin exports.
//
// A plugin is one shared library exporting four C-linkage functions
// (see HYDRA_PLUGIN below). The loader reads hydra_plugin_abi_version()
// first and refuses the library before touching any C++ type if it differs
// from hydra::kAbiVersion, then hydra_plugin_build() (a plain struct,
// plugin/build_fingerprint.hpp) and refuses a plugin built with another
// compiler, standard library, Eigen, Eigen alignment or NDEBUG than core.

#include <boost/config.hpp>

#include "hydra/plugin/build_fingerprint.hpp"
#include "hydra/plugin/descriptor.hpp"
#include "hydra/plugin/params.hpp"
#include "hydra/version.hpp"

namespace hydra {

class BOOST_SYMBOL_VISIBLE Plugin {
 public:
  virtual ~Plugin();
};

}  // namespace hydra

// Exported symbol names (kept in one place for the loader and the macro).
#define HYDRA_PLUGIN_ABI_SYMBOL "hydra_plugin_abi_version"
#define HYDRA_PLUGIN_BUILD_SYMBOL "hydra_plugin_build"
#define HYDRA_PLUGIN_DESCRIPTOR_SYMBOL "hydra_plugin_descriptor"
#define HYDRA_PLUGIN_CREATE_SYMBOL "hydra_plugin_create"

// Put once in a plugin's .cpp:
//   HYDRA_PLUGIN(describe, create)
// with
//   hydra::PluginDescriptor describe();                 // descriptor.abi_version is filled in
//   hydra::Plugin* create(const hydra::ParamSet& p);    // may throw hydra::InputError
#define HYDRA_PLUGIN(DESCRIBE_FN, CREATE_FN)                                              \
  extern "C" BOOST_SYMBOL_EXPORT int hydra_plugin_abi_version() { return hydra::kAbiVersion; } \
  extern "C" BOOST_SYMBOL_EXPORT const hydra::BuildFingerprint* hydra_plugin_build() {        \
    static constexpr hydra::BuildFingerprint fingerprint = hydra::build_fingerprint();          \
    return &fingerprint;                                                                 \
  }                                                                                      \
  extern "C" BOOST_SYMBOL_EXPORT const hydra::PluginDescriptor* hydra_plugin_descriptor() {    \
    static const hydra::PluginDescriptor descriptor = [] {                               \
      hydra::PluginDescriptor d = DESCRIBE_FN();                                         \
      d.abi_version = hydra::kAbiVersion;                                                \
      return d;                                                                          \
    }();                                                                                 \
    return &descriptor;                                                                  \
  }                                                                                      \
  extern "C" BOOST_SYMBOL_EXPORT hydra::Plugin* hydra_plugin_create(const hydra::ParamSet* params) { \
    return CREATE_FN(*params);                                                           \
  }

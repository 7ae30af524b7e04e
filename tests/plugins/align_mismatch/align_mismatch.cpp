// A plugin built with another Eigen alignment than core, as one built with
// -march=native (AVX-512) would be: EIGEN_MAX_ALIGN_BYTES=64 is set for this
// file alone (tests/plugins/CMakeLists.txt). Its ABI version is right; the
// loader must refuse it on its build fingerprint, before reading the
// entries, whose C++ types it would misread.
#include <boost/config.hpp>

#include "hydra/plugin/plugin.hpp"

static_assert(EIGEN_MAX_ALIGN_BYTES == 64, "built with EIGEN_MAX_ALIGN_BYTES=64 (tests/plugins/CMakeLists.txt)");

extern "C" BOOST_SYMBOL_EXPORT int hydra_plugin_abi_version() { return hydra::kAbiVersion; }
extern "C" BOOST_SYMBOL_EXPORT const hydra::BuildFingerprint* hydra_plugin_build() {
  static constexpr hydra::BuildFingerprint fingerprint = hydra::build_fingerprint();
  return &fingerprint;
}
extern "C" BOOST_SYMBOL_EXPORT const std::vector<hydra::PluginEntry>* hydra_plugin_entries() {
  __builtin_trap();  // must never be called
}

#pragma once
// What a plugin and core must share beyond the ABI version to exchange C++
// objects: the compiler family and major version, the C++ standard library,
// Eigen's version and its alignment of fixed-size types (Mat6 members cross
// the boundary in Hydrostatics and MassProperties: a plugin built with
// -march=native may align them to 32 or 64 bytes where core aligns to 16),
// and NDEBUG (Eigen's and the SDK's inline checks). Each side evaluates
// build_fingerprint() in its own translation units, so the values are those
// its compiler saw. A plain struct of C layout: the loader reads it, after
// the ABI version and before any C++ type, and refuses a mismatch naming
// both values (plugin/registry.cpp).

#include <Eigen/Core>

namespace hydra {

struct BuildFingerprint {
  char compiler[32];          // "gcc 12", "clang 14"
  char standard_library[32];  // "libstdc++ 12", "libc++ 15000"
  int eigen_version[3];       // world, major, minor
  int eigen_max_align_bytes;  // EIGEN_MAX_ALIGN_BYTES
  int ndebug;                 // 1 if NDEBUG was defined
};

namespace detail {
#define HYDRA_FINGERPRINT_STR2(x) #x
#define HYDRA_FINGERPRINT_STR(x) HYDRA_FINGERPRINT_STR2(x)
#if defined(__clang__)
inline constexpr char kCompiler[] = "clang " HYDRA_FINGERPRINT_STR(__clang_major__);
#elif defined(__GNUC__)
inline constexpr char kCompiler[] = "gcc " HYDRA_FINGERPRINT_STR(__GNUC__);
#else
inline constexpr char kCompiler[] = "unknown compiler";
#endif
#if defined(_GLIBCXX_RELEASE)
inline constexpr char kStandardLibrary[] = "libstdc++ " HYDRA_FINGERPRINT_STR(_GLIBCXX_RELEASE);
#elif defined(_LIBCPP_VERSION)
inline constexpr char kStandardLibrary[] = "libc++ " HYDRA_FINGERPRINT_STR(_LIBCPP_VERSION);
#else
inline constexpr char kStandardLibrary[] = "unknown standard library";
#endif
#undef HYDRA_FINGERPRINT_STR
#undef HYDRA_FINGERPRINT_STR2
}  // namespace detail

inline constexpr BuildFingerprint build_fingerprint() {
  BuildFingerprint f{};
  for (unsigned i = 0; i + 1 < sizeof f.compiler && detail::kCompiler[i]; ++i) f.compiler[i] = detail::kCompiler[i];
  for (unsigned i = 0; i + 1 < sizeof f.standard_library && detail::kStandardLibrary[i]; ++i)
    f.standard_library[i] = detail::kStandardLibrary[i];
  f.eigen_version[0] = EIGEN_WORLD_VERSION;
  f.eigen_version[1] = EIGEN_MAJOR_VERSION;
  f.eigen_version[2] = EIGEN_MINOR_VERSION;
  f.eigen_max_align_bytes = EIGEN_MAX_ALIGN_BYTES;
#ifdef NDEBUG
  f.ndebug = 1;
#else
  f.ndebug = 0;
#endif
  return f;
}

}  // namespace hydra

#pragma once
// HYDRA_KERNEL_CLONES before a hot numerical function compiles it twice (GCC
// and clang function multi-versioning): for x86-64-v3 (AVX2 + FMA), picked at
// load time where the processor has it, and for the baseline x86-64. Results
// of the two differ only by rounding (fused multiply-adds). Used by the Green
// functions' table evaluators (core's deep-water wave term, finite_depth).
//
// Not under ThreadSanitizer: clang instruments the resolver that picks the
// clone, and the loader runs it while relocating the library, before the TSan
// runtime is initialised (every program crashed at start).
#if defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define HYDRA_NO_KERNEL_CLONES
#endif
#endif
#if defined(HYDRA_NO_KERNEL_CLONES) || !defined(__x86_64__)
#define HYDRA_KERNEL_CLONES
#else
#define HYDRA_KERNEL_CLONES [[gnu::target_clones("arch=x86-64-v3", "default")]]
#endif

namespace hydra {

// The clone this processor runs: "x86-64-v3" or "x86-64" (what the loader's
// resolver picks), "generic" where the kernels have a single version.
inline const char* kernel_clone_target() {
#if defined(HYDRA_NO_KERNEL_CLONES) || !defined(__x86_64__)
  return "generic";
#elif defined(__clang__)  // clang 14 knows neither the "x86-64-v3" level by that name nor all its features
  const bool v3 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") && __builtin_cpu_supports("bmi2");
  return v3 ? "x86-64-v3" : "x86-64";
#else
  return __builtin_cpu_supports("x86-64-v3") ? "x86-64-v3" : "x86-64";
#endif
}

}  // namespace hydra

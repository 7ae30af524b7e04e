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

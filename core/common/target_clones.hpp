// FLAPSIM_TARGET_CLONES before a hot function compiles it for AVX-512, AVX2 and baseline x86-64, picked at
// load time. Kernels that sum in a fixed order with -ffp-contract=off give the same bits on all three.
#pragma once

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_ADDRESS__)
#define FLAPSIM_TARGET_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define FLAPSIM_TARGET_CLONES
#endif

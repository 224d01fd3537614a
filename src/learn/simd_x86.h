#pragma once
// The x86 intrinsics of fs_learn's kernels (internal to src/learn). FS_LEARN_HAVE_AVX2_KERNELS is defined where the
// AVX2+FMA kernels are compiled (x86-64 with GCC or clang: per-function target attributes, no -march flag, so the
// binary still runs on any x86-64 and the kernels are chosen at run time); elsewhere only the portable code is.
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
// GCC 12 may warn about the _mm*_undefined_*() inside some intrinsics (a false positive, GCC PR 105593).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <immintrin.h>
#pragma GCC diagnostic pop
#define FS_LEARN_HAVE_AVX2_KERNELS 1
#endif

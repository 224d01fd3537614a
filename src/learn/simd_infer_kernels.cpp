#include <Eigen/Core>

#include "fs/learn/simd_infer.h"
#include "fs/learn/simd_kernels.h"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define FS_LEARN_HAVE_AVX2_KERNELS 1
#endif

namespace fs::learn::simd {
namespace {

// tanh as Eigen's float rational minimax form x P(x^2) / Q(x^2) (numerator degree 13, denominator 6; the
// coefficients of Eigen's generic_fast_tanh_float, which the portable path runs too), x clamped to +-kClamp,
// where the form reaches 1 in float with FMA. 16 vector operations and no exp (the exp-based form before took
// ~25); odd, so the sign is exact. Max abs error vs libm 2.9e-7 (~4 ulp of 1). No small-|x| branch: the
// relative error at 0 is alpha_1/beta_0 - 1 = 1.3e-7.
constexpr float kClamp = 7.99881172180175781f;
constexpr float kAlpha[] = {-2.76076847742355e-16f, 2.00018790482477e-13f, -8.60467152213735e-11f,
                            5.12229709037114e-08f,  1.48572235717979e-05f, 6.37261928875436e-04f,
                            4.89352455891786e-03f};  // x^13 .. x^1
constexpr float kBeta[] = {1.19825839466702e-06f, 1.18534705686654e-04f, 2.26843463243900e-03f,
                           4.89352518554385e-03f};  // x^6 .. x^0

#ifdef FS_LEARN_HAVE_AVX2_KERNELS
#define FS_AVX2 __attribute__((target("avx2,fma")))

// The constants as full vectors in memory, read as FMA memory operands through a pointer whose target the
// compiler cannot see (hide()): otherwise it broadcasts them into registers at the start of every net and,
// with 16 ymm registers too few to hold them, copies them to the stack (~35 instructions per net).
struct alignas(32) Bcast {
  float v[8];
};
constexpr Bcast bcast(float x) { return {{x, x, x, x, x, x, x, x}}; }
struct TanhConsts {
  Bcast hi, lo, hi2, a[7], b[4];
};
constexpr TanhConsts kTanh{bcast(kClamp),
                           bcast(-kClamp),
                           bcast(kClamp * kClamp),
                           {bcast(kAlpha[0]), bcast(kAlpha[1]), bcast(kAlpha[2]), bcast(kAlpha[3]), bcast(kAlpha[4]),
                            bcast(kAlpha[5]), bcast(kAlpha[6])},
                           {bcast(kBeta[0]), bcast(kBeta[1]), bcast(kBeta[2]), bcast(kBeta[3])}};
inline const TanhConsts* hide(const TanhConsts* k) {
  asm("" : "+r"(k));
  return k;
}
#define FS_C(c) _mm256_load_ps((c).v)

// tanh(x) = c R(c^2) with c = x clamped and R = P / Q, P and Q by Estrin's scheme in y = c^2 (P: 6 FMAs
// and y^2, y^4 in 3 levels instead of 6 dependent FMAs). The kernel is bound by the latency of this chain
// (the out-of-order window holds only a few blocks), so the critical path is kept short: y = min(x^2,
// kClamp^2) needs no clamped x, and c is applied off the path (the caller folds it into the output weight:
// w2 c R, not w2 (c P) / Q). One more multiplication per block, ~4-8% faster under load (min of batches; the
// benchmark's medians did not separate them, docs/modules/learn.md).
struct TanhParts {
  __m256 c, r;  // tanh = c * r
};
FS_AVX2 inline TanhParts tanh_parts(__m256 x, const TanhConsts& k) {
  const __m256 c = _mm256_max_ps(_mm256_min_ps(x, FS_C(k.hi)), FS_C(k.lo));
  const __m256 y = _mm256_min_ps(_mm256_mul_ps(x, x), FS_C(k.hi2));
  const __m256 y2 = _mm256_mul_ps(y, y), y4 = _mm256_mul_ps(y2, y2);
  // k.a: coefficients of x^13 .. x^1, i.e. of y^6 .. y^0
  const __m256 p01 = _mm256_fmadd_ps(y, FS_C(k.a[5]), FS_C(k.a[6]));
  const __m256 p23 = _mm256_fmadd_ps(y, FS_C(k.a[3]), FS_C(k.a[4]));
  const __m256 p45 = _mm256_fmadd_ps(y, FS_C(k.a[1]), FS_C(k.a[2]));
  const __m256 p456 = _mm256_fmadd_ps(y2, FS_C(k.a[0]), p45);
  const __m256 p = _mm256_fmadd_ps(y4, p456, _mm256_fmadd_ps(y2, p23, p01));
  const __m256 q = _mm256_fmadd_ps(y2, _mm256_fmadd_ps(y, FS_C(k.b[0]), FS_C(k.b[1])),
                                   _mm256_fmadd_ps(y, FS_C(k.b[2]), FS_C(k.b[3])));
  return {c, _mm256_div_ps(p, q)};
}

// G consecutive blocks of one net: pre-activations, tanh and the two output sums, all in registers. NI > 0:
// that many inputs, broadcast once per net (xb); NI == 0: n_in inputs read from x.
template <int NI, int G>
FS_AVX2 inline void blocks_avx2(const float*& w, int n_in, const __m256* xb, const float* x, const TanhConsts& k,
                                __m256& o0, __m256& o1) {
  const int ni = NI > 0 ? NI : n_in;
  const int stride = (ni + 3) * kInferLanes;
  __m256 z[G];
  for (int g = 0; g < G; ++g) {
    const float* wg = w + g * stride;
    z[g] = _mm256_loadu_ps(wg + ni * kInferLanes);
    for (int i = 0; i < ni; ++i)
      z[g] = _mm256_fmadd_ps(_mm256_loadu_ps(wg + i * kInferLanes), NI > 0 ? xb[i] : _mm256_broadcast_ss(x + i), z[g]);
  }
  const TanhConsts& kh = *hide(&k);  // hidden per call: no loads hoisted out of the block loop
  TanhParts t[G];
  for (int g = 0; g < G; ++g) t[g] = tanh_parts(z[g], kh);
  for (int g = 0; g < G; ++g) {
    const float* w2 = w + g * stride + (ni + 1) * kInferLanes;
    o0 = _mm256_fmadd_ps(_mm256_mul_ps(_mm256_loadu_ps(w2), t[g].c), t[g].r, o0);
    o1 = _mm256_fmadd_ps(_mm256_mul_ps(_mm256_loadu_ps(w2 + kInferLanes), t[g].c), t[g].r, o1);
  }
  w += G * stride;
}

template <int NI>
FS_AVX2 inline void net_avx2(const InferNet& n, const float* weights, const int* in_slots, const TanhConsts& k,
                              float* slots) {
  const int* in = in_slots + n.in_off;
  __m256 xb[NI > 0 ? NI : 1];
  float x[NI > 0 ? 1 : kMaxInferInputs];
  if constexpr (NI > 0) {
    for (int i = 0; i < NI; ++i) xb[i] = _mm256_broadcast_ss(slots + in[i]);
  } else {
    for (int i = 0; i < n.n_in; ++i) x[i] = slots[in[i]];
  }
  const float* w = weights + n.w_off;
  __m256 o0 = _mm256_setzero_ps(), o1 = _mm256_setzero_ps();
  int j = 0;
  for (; j + 2 <= n.n_blocks; j += 2) blocks_avx2<NI, 2>(w, n.n_in, xb, x, k, o0, o1);
  if (j < n.n_blocks) blocks_avx2<NI, 1>(w, n.n_in, xb, x, k, o0, o1);
  // [o0 sum, o1 sum] from one horizontal-add tree
  const __m256 h = _mm256_hadd_ps(o0, o1);
  __m128 s = _mm_add_ps(_mm256_castps256_ps128(h), _mm256_extractf128_ps(h, 1));
  s = _mm_hadd_ps(s, s);
  slots[n.out_slot] = _mm_cvtss_f32(s) + n.b2[0];
  slots[n.out_slot + 1] = _mm_cvtss_f32(_mm_movehdup_ps(s)) + n.b2[1];
}

FS_AVX2 void run_plan_avx2(const InferNet* nets, int n_nets, const float* weights, const int* in_slots,
                           float* slots) {
  const TanhConsts& k = kTanh;
  for (int j = 0; j < n_nets; ++j) {
    switch (nets[j].n_in) {
      case 2: net_avx2<2>(nets[j], weights, in_slots, k, slots); break;
      case 4: net_avx2<4>(nets[j], weights, in_slots, k, slots); break;
      default: net_avx2<0>(nets[j], weights, in_slots, k, slots); break;
    }
  }
}

FS_AVX2 void tanh_avx2_impl(const float* in, float* out, int n) {
  for (int i = 0; i < n; i += 8) {
    const TanhParts t = tanh_parts(_mm256_loadu_ps(in + i), kTanh);
    _mm256_storeu_ps(out + i, _mm256_mul_ps(t.c, t.r));
  }
}
#endif

void run_plan_portable(const InferNet* nets, int n_nets, const float* weights, const int* in_slots, float* slots) {
  using Block = Eigen::Array<float, kInferLanes, 1>;
  for (int k = 0; k < n_nets; ++k) {
    const InferNet& n = nets[k];
    float x[kMaxInferInputs];
    for (int i = 0; i < n.n_in; ++i) x[i] = slots[in_slots[n.in_off + i]];
    Block o0 = Block::Zero(), o1 = Block::Zero();
    const float* w = weights + n.w_off;
    for (int j = 0; j < n.n_blocks; ++j, w += (n.n_in + 3) * kInferLanes) {
      Block z = Eigen::Map<const Block>(w + n.n_in * kInferLanes);
      for (int i = 0; i < n.n_in; ++i) z += Eigen::Map<const Block>(w + i * kInferLanes) * x[i];
      z = z.tanh();
      o0 += Eigen::Map<const Block>(w + (n.n_in + 1) * kInferLanes) * z;
      o1 += Eigen::Map<const Block>(w + (n.n_in + 2) * kInferLanes) * z;
    }
    slots[n.out_slot] = o0.sum() + n.b2[0];
    slots[n.out_slot + 1] = o1.sum() + n.b2[1];
  }
}

}  // namespace

void run_plan(const InferNet* nets, int n_nets, const float* weights, const int* in_slots, float* slots) {
#ifdef FS_LEARN_HAVE_AVX2_KERNELS
  if (use_avx2()) return run_plan_avx2(nets, n_nets, weights, in_slots, slots);
#endif
  run_plan_portable(nets, n_nets, weights, in_slots, slots);
}

bool tanh_avx2(const float* in, float* out, int n) {
#ifdef FS_LEARN_HAVE_AVX2_KERNELS
  if (use_avx2()) {
    tanh_avx2_impl(in, out, n);
    return true;
  }
#endif
  return false;
}

}  // namespace fs::learn::simd

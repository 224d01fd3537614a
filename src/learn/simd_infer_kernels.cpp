#include <Eigen/Core>
#include <algorithm>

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
// where the form reaches 1 in float with FMA. No exp; odd, so the sign is exact. Max abs error vs libm
// ~3e-7 (~4 ulp of 1). No small-|x| branch: the relative error at 0 is alpha_1/beta_0 - 1 = 1.3e-7.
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
// and y^2, y^4 in 3 levels instead of 6 dependent FMAs). Latency matters (the out-of-order window holds
// only a few of these chains), so the critical path is kept short: y = min(x^2, kClamp^2) needs no clamped
// x, and c is applied off the path (the caller folds it into the output weight: w2 c R, not w2 (c P) / Q).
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

// Block j of G nets side by side: block j of every net before block j + 1, so G independent tanh chains are
// in flight within a few instructions (out of order, the core overlaps only ~3 blocks of one net after
// another). NI > 0: that many inputs, known at compile time; 0: nets[0].n_in.
template <int NI, int G>
FS_AVX2 inline void group_avx2(const InferNet* nets, const float* weights, const int* in_slots, const TanhConsts& k,
                               float* slots) {
  constexpr int L = kInferLanes;
  const int ni = NI > 0 ? NI : nets[0].n_in, stride = (ni + 3) * L;
  __m256 xb[G][NI > 0 ? NI : kMaxInferInputs];
  const float* w[G];
  __m256 o0[G], o1[G];
  for (int g = 0; g < G; ++g) {
    const int* in = in_slots + nets[g].in_off;
    for (int i = 0; i < ni; ++i) xb[g][i] = _mm256_broadcast_ss(slots + in[i]);
    w[g] = weights + nets[g].w_off;
    o0[g] = o1[g] = _mm256_setzero_ps();
  }
  for (int j = 0; j < nets[0].n_blocks; ++j) {
    const TanhConsts& kh = *hide(&k);  // hidden per block: no constant loads hoisted into registers
    for (int g = 0; g < G; ++g) {
      const float* b = w[g] + j * stride;
      __m256 z = _mm256_loadu_ps(b + ni * L);
      for (int i = 0; i < ni; ++i) z = _mm256_fmadd_ps(_mm256_loadu_ps(b + i * L), xb[g][i], z);
      const TanhParts t = tanh_parts(z, kh);
      o0[g] = _mm256_fmadd_ps(_mm256_mul_ps(_mm256_loadu_ps(b + (ni + 1) * L), t.c), t.r, o0[g]);
      o1[g] = _mm256_fmadd_ps(_mm256_mul_ps(_mm256_loadu_ps(b + (ni + 2) * L), t.c), t.r, o1[g]);
    }
  }
  // The 2G horizontal sums as the lanes of one vector: [net 0 out 0, net 0 out 1, net 1 out 0, ...].
  float sums[8];
  __m256 h[G];
  for (int g = 0; g < G; ++g) h[g] = _mm256_hadd_ps(o0[g], o1[g]);
  if constexpr (G <= 2) {  // (G == 1: the same summation order as in pairs, so target(u) == targets()[u])
    const __m256 q = _mm256_hadd_ps(h[0], h[G - 1]);
    _mm_storeu_ps(sums, _mm_add_ps(_mm256_castps256_ps128(q), _mm256_extractf128_ps(q, 1)));
  } else {
    static_assert(G == 4);
    const __m256 q01 = _mm256_hadd_ps(h[0], h[1]), q23 = _mm256_hadd_ps(h[2], h[3]);
    _mm256_storeu_ps(sums, _mm256_add_ps(_mm256_permute2f128_ps(q01, q23, 0x20),
                                         _mm256_permute2f128_ps(q01, q23, 0x31)));
  }
  for (int g = 0; g < G; ++g) {
    slots[nets[g].out_slot] = sums[2 * g] + nets[g].b2[0];
    slots[nets[g].out_slot + 1] = sums[2 * g + 1] + nets[g].b2[1];
  }
}

template <int G>
FS_AVX2 void run_group_avx2(const InferNet* n, const float* weights, const int* in_slots, const TanhConsts& k,
                            float* slots) {
  switch (n->n_in) {
    case 2: return group_avx2<2, G>(n, weights, in_slots, k, slots);
    case 4: return group_avx2<4, G>(n, weights, in_slots, k, slots);
    default: return group_avx2<0, G>(n, weights, in_slots, k, slots);
  }
}

// Groups of 4, 2 or 1 nets (a group cut short by n_nets runs in smaller ones).
FS_AVX2 void run_plan_avx2(const InferNet* nets, int n_nets, const float* weights, const int* in_slots,
                           float* slots) {
  for (int j = 0; j < n_nets;) {
    const int left = std::min(nets[j].group, n_nets - j);
    const int g = left >= 4 ? 4 : left >= 2 ? 2 : 1;
    if (g == 4) run_group_avx2<4>(nets + j, weights, in_slots, kTanh, slots);
    else if (g == 2) run_group_avx2<2>(nets + j, weights, in_slots, kTanh, slots);
    else run_group_avx2<1>(nets + j, weights, in_slots, kTanh, slots);
    j += g;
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

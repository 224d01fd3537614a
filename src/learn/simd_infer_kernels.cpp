#include <Eigen/Core>

#include "fs/learn/simd_infer.h"
#include "fs/learn/simd_kernels.h"

#include "simd_x86.h"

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
// and y^2, y^4 in 3 levels instead of 6 dependent FMAs), in two stages (tanh_start: c and y; tanh_ratio: R)
// for the kernel's software pipeline. The critical path is kept short: y = min(x^2, kClamp^2) needs no
// clamped x, and c is applied off the path (the caller folds it into the output weight: w2 c R, not
// w2 (c P) / Q). Horner's scheme with y = c^2 (2 operations fewer) measured slower in the pipelined kernel and
// moved the targets by 6e-5 m (docs/modules/learn.md).
struct TanhParts {
  __m256 c, r;  // tanh = c * r; y = min(x^2, kClamp^2) until r is computed
};
FS_AVX2 inline TanhParts tanh_start(__m256 x, const TanhConsts& k) {
  return {_mm256_max_ps(_mm256_min_ps(x, FS_C(k.hi)), FS_C(k.lo)), _mm256_min_ps(_mm256_mul_ps(x, x), FS_C(k.hi2))};
}
FS_AVX2 inline __m256 tanh_ratio(__m256 y, const TanhConsts& k) {
  const __m256 y2 = _mm256_mul_ps(y, y), y4 = _mm256_mul_ps(y2, y2);
  // k.a: coefficients of x^13 .. x^1, i.e. of y^6 .. y^0
  const __m256 p01 = _mm256_fmadd_ps(y, FS_C(k.a[5]), FS_C(k.a[6]));
  const __m256 p23 = _mm256_fmadd_ps(y, FS_C(k.a[3]), FS_C(k.a[4]));
  const __m256 p45 = _mm256_fmadd_ps(y, FS_C(k.a[1]), FS_C(k.a[2]));
  const __m256 p456 = _mm256_fmadd_ps(y2, FS_C(k.a[0]), p45);
  const __m256 p = _mm256_fmadd_ps(y4, p456, _mm256_fmadd_ps(y2, p23, p01));
  const __m256 q = _mm256_fmadd_ps(y2, _mm256_fmadd_ps(y, FS_C(k.b[0]), FS_C(k.b[1])),
                                   _mm256_fmadd_ps(y, FS_C(k.b[2]), FS_C(k.b[3])));
  return _mm256_div_ps(p, q);
}
FS_AVX2 inline TanhParts tanh_parts(__m256 x, const TanhConsts& k) {
  const TanhParts t = tanh_start(x, k);
  return {t.c, tanh_ratio(t.r, k)};
}

// masks[s]: lanes [0, s) set (the lanes of a block that belong to the net ending in it).
struct alignas(32) LaneMasks {
  int v[kInferLanes + 1][kInferLanes];
};
constexpr LaneMasks make_lane_masks() {
  LaneMasks m{};
  for (int s = 0; s <= kInferLanes; ++s)
    for (int l = 0; l < kInferLanes; ++l) m.v[s][l] = l < s ? -1 : 0;
  return m;
}
constexpr LaneMasks kLaneMasks = make_lane_masks();

// Nets whose sums wait for one batched reduction: their two accumulators, stored when the net ends, reduced
// when the group ends (or kPending nets wait). Reducing at once keeps the ~35-cycle horizontal-add chain out
// of the block stream (in it, each net's reduction held up retirement behind it: llvm-mca, 773 cycles for the
// ball group's 50 blocks with the reductions inline, 650 with them batched, 601 without any).
constexpr int kPending = 8;
struct Pending {
  __m256 o[kPending][2];
  const InferNet* net[kPending];
  int n = 0;
};

FS_AVX2 inline void store_pair(__m128 s, const InferNet& n, float* slots) {
  // s = [o0, o1, ..]: this net's two sums in the low lanes
  slots[n.out_slot] = _mm_cvtss_f32(s) + n.b2[0];
  slots[n.out_slot + 1] = _mm_cvtss_f32(_mm_movehdup_ps(s)) + n.b2[1];
}

FS_AVX2 inline void reduce_pending(Pending& p, float* slots) {
  for (int i = 0; i < p.n; i += 2) {
    const bool two = i + 1 < p.n;
    const __m256 ha = _mm256_hadd_ps(p.o[i][0], p.o[i][1]);
    const __m256 hb = two ? _mm256_hadd_ps(p.o[i + 1][0], p.o[i + 1][1]) : ha;
    // per 128-bit half: [a0, a1, b0, b1] partial sums; the halves added: the four sums
    const __m256 h = _mm256_hadd_ps(ha, hb);
    const __m128 s = _mm_add_ps(_mm256_castps256_ps128(h), _mm256_extractf128_ps(h, 1));
    store_pair(s, *p.net[i], slots);
    if (two) store_pair(_mm_movehl_ps(s, s), *p.net[i + 1], slots);
  }
  p.n = 0;
}

// Stage 1 of a block: pre-activation, clamped x and y (tanh_start).
template <int NI>
FS_AVX2 inline TanhParts block_start(const float* w, int ni, const __m256* xb, const float* x, const TanhConsts& k) {
  __m256 z = _mm256_loadu_ps(w + ni * kInferLanes);
  for (int i = 0; i < ni; ++i)
    z = _mm256_fmadd_ps(_mm256_loadu_ps(w + i * kInferLanes), NI > 0 ? xb[i] : _mm256_broadcast_ss(x + i), z);
  return tanh_start(z, k);
}

// The block stream of one group, software-pipelined in three stages: block j + 2's pre-activation and y,
// block j + 1's rational (the division), block j's output sums. Each block is one ~55-cycle dependency chain;
// in this order its operations enter the scheduler closer to when their inputs are ready. llvm-mca rates it
// equal to the unpipelined stream (645 against 650 cycles for the ball group: both at ~12 cycles per block with
// ports 0 and 1 ~90% busy); measured, ~10-17% less time per call (interleaved batches, docs/modules/learn.md).
struct GroupState {
  int net, end;
  Pending pend;
};

// Stage 3 of block j: the output sums; where a net ends, its sums wait in pend, the next net's begin.
FS_AVX2 inline bool block_finish(__m256& o0, __m256& o1, GroupState& s, int j, const float* w2, TanhParts t,
                                 const InferNet* nets, int n_nets, float* slots) {
  const __m256 a0 = _mm256_mul_ps(_mm256_loadu_ps(w2), t.c);
  const __m256 a1 = _mm256_mul_ps(_mm256_loadu_ps(w2 + kInferLanes), t.c);
  if (j != s.end) {
    o0 = _mm256_fmadd_ps(a0, t.r, o0);
    o1 = _mm256_fmadd_ps(a1, t.r, o1);
    return true;
  }
  // net `net` ends in this block at lane split; the next one (if any) begins there
  const __m256 v0 = _mm256_mul_ps(a0, t.r), v1 = _mm256_mul_ps(a1, t.r);
  const __m256 m = _mm256_load_ps(reinterpret_cast<const float*>(kLaneMasks.v[nets[s.net].split]));
  Pending& p = s.pend;
  if (p.n == kPending) reduce_pending(p, slots);
  p.o[p.n][0] = _mm256_add_ps(o0, _mm256_and_ps(v0, m));
  p.o[p.n][1] = _mm256_add_ps(o1, _mm256_and_ps(v1, m));
  p.net[p.n++] = &nets[s.net];
  if (++s.net == n_nets) return false;
  o0 = _mm256_andnot_ps(m, v0);
  o1 = _mm256_andnot_ps(m, v1);
  s.end = nets[s.net].end_block;
  return true;
}

// One group (NI > 0: that many inputs, broadcast once; NI == 0: n_in inputs read from x). Returns false when
// net n_nets - 1 was the last to run.
template <int NI>
FS_AVX2 inline bool group_avx2(const InferGroup& g, const InferNet* nets, int n_nets, const float* weights,
                               const int* in_slots, const TanhConsts& k, float* slots) {
  const int ni = NI > 0 ? NI : g.n_in;
  const int* in = in_slots + g.in_off;
  __m256 xb[NI > 0 ? NI : 1];
  float x[NI > 0 ? 1 : kMaxInferInputs];
  if constexpr (NI > 0) {
    for (int i = 0; i < NI; ++i) xb[i] = _mm256_broadcast_ss(slots + in[i]);
  } else {
    for (int i = 0; i < ni; ++i) x[i] = slots[in[i]];
  }
  const int stride = (ni + 3) * kInferLanes, w2_row = (ni + 1) * kInferLanes, n = g.n_blocks;
  const float* w = weights + g.w_off;
  GroupState s;
  __m256 o0 = _mm256_setzero_ps(), o1 = _mm256_setzero_ps();
  s.net = g.net0;
  s.end = nets[s.net].end_block;
  bool more = true;
  // t1: block j + 1 after stage 1, t0: block j after stage 2
  const TanhConsts* kh = hide(&k);
  TanhParts t0 = block_start<NI>(w, ni, xb, x, *kh), t1 = t0;
  t0.r = tanh_ratio(t0.r, *kh);
  if (n > 1) t1 = block_start<NI>(w + stride, ni, xb, x, *kh);
  int j = 0;
  for (; j + 2 < n && more; ++j) {
    kh = hide(kh);  // per block: no constant loads hoisted out of the loop (16 registers are too few for them)
    const TanhParts t2 = block_start<NI>(w + (j + 2) * stride, ni, xb, x, *kh);
    const TanhParts t1r{t1.c, tanh_ratio(t1.r, *kh)};
    more = block_finish(o0, o1, s, j, w + j * stride + w2_row, t0, nets, n_nets, slots);
    t0 = t1r;
    t1 = t2;
  }
  if (j + 1 < n && more) {  // the last two blocks
    const TanhParts t1r{t1.c, tanh_ratio(t1.r, *kh)};
    more = block_finish(o0, o1, s, j, w + j * stride + w2_row, t0, nets, n_nets, slots);
    t0 = t1r;
    ++j;
  }
  if (j < n && more) more = block_finish(o0, o1, s, j, w + j * stride + w2_row, t0, nets, n_nets, slots);
  reduce_pending(s.pend, slots);
  return more && s.net < n_nets;
}

FS_AVX2 void run_plan_avx2(const InferGroup* groups, int n_groups, const InferNet* nets, int n_nets,
                           const float* weights, const int* in_slots, float* slots) {
  const TanhConsts& k = kTanh;
  for (int j = 0; j < n_groups && groups[j].net0 < n_nets; ++j) {
    bool more;
    switch (groups[j].n_in) {
      case 2: more = group_avx2<2>(groups[j], nets, n_nets, weights, in_slots, k, slots); break;
      case 4: more = group_avx2<4>(groups[j], nets, n_nets, weights, in_slots, k, slots); break;
      default: more = group_avx2<0>(groups[j], nets, n_nets, weights, in_slots, k, slots); break;
    }
    if (!more) return;
  }
}

FS_AVX2 void tanh_avx2_impl(const float* in, float* out, int n) {
  for (int i = 0; i < n; i += 8) {
    const TanhParts t = tanh_parts(_mm256_loadu_ps(in + i), kTanh);
    _mm256_storeu_ps(out + i, _mm256_mul_ps(t.c, t.r));
  }
}
#endif

void run_plan_portable(const InferGroup* groups, int n_groups, const InferNet* nets, int n_nets,
                       const float* weights, const int* in_slots, float* slots) {
  using Block = Eigen::Array<float, kInferLanes, 1>;
  for (int k = 0; k < n_groups && groups[k].net0 < n_nets; ++k) {
    const InferGroup& g = groups[k];
    float x[kMaxInferInputs];
    for (int i = 0; i < g.n_in; ++i) x[i] = slots[in_slots[g.in_off + i]];
    Block o0 = Block::Zero(), o1 = Block::Zero();
    const float* w = weights + g.w_off;
    int net = g.net0;
    for (int j = 0; j < g.n_blocks; ++j, w += (g.n_in + 3) * kInferLanes) {
      Block z = Eigen::Map<const Block>(w + g.n_in * kInferLanes);
      for (int i = 0; i < g.n_in; ++i) z += Eigen::Map<const Block>(w + i * kInferLanes) * x[i];
      z = z.tanh();
      const Block v0 = Eigen::Map<const Block>(w + (g.n_in + 1) * kInferLanes) * z;
      const Block v1 = Eigen::Map<const Block>(w + (g.n_in + 2) * kInferLanes) * z;
      if (j != nets[net].end_block) {
        o0 += v0;
        o1 += v1;
        continue;
      }
      const int split = nets[net].split;
      o0.head(split) += v0.head(split);
      o1.head(split) += v1.head(split);
      slots[nets[net].out_slot] = o0.sum() + nets[net].b2[0];
      slots[nets[net].out_slot + 1] = o1.sum() + nets[net].b2[1];
      if (++net == n_nets) return;
      o0 = Block::Zero();
      o1 = Block::Zero();
      o0.tail(kInferLanes - split) = v0.tail(kInferLanes - split);
      o1.tail(kInferLanes - split) = v1.tail(kInferLanes - split);
    }
  }
}

}  // namespace

void run_plan(const InferPlan& plan, int n_nets, float* slots) {
  const InferGroup* groups = plan.groups.data();
  const int n_groups = static_cast<int>(plan.groups.size());
  const InferNet* nets = plan.nets.data();
  const float* weights = plan.weights.data();
  const int* in_slots = plan.inputs.data();
#ifdef FS_LEARN_HAVE_AVX2_KERNELS
  if (use_avx2()) return run_plan_avx2(groups, n_groups, nets, n_nets, weights, in_slots, slots);
#endif
  run_plan_portable(groups, n_groups, nets, n_nets, weights, in_slots, slots);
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

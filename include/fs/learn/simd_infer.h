#pragma once
/// @file
/// The inference kernel of FormationModel: a compiled plan of fused affine-tanh-affine float nets with 2
/// outputs, run in order on a flat float slot array, with the same runtime choice of instruction set as
/// simd_kernels.h / simd_train_kernels.h: AVX-512 (16-lane blocks) where use_avx512() and the CPU has
/// AVX-512DQ/VL, else AVX2+FMA (8-lane blocks) where use_avx2(), else portable. Internal to fs_learn (public
/// only for its tests).

#include <cstddef>
#include <cstdint>
#include <new>
#include <vector>

namespace fs::learn::simd {

/// Hidden units per block of the AVX2 and portable kernels: one AVX2 vector of floats.
inline constexpr int kInferLanes = 8;
/// Hidden units per block of the AVX-512 kernel: one zmm vector.
inline constexpr int kInferLanesWide = 16;
/// Most nets in one group of a 16-lane plan (more would get one lane each, with lanes left idle).
inline constexpr int kMaxWideNets = kInferLanesWide / 2;
/// Most inputs of one net.
inline constexpr int kMaxInferInputs = 64;

/// One agent of the plan: it writes (=, not +=)
///   slots[out_slot + o] = b2[o] + sum_h w2_o[h] tanh(b1[h] + sum_i w1_i[h] x_i)   (o = 0, 1)
/// over its hidden units (its ensemble's units back to back), consecutive units of its group (InferGroup).
/// 8-lane plans: its last unit is in the group's block `end_block`, in lanes [0, split) of it
/// (1 <= split <= kInferLanes); a block holds the end of at most one net. 16-lane plans: end_block is the
/// group's last block, split = 16 (every net of a group runs through all its blocks), and the nets of a group
/// write consecutive slot pairs (net k of the group: out_slot of its first net + 2 k).
struct InferNet {
  int out_slot, end_block, split;
  float b2[2];
};

/// Consecutive nets of the plan, nets[net0 .. net0 + n_nets), with n_in inputs each, their hidden units in
/// `n_blocks` blocks of L lanes. Block j's weights are (n_in + 3) * L floats at weights + w_off + j * (n_in + 3)
/// * L: w1_0 .. w1_{n_in-1}, b1, w2_0, w2_1 (L each; zeros in padding units), each lane those of the net its
/// unit belongs to.
/// 8-lane plans: the nets read the same inputs x_i = slots[in_slots[in_off + i]] (i < n_in); their units packed
/// without padding between nets (the ball scheme's 11 nets of 36 units: 50 blocks, not 11 x 5).
/// 16-lane plans: the nets side by side across the lanes, S = wide_slices(n_nets) + wide_extra(n_nets) lanes
/// each, its unit h in block h / S, lane wide_lane(n_nets, n, h % S). Lane l's input i is
/// slots[in_slots[in_off + 16 i + l]], so the nets of a group may read different slots (FormationModel groups
/// up to 8 nets of one depth in the DAG, the nets no other reads counted as deepest, with zero weights for the
/// inputs a net lacks: ball scheme 8 nets x 2 lanes in 18 blocks + 3 nets x 5 lanes in 8; modular: the 3 leaders
/// x 5 lanes in 8 blocks, then the goalie and the 7 followers x 2 lanes in 18); bit i of `varying` is set where
/// input i differs between lanes (else it is read once and broadcast),
/// bit i of `from_prev` where every lane's input i is an output of the group just before (the AVX-512 kernel
/// then takes it from that group's output vector in a register, not through memory).
/// After the blocks, 16 floats at weights + w_off + n_blocks * (n_in + 3) * L: the output biases in output order
/// (b2_0, b2_1 of the group's first net, of its second, ...; zeros after). A net's lanes are summed only once,
/// after its group's last block.
/// Input/output scaling, logistic units and the 1/k ensemble mean are folded into these weights when the
/// plan is built. Grouping only consecutive nets keeps the plan order (leaders before followers); the nets of a
/// group never read each other (8 lanes: a net never reads its own output, so nets with the same inputs never
/// read each other; 16 lanes: a net is deeper in the DAG than every net it reads, and a net no other reads may
/// run later than its depth).
struct InferGroup {
  int n_in, in_off, w_off, n_blocks, net0, n_nets;
  std::uint64_t varying = 0, from_prev = 0;  // 16-lane plans only
};

/// Lanes per net in a group of n nets of a 16-lane plan: the largest power of two <= kInferLanesWide / n.
inline constexpr int wide_slices(int n_nets) {
  int s = kInferLanesWide;
  while (s > 1 && s * n_nets > kInferLanesWide) s /= 2;
  return s;
}
/// 1 where the lanes left over by n nets x wide_slices(n) give every net one more (3 nets: 4 + 1 lanes each, 8
/// blocks of 36 units instead of 9; 5 nets: 2 + 1), else 0.
inline constexpr int wide_extra(int n_nets) {
  return kInferLanesWide - n_nets * wide_slices(n_nets) >= n_nets ? 1 : 0;
}
/// Lane of slice q (q < wide_slices(n) + wide_extra(n)) of net k in a group of n nets: its power-of-two run
/// [k S, k S + S), then its extra lane n S + k.
inline constexpr int wide_lane(int n_nets, int k, int q) {
  const int s = wide_slices(n_nets);
  return q < s ? k * s + q : n_nets * s + k;
}

/// Allocator of cache-line-aligned storage: every block of a plan then starts on a 64-byte boundary (the
/// weights of a 16-lane block are whole zmm vectors; std::vector's 16-byte alignment split every second to
/// every fourth load across two cache lines, depending on where malloc put the vector).
template <class T>
struct CacheLineAllocator {
  using value_type = T;
  static constexpr std::align_val_t kAlign{64};
  CacheLineAllocator() = default;
  template <class U>
  CacheLineAllocator(const CacheLineAllocator<U>&) {}
  T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), kAlign)); }
  void deallocate(T* p, std::size_t) { ::operator delete(p, kAlign); }
  friend bool operator==(const CacheLineAllocator&, const CacheLineAllocator&) { return true; }
};

/// A compiled plan: its nets in groups, the groups' weights back to back, their input slots (in_slots).
struct InferPlan {
  int lanes = kInferLanes;  // L: kInferLanes or kInferLanesWide
  std::vector<float, CacheLineAllocator<float>> weights;
  std::vector<int> inputs;
  std::vector<InferGroup> groups;
  std::vector<InferNet> nets;
};

/// The block width of the kernel run_plan would pick now: kInferLanesWide when the AVX-512 kernel runs
/// (use_avx512() and the CPU has AVX-512DQ and VL), else kInferLanes.
int infer_lanes();

/// Runs plan.nets[0..n_nets) (in plan order; a group may read slots written by an earlier group) and stops
/// after net n_nets - 1. AVX2 (8-lane plans): one software-pipelined stream of blocks per group with all values
/// in registers (pre-activation, tanh, output accumulation); where a net ends, its two accumulators are split at
/// its lane with a mask and set aside, and the group's nets' sums are reduced together when the group ends.
/// AVX-512 (16-lane plans, where infer_lanes() == 16): per group one branch-free stream of blocks in zmm
/// registers (two blocks at a time), tanh with a reciprocal estimate and one Newton step instead of the
/// division, the output sums per lane, and at the end all nets' lanes added together by permutes into output
/// order and written by one masked store; it runs whole groups (writes the outputs of the group's nets after
/// n_nets - 1 too). Portable (either width, when its
/// kernel does not run): the same arithmetic with Eigen's tanh.
void run_plan(const InferPlan& plan, int n_nets, float* slots);
/// run_plan(wide, n_wide) where infer_lanes() == kInferLanesWide, else run_plan(narrow, n_narrow), with the
/// kernel chosen once (the switches are read once per call, not once for the width and again for the kernel).
void run_plans(const InferPlan& narrow, int n_narrow, const InferPlan& wide, int n_wide, float* slots);

/// Tests: infer_lanes() returns kInferLanesWide even where the AVX-512 kernel does not run (then the portable
/// kernel runs FormationModel's 16-lane plans); false restores the detection.
void force_wide_plans(bool on);

/// The AVX2 path's tanh on n floats (n % 8 == 0), for its accuracy test; false (nothing written) without AVX2.
bool tanh_avx2(const float* in, float* out, int n);
/// The AVX-512 path's tanh on n floats (n % 16 == 0), for its accuracy test; false (nothing written) where the
/// AVX-512 kernel does not run.
bool tanh_avx512(const float* in, float* out, int n);

}  // namespace fs::learn::simd

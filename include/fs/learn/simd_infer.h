#pragma once
/// @file
/// The inference kernel of FormationModel: a compiled plan of fused affine-tanh-affine float nets with 2
/// outputs, run in order on a flat float slot array, with the same runtime choice of instruction set as
/// simd_kernels.h: AVX2+FMA where use_avx2(), else portable. Internal to fs_learn (public only for its tests).

#include <cstddef>
#include <new>
#include <vector>

namespace fs::learn::simd {

/// Hidden units per block of the AVX2 and portable kernels: one AVX2 vector of floats.
inline constexpr int kInferLanes = 8;
/// Most inputs of one net.
inline constexpr int kMaxInferInputs = 64;

/// One agent of the plan: it writes (=, not +=)
///   slots[out_slot + o] = b2[o] + sum_h w2_o[h] tanh(b1[h] + sum_i w1_i[h] x_i)   (o = 0, 1)
/// over its hidden units (its ensemble's units back to back), consecutive units of its group (InferGroup).
/// Its last unit is in the group's block `end_block`, in lanes [0, split) of it (1 <= split <= kInferLanes); a
/// block holds the end of at most one net.
struct InferNet {
  int out_slot, end_block, split;
  float b2[2];
};

/// Consecutive nets of the plan, nets[net0 .. net0 + n_nets), with n_in inputs each, their hidden units in
/// `n_blocks` blocks of L = kInferLanes lanes. Block j's weights are (n_in + 3) * L floats at weights + w_off + j *
/// (n_in + 3) * L: w1_0 .. w1_{n_in-1}, b1, w2_0, w2_1 (L each; zeros in padding units). The nets read the same
/// inputs x_i = slots[in_slots[in_off + i]] (i < n_in); their units are packed without padding between nets (the
/// ball scheme's 11 nets of 36 units: 50 blocks, not 11 x 5).
/// Input/output scaling, logistic units and the 1/k ensemble mean are folded into these weights when the
/// plan is built. Grouping only consecutive nets keeps the plan order (leaders before followers); a net never
/// reads its own output, so nets with the same inputs never read each other.
struct InferGroup {
  int n_in, in_off, w_off, n_blocks, net0, n_nets;
};

/// Allocator of cache-line-aligned storage: a plan's weights start on a 64-byte boundary, so where its blocks
/// fall across cache lines does not depend on where malloc put the vector.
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
  std::vector<float, CacheLineAllocator<float>> weights;
  std::vector<int> inputs;
  std::vector<InferGroup> groups;
  std::vector<InferNet> nets;
};

/// Runs plan.nets[0..n_nets) (in plan order; a group may read slots written by an earlier group) and stops
/// after net n_nets - 1. AVX2: one software-pipelined stream of blocks per group with all values in registers
/// (pre-activation, tanh, output accumulation); where a net ends, its two accumulators are split at its lane
/// with a mask and set aside, and the group's nets' sums are reduced together when the group ends. Portable:
/// the same arithmetic with Eigen's tanh.
void run_plan(const InferPlan& plan, int n_nets, float* slots);
/// The AVX2 path's tanh on n floats (n % 8 == 0), for its accuracy test; false (nothing written) without AVX2.
bool tanh_avx2(const float* in, float* out, int n);

}  // namespace fs::learn::simd

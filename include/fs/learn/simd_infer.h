#pragma once
/// @file
/// The inference kernel of FormationModel: a compiled plan of fused affine-tanh-affine float nets with 2
/// outputs, run in order on a flat float slot array, with the same runtime choice of instruction set as
/// simd_kernels.h (AVX2+FMA when the CPU has it and FS_LEARN_NO_AVX2 is unset, else portable). Internal to
/// fs_learn (public only for its tests).

namespace fs::learn::simd {

/// Hidden units per block: one AVX2 vector of floats.
inline constexpr int kInferLanes = 8;
/// Most inputs of one net.
inline constexpr int kMaxInferInputs = 64;

/// One agent of the plan: its ensemble's hidden units back to back in `n_blocks` blocks of kInferLanes. It
/// reads x_i = slots[in_slots[in_off + i]] (i < n_in) and writes (=, not +=)
///   slots[out_slot + o] = b2[o] + sum_h w2_o[h] tanh(b1[h] + sum_i w1_i[h] x_i)   (o = 0, 1).
/// Block j's weights are (n_in + 3) * kInferLanes floats at weights + w_off + j * (n_in + 3) * kInferLanes:
/// w1_0 .. w1_{n_in-1}, b1, w2_0, w2_1 (kInferLanes each; zeros in the padding units). Input/output scaling,
/// logistic units and the 1/k ensemble mean are folded into these weights when the plan is built.
struct InferNet {
  int n_in, n_blocks, in_off, w_off, out_slot;
  float b2[2];
};

/// Runs nets[0..n_nets) in order (a net may read slots written by an earlier one). AVX2: a net's blocks are
/// processed two at a time with all values in registers (pre-activation, tanh, output accumulation), and
/// consecutive nets that do not depend on each other overlap in the out-of-order core. Portable: the same
/// arithmetic with Eigen's tanh.
void run_plan(const InferNet* nets, int n_nets, const float* weights, const int* in_slots, float* slots);

/// The AVX2 path's tanh on n floats (n % 8 == 0), for its accuracy test; false (nothing written) without AVX2.
bool tanh_avx2(const float* in, float* out, int n);

}  // namespace fs::learn::simd

#pragma once
/// @file
/// Kernels of LmTrainer's float path (>= LmTrainer::kFloatProductsMinSamples training samples, not Bayesian):
/// a float forward pass that writes the activations and errors straight into the columns of M, and B's columns
/// of M (the Gram matrix and the Schur step use simd_kernels.h). Dispatched at run time like simd_kernels.h
/// (its use_avx2() / force_portable() apply); internal to fs_learn (public only for its tests).

#include <Eigen/Core>
#include <limits>

#include "fs/learn/simd_kernels.h"

namespace fs::learn::simd {

/// A one-hidden-layer net in float (Mlp's parameter layout, as TrainNet).
struct TrainNetF {
  const float* w1;
  const float* b1;
  const float* w2;
  const float* b2;
  int n_in, n_hidden, n_out;
  bool logistic;
};
/// Float forward pass over n samples stored sample-contiguous with leading dimension ld (ld % 8 == 0, ld >= n):
/// xt[i * ld + s] inputs, t[o * ld + s] targets; writes the activations a[h * ld + s] and the errors
/// e[o * ld + s] = y - t, both 0 for n <= s < ld (they are columns of M, whose padding rows must stay zero), and
/// returns the SSE accumulated in double. AVX2 path: 8 samples per vector, float tanh from exp(2|x|) - 1
/// (max abs error ~1e-7, tested); portable: std::tanh.
/// With a finite `stop`, the AVX2 path may return early, with a partial SSE >= stop, once the SSE reaches stop
/// (every partial sum is <= the full one, so the full SSE is >= stop as well); a and e are then written only in
/// part. LmTrainer passes the objective a trial step must beat: a step that fails does not pay for the rest.
double forward_float(const TrainNetF& net, const float* xt, const float* t, int n, int ld, float* a, float* e,
                     double stop = std::numeric_limits<double>::infinity());

/// The hidden-layer columns of LmTrainer's M = [B A 1 E] for a net with H = n_hidden units and I = n_in inputs:
/// B(s, h + H i) = f'(a_sh) x_si for i < I and f'(a_sh) for i = I, f' from the activation a = M(s, H (I + 1) + h)
/// (1 - a^2 for tanh, a (1 - a) for logistic), x_si = xt[i * ldx + s]; rows s >= n are not written.
struct HiddenColumns {
  const float* xt;
  Eigen::Index ldx;
  int n, n_in, n_hidden;
  bool logistic;
  int count() const { return n_hidden * (n_in + 1); }
};
/// Writes B's columns into m (columns 0 .. hc.count() - 1) from its A columns (Eigen; every product and
/// difference rounded on its own).
void hidden_columns(Eigen::MatrixXf& m, const HiddenColumns& hc);

}  // namespace fs::learn::simd

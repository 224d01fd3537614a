#pragma once
/// @file
/// Kernels of LmTrainer's float path (>= LmTrainer::kFloatProductsMinSamples training samples, not Bayesian):
/// a float forward pass that writes the activations and errors straight into the columns of M, B's columns of M,
/// the Gram matrix of M, the Schur step's Y U^-1 and S update (AVX-512 where the CPU has it, see use_avx512; all
/// but the Gram bit for bit their AVX2 / Eigen forms) and a lower Cholesky in double. Dispatched at run time like
/// simd_kernels.h (its use_avx2() / force_portable() apply); internal to fs_learn (public only for its tests).

#include <Eigen/Core>
#include <limits>

#include "fs/learn/simd_kernels.h"

namespace fs::learn::simd {

/// True when the AVX-512 (F) kernels run: use_avx2(), the CPU has AVX-512F, and they are not switched off
/// (FS_LEARN_NO_AVX512 set, read once, or set_avx512(kOff)). On by default since session 5: with the packed
/// outer-product Gram kernel the training measured ~25% less CPU per epoch than with the AVX2 kernels on this
/// project's 2-vCPU Xeon VM (docs/modules/learn.md, Benchmarks).
bool use_avx512();
enum class Avx512 { kDefault, kOn, kOff };
/// kOn / kOff: the AVX-512 kernels on (where the CPU has them) or off, whatever the environment (tests of
/// both paths); kDefault: back to the CPU and FS_LEARN_NO_AVX512.
void set_avx512(Avx512 mode);
/// Internal: forgets use_avx512()'s remembered answer (set_avx512 and force_portable call it).
void reset_avx512_answer();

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
/// (max abs error ~1e-7, tested); AVX-512 (use_avx512()): 16 per vector, bit for bit the AVX2 results (tested);
/// portable: std::tanh.
/// With a finite `stop`, the SIMD paths may return early, with a partial SSE >= stop, once the SSE reaches stop
/// (every partial sum is <= the full one, so the full SSE is >= stop as well); a and e are then written only in
/// part. LmTrainer passes the objective a trial step must beat: a step that fails does not pay for the rest.
double forward_float(const TrainNetF& net, const float* xt, const float* t, int n, int ld, float* a, float* e,
                     double stop = std::numeric_limits<double>::infinity());

/// `gram_lower` (same contract) by a 16-lane AVX-512 kernel where use_avx512() (rows % 8 == 0, any column count):
/// 16-column sample-major panels and a 32 x 12 outer-product microkernel; else `gram_lower`. A's columns from
/// nonzero_cols on (when >= 0) must be zero, as the padding that `gram_lower` needs: the AVX-512 kernel skips them
/// and writes zeros there (LmTrainer's M of a 2-36-2 net: 147 columns used of 156).
void gram_lower_train(const Eigen::MatrixXf& a, Eigen::MatrixXf& g, Eigen::Index nonzero_cols = -1);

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
/// Writes B's columns into m (columns 0 .. hc.count() - 1) from its A columns. AVX-512 where use_avx512() (16 rows
/// per vector, every product and difference rounded on its own), else Eigen; bit for bit the same either way.
void hidden_columns(Eigen::MatrixXf& m, const HiddenColumns& hc);

/// `solve_right_upper` (same contract) by an AVX-512 kernel where use_avx512() (64 rows per pass, any row count),
/// bit for bit the AVX2 kernel's Y; else `solve_right_upper`.
void solve_right_upper_train(const Eigen::MatrixXd& u, Eigen::MatrixXd& y);

/// `schur_update_upper` (same contract) by 16 x 12 AVX-512 tiles where use_avx512() (wcols.rows() == y.rows()),
/// bit for bit the AVX2 kernel's result (each entry's sum over Y's columns in the same order); else
/// `schur_update_upper`.
void schur_update_upper_train(const Eigen::MatrixXd& b, const Eigen::MatrixXd& y, const Eigen::MatrixXd& wcols, int nh,
                              Eigen::MatrixXd& s);

/// y = a.topRows(rows) * x (x: a.cols() values, y: rows), bit for bit as Eigen's GEMV computes it (the Schur step's
/// B'A z); AVX-512 (8 rows per vector) where use_avx512(), else that Eigen expression.
void gemv_cols_train(const Eigen::MatrixXd& a, int rows, const double* x, double* y);
/// y -= a.topRows(k)' x (x: k values, y: a.cols()), bit for bit as Eigen's GEMV computes it (the Schur step's
/// C_o' x); AVX-512 where use_avx512(), reading at = a' (at least a.cols() x k, 8 outputs per vector), else that
/// Eigen expression on a.
void gemv_rows_sub_train(const Eigen::MatrixXd& a, const Eigen::MatrixXd& at, int k, const double* x, double* y);

/// Cholesky factorisation in place: the lower triangle of the square `a` becomes L with LL' = A (read from the
/// lower triangle); false when A is not positive definite (then `a` is garbage). AVX-512 path (n % 4 == 0): a
/// left-looking kernel whose inner loops run down L's contiguous columns with broadcast factors, no horizontal
/// sums; it overwrites the strict upper triangle. Portable: Eigen's LLT (upper triangle untouched).
bool cholesky_lower(Eigen::MatrixXd& a);

}  // namespace fs::learn::simd

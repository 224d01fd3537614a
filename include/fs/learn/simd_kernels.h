#pragma once
/// @file
/// Hot kernels of LM training with a runtime choice of instruction set: an AVX2+FMA version (compiled with a
//// function target attribute, so the binary still runs on any x86-64) when the CPU has it, else a portable
//// Eigen version. Internal to fs_learn (public only for its tests).

#include <Eigen/Core>

namespace fs::learn::simd {

/// True when the AVX2+FMA kernels are used: the CPU has them and FS_LEARN_NO_AVX2 is not set (read once).
bool use_avx2();
/// Forces the portable kernels (tests of both paths; false restores the CPU detection).
void force_portable(bool on);

/// Row and column padding that `gram_lower` needs of its matrix (rows % kRowPad == 0, cols % kColPad == 0).
inline constexpr int kRowPad = 8;
inline constexpr int kColPad = 12;
inline Eigen::Index padded(Eigen::Index n, int pad) { return (n + pad - 1) / pad * pad; }

/// AVX2 only (call where use_avx2()): the 8 x 8 block src[j * lda + i] (8 columns j of 8 contiguous rows i) as
/// 8 rows of 8 floats at out + i * out_stride (32-byte aligned): the packing of the Gram kernels' panels.
void transpose8x8_avx2(const float* src, Eigen::Index lda, float* out, Eigen::Index out_stride);

/// Lower triangle (row >= column) of G = A'A for a column-major float matrix A (rows x cols, both padded as
/// above with zeros); G is cols x cols. The upper triangle of G is left unspecified. AVX2 path: A packed into
/// sample-major 8-column panels, 256 rows at a time, and a 16 x 6 outer-product microkernel (a thread-local
/// workspace); portable: Eigen's rankUpdate.
void gram_lower(const Eigen::MatrixXf& a, Eigen::MatrixXf& g);

/// Cholesky factorisation in place: the upper triangle of the square `a` becomes U with U'U = A (read from
/// the upper triangle); false when A is not positive definite (then `a` is garbage). The lower triangle is not
/// touched. The AVX2 path is a left-looking dot-product (Crout) form whose inner loops run down contiguous
/// columns.
bool cholesky_upper(Eigen::MatrixXd& a);

/// dst(r, c) = src(c, r) converted to double for r < rows, c < cols (only r <= c with `upper`), both column-major
/// with leading dimensions lds and ldd; the rest of dst is not touched: how LmTrainer copies its blocks out of the
/// float Gram matrix, element by element (exact).
void transposed_to_double(const float* src, Eigen::Index lds, int rows, int cols, bool upper, double* dst,
                          Eigen::Index ldd);

/// Y := Y U^-1 for the upper-triangular U in the upper triangle of the square `u` (Y's columns = U's size): the
/// triangular solve of LmTrainer's Schur complement step. AVX2 path (y.rows() % 8 == 0): 8 rows at a time down
/// the columns; portable: Eigen's solveInPlace<OnTheRight>.
void solve_right_upper(const Eigen::MatrixXd& u, Eigen::MatrixXd& y);

/// The upper triangle (row <= column) of S = W .* (B - Y_m Y_m') for the m x m `s` (m = s.rows()), where Y_m
/// is the first m rows of `y`, B is read from the upper triangle of `b` (m x m) and W(r, c) = wcols(r, c % nh)
/// (wcols has y's rows). Below the diagonal `s` is unspecified (the AVX2 path writes the diagonal tiles whole).
/// AVX2 path (y.rows() % 8 == 0, wcols.rows() == y.rows()): 8 x 6 tiles of S as outer products over Y's columns,
/// B and W applied in the tile's store; portable: dot products.
void schur_update_upper(const Eigen::MatrixXd& b, const Eigen::MatrixXd& y, const Eigen::MatrixXd& wcols, int nh,
                        Eigen::MatrixXd& s);

/// A one-hidden-layer net in double for the training forward pass (Mlp's parameter layout: w1 hidden x
/// inputs and w2 outputs x hidden, column-major).
struct TrainNet {
  const double* w1;
  const double* b1;
  const double* w2;
  const double* b2;
  int n_in, n_hidden, n_out;
  bool logistic;
};
/// Forward pass over n samples stored sample-contiguous with leading dimension ld (>= padded(n, 4)):
/// xt[i * ld + s] inputs, t[o * ld + s] targets; writes the activations z[h * ld + s] and the errors
/// e[o * ld + s] = y - t (0 for s >= n) and returns the SSE. AVX2 path (n_out <= 4): 4 samples per vector and
/// a double tanh from exp(2|x|) - 1 (max abs error vs libm ~4e-16, tested); portable: Eigen's exp.
double forward(const TrainNet& net, const double* xt, const double* t, int n, int ld, double* z, double* e);

/// The AVX2 path's double tanh on n values (n % 4 == 0), for its accuracy test; false without AVX2.
bool tanh_avx2_double(const double* in, double* out, int n);

}  // namespace fs::learn::simd

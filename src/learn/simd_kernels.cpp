#include "fs/learn/simd_kernels.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "simd_x86.h"

namespace fs::learn::simd {
namespace {

std::atomic<bool> g_forced_portable{false};

bool cpu_avx2() {
#ifdef FS_LEARN_HAVE_AVX2_KERNELS
  static const bool has = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
                          std::getenv("FS_LEARN_NO_AVX2") == nullptr;
  return has;
#else
  return false;
#endif
}

void gram_lower_portable(const Eigen::MatrixXf& a, Eigen::MatrixXf& g) {
  g.setZero();
  g.selfadjointView<Eigen::Lower>().rankUpdate(a.transpose());
}

#ifdef FS_LEARN_HAVE_AVX2_KERNELS
__attribute__((target("avx2,fma"))) inline float hsum(__m256 v) {
  const __m128 s = _mm_add_ps(_mm256_castps256_ps128(v), _mm256_extractf128_ps(v, 1));
  const __m128 t = _mm_add_ps(s, _mm_movehl_ps(s, s));
  return _mm_cvtss_f32(_mm_add_ss(t, _mm_shuffle_ps(t, t, 1)));
}

// G = A'A as a packed outer-product (GEBP/SYRK) kernel. A's rows (samples) are taken kGramKc at a time and
// packed into panels of 8 columns, sample-major inside a panel (P8[t][k][0..7] = A(k0 + k, 8t..8t+7), 32-byte
// aligned, zero beyond A's columns), so a micro-panel is one contiguous stream. A 16 x 6 tile of G keeps 12 ymm
// accumulators (2 vectors along G's rows x 6 columns); per k, 2 aligned loads from 2 panels and 6 broadcasts
// from 1 or 2 panels feed 12 FMAs, with no horizontal sums. Loop order: a tile column's B micro-panel (<= 2
// panels, kGramKc x 64 bytes) stays in L1 while the A micro-panels stream from L2. The tiles accumulate in an
// aligned column-major buffer C over the row blocks; its lower triangle is copied to g at the end. Fixed
// summation order: deterministic.
constexpr int kGramMr = 16, kGramNr = 6, kGramKc = 256;

// A 64-byte aligned float buffer reused by the calling thread (the trainers of different threads never share).
float* thread_buffer(int slot, size_t floats) {
  thread_local std::vector<float> buf[2];
  std::vector<float>& b = buf[slot];
  if (b.size() < floats + 16) b.resize(floats + 16);
  const auto p = reinterpret_cast<std::uintptr_t>(b.data());
  return reinterpret_cast<float*>((p + 63) & ~std::uintptr_t{63});
}

// Panels of P8 for rows k0..k0+kc-1 of a (kc % 8 == 0): 8 x 8 transposes; a ragged last panel element-wise.
// Panel t starts at p + t * kc * 8; panels beyond a's columns are zero.
__attribute__((target("avx2,fma"))) void pack_panels(const float* a, Eigen::Index lda, int cols, int k0, int kc,
                                                     float* p, int npanels) {
  const Eigen::Index ps = static_cast<Eigen::Index>(kc) * 8;
  int t = 0;
  for (; 8 * t + 8 <= cols; ++t) {
    const float* src = a + 8 * t * lda + k0;
    float* out = p + t * ps;
    for (int k = 0; k < kc; k += 8, out += 64) transpose8x8_avx2(src + k, lda, out, 8);
  }
  for (; t < npanels; ++t) {
    float* out = p + t * ps;
    for (int k = 0; k < kc; ++k)
      for (int j = 0; j < 8; ++j) out[k * 8 + j] = 8 * t + j < cols ? a[(8 * t + j) * lda + k0 + k] : 0.0f;
  }
}

// C(i0..i0+15, j0..j0+5) (+)= A'B over kc packed rows: pa0/pa1 the panels of rows i0 and i0 + 8, pb1 the first of
// the 6 columns inside its panel, pb2 the next panel (the columns from the S-th on). Named accumulators: with an
// array GCC spills them to the stack in every iteration.
template <int S>
__attribute__((target("avx2,fma"))) inline void gram_tile(const float* pa0, const float* pa1, const float* pb1,
                                                          const float* pb2, int kc, float* ct, int ldc, bool first) {
  __m256 c00, c01, c10, c11, c20, c21, c30, c31, c40, c41, c50, c51;
  if (first) {
    c00 = c01 = c10 = c11 = c20 = c21 = c30 = c31 = c40 = c41 = c50 = c51 = _mm256_setzero_ps();
  } else {
    c00 = _mm256_load_ps(ct), c01 = _mm256_load_ps(ct + 8);
    c10 = _mm256_load_ps(ct + ldc), c11 = _mm256_load_ps(ct + ldc + 8);
    c20 = _mm256_load_ps(ct + 2 * ldc), c21 = _mm256_load_ps(ct + 2 * ldc + 8);
    c30 = _mm256_load_ps(ct + 3 * ldc), c31 = _mm256_load_ps(ct + 3 * ldc + 8);
    c40 = _mm256_load_ps(ct + 4 * ldc), c41 = _mm256_load_ps(ct + 4 * ldc + 8);
    c50 = _mm256_load_ps(ct + 5 * ldc), c51 = _mm256_load_ps(ct + 5 * ldc + 8);
  }
#define FS_GRAM_BCOL(j, k) _mm256_broadcast_ss((j) < S ? pb1 + 8 * (k) + (j) : pb2 + 8 * (k) + ((j) - S))
  for (int k = 0; k < kc; ++k) {
    const __m256 a0 = _mm256_load_ps(pa0 + 8 * k), a1 = _mm256_load_ps(pa1 + 8 * k);
    __m256 b = FS_GRAM_BCOL(0, k);
    c00 = _mm256_fmadd_ps(a0, b, c00), c01 = _mm256_fmadd_ps(a1, b, c01);
    b = FS_GRAM_BCOL(1, k);
    c10 = _mm256_fmadd_ps(a0, b, c10), c11 = _mm256_fmadd_ps(a1, b, c11);
    b = FS_GRAM_BCOL(2, k);
    c20 = _mm256_fmadd_ps(a0, b, c20), c21 = _mm256_fmadd_ps(a1, b, c21);
    b = FS_GRAM_BCOL(3, k);
    c30 = _mm256_fmadd_ps(a0, b, c30), c31 = _mm256_fmadd_ps(a1, b, c31);
    b = FS_GRAM_BCOL(4, k);
    c40 = _mm256_fmadd_ps(a0, b, c40), c41 = _mm256_fmadd_ps(a1, b, c41);
    b = FS_GRAM_BCOL(5, k);
    c50 = _mm256_fmadd_ps(a0, b, c50), c51 = _mm256_fmadd_ps(a1, b, c51);
  }
#undef FS_GRAM_BCOL
  _mm256_store_ps(ct, c00), _mm256_store_ps(ct + 8, c01);
  _mm256_store_ps(ct + ldc, c10), _mm256_store_ps(ct + ldc + 8, c11);
  _mm256_store_ps(ct + 2 * ldc, c20), _mm256_store_ps(ct + 2 * ldc + 8, c21);
  _mm256_store_ps(ct + 3 * ldc, c30), _mm256_store_ps(ct + 3 * ldc + 8, c31);
  _mm256_store_ps(ct + 4 * ldc, c40), _mm256_store_ps(ct + 4 * ldc + 8, c41);
  _mm256_store_ps(ct + 5 * ldc, c50), _mm256_store_ps(ct + 5 * ldc + 8, c51);
}

__attribute__((target("avx2,fma"))) void gram_lower_avx2(const Eigen::MatrixXf& a, Eigen::MatrixXf& g) {
  const int rows = static_cast<int>(a.rows()), cols = static_cast<int>(a.cols());
  const int wi = static_cast<int>(padded(cols, kGramMr)), wj = static_cast<int>(padded(cols, kGramNr));
  const int npanels = (std::max(wi, wj) + 7) / 8 + 1;  // + 1: the second panel of the last tile column
  const int ldc = wi;
  float* p = thread_buffer(0, static_cast<size_t>(std::min(kGramKc, rows)) * 8 * npanels);
  float* c = thread_buffer(1, static_cast<size_t>(ldc) * wj);
  for (int k0 = 0; k0 < rows; k0 += kGramKc) {
    const int kc = std::min(kGramKc, rows - k0);
    const Eigen::Index ps = static_cast<Eigen::Index>(kc) * 8;
    pack_panels(a.data(), a.rows(), cols, k0, kc, p, npanels);
    const bool first = k0 == 0;
    for (int j0 = 0; j0 < wj; j0 += kGramNr) {
      const float* pb1 = p + (j0 / 8) * ps + j0 % 8;
      const float* pb2 = p + (j0 / 8 + 1) * ps;
      // tiles of the lower triangle: i0 + kGramMr > j0
      for (int i0 = j0 / kGramMr * kGramMr; i0 < wi; i0 += kGramMr) {
        const float* pa0 = p + (i0 / 8) * ps;
        float* ct = c + j0 * ldc + i0;
        switch (j0 % 8) {
          case 4: gram_tile<4>(pa0, pa0 + ps, pb1, pb2, kc, ct, ldc, first); break;
          case 6: gram_tile<2>(pa0, pa0 + ps, pb1, pb2, kc, ct, ldc, first); break;
          default: gram_tile<6>(pa0, pa0 + ps, pb1, pb2, kc, ct, ldc, first); break;
        }
      }
    }
  }
  const Eigen::Index ldg = g.rows();
  for (int j = 0; j < cols; ++j) std::copy(c + j * ldc + j, c + j * ldc + cols, g.data() + j * ldg + j);
}

// Upper Cholesky, left-looking dot-product form: U(j, i) = (A(j, i) - sum_{k<j} U(k, j) U(k, i)) / U(j, j).
// U's columns are contiguous in k, so for a block of 4 rows jb..jb+3 the sums over k < jb are tiles of
// 4 rows j x 3 columns i (12 ymm accumulators, 7 loads per 12 FMAs, 4 k per vector); the terms with k inside
// the block are then a 4x4 forward substitution on the column's 4 contiguous entries. Fixed order:
// deterministic.
struct DiagBlock {
  double u01, u02, u03, u12, u13, u23;  // U(jb + r, jb + c)
  double inv0, inv1, inv2, inv3;        // 1 / U(jb + r, jb + r)
  __attribute__((target("avx2,fma"))) void solve(double* x) const {  // x = U_bb'^-1 x for a column's 4 entries
    const double x0 = x[0] * inv0;
    const double x1 = std::fma(-u01, x0, x[1]) * inv1;
    const double x2 = std::fma(-u12, x1, std::fma(-u02, x0, x[2])) * inv2;
    const double x3 = std::fma(-u23, x2, std::fma(-u13, x1, std::fma(-u03, x0, x[3]))) * inv3;
    x[0] = x0;
    x[1] = x1;
    x[2] = x2;
    x[3] = x3;
  }
};

// v - sum_{k < count} a[k sa] b[k sb] with the rounding GCC 12 gave the AVX2 kernel's scalar loops when they were
// plain C++ (v -= a * b): products in groups of 4, then with `pairs` one group of 2, each rounded on its own and
// subtracted in order; the remaining terms by FMA. Spelled out so that both kernels and both compilers agree.
__attribute__((target("avx2,fma"))) inline double sub_products(double v, const double* a, Eigen::Index sa,
                                                               const double* b, Eigen::Index sb, int count,
                                                               bool pairs) {
  auto sub_rounded = [](double acc, double x, double y) {
    return _mm_cvtsd_f64(_mm_sub_sd(_mm_set_sd(acc), _mm_mul_sd(_mm_set_sd(x), _mm_set_sd(y))));
  };
  int k = 0;
  for (; k + 4 <= count; k += 4)
    for (int q = k; q < k + 4; ++q) v = sub_rounded(v, a[q * sa], b[q * sb]);
  if (pairs && k + 2 <= count)
    for (const int end = k + 2; k < end; ++k) v = sub_rounded(v, a[k * sa], b[k * sb]);
  for (; k < count; ++k) v = std::fma(-a[k * sa], b[k * sb], v);
  return v;
}

// U(j, i) for the diagonal block's columns jb..jb+3 after the sums over k < jb: at(r, c) is U(r, c) wherever U is
// stored. False when a pivot is not positive and finite.
template <class At>
__attribute__((target("avx2,fma"))) inline bool factor_diag_block(At&& at, Eigen::Index sk, int jb, DiagBlock& db) {
  double inv[4];
  for (int j = jb; j < jb + 4; ++j) {
    const double d = sub_products(at(j, j), &at(jb, j), sk, &at(jb, j), sk, j - jb, false);
    if (!(d > 0.0) || !std::isfinite(d)) return false;
    at(j, j) = std::sqrt(d);
    inv[j - jb] = 1.0 / at(j, j);
    for (int i = j + 1; i < jb + 4; ++i)
      at(j, i) = sub_products(at(j, i), &at(jb, j), sk, &at(jb, i), sk, j - jb, true) * inv[j - jb];
  }
  db = {at(jb, jb + 1), at(jb, jb + 2), at(jb, jb + 3), at(jb + 1, jb + 2), at(jb + 1, jb + 3), at(jb + 2, jb + 3),
        inv[0],         inv[1],         inv[2],         inv[3]};
  return true;
}

// The last rows j0..n-1 (fewer than 4) of U in column-major `m` by plain dot products over every k < j.
__attribute__((target("avx2,fma"))) inline bool factor_last_rows(double* m, Eigen::Index ld, int j0, int n) {
  for (int j = j0; j < n; ++j) {
    const double* uj = m + j * ld;
    const double d = sub_products(uj[j], uj, 1, uj, 1, j, false);
    if (!(d > 0.0) || !std::isfinite(d)) return false;
    m[j + j * ld] = std::sqrt(d);
    for (int i = j + 1; i < n; ++i) {
      double* ui = m + i * ld;
      ui[j] = sub_products(ui[j], uj, 1, ui, 1, j, true) / uj[j];
    }
  }
  return true;
}

template <int NC>
__attribute__((target("avx2,fma"))) inline void chol_tile(double* m, Eigen::Index ld, int jb, int i,
                                                          const DiagBlock* db) {
  if (jb > 0) {
    const double* uj = m + jb * ld;  // column jb; columns jb+r at uj + r * ld
    __m256d acc[NC][4];
    for (auto& c : acc)
      for (auto& v : c) v = _mm256_setzero_pd();
    for (int k = 0; k < jb; k += 4) {
      const __m256d r0 = _mm256_loadu_pd(uj + k), r1 = _mm256_loadu_pd(uj + ld + k),
                    r2 = _mm256_loadu_pd(uj + 2 * ld + k), r3 = _mm256_loadu_pd(uj + 3 * ld + k);
      for (int c = 0; c < NC; ++c) {
        const __m256d v = _mm256_loadu_pd(m + (i + c) * ld + k);
        acc[c][0] = _mm256_fmadd_pd(r0, v, acc[c][0]);
        acc[c][1] = _mm256_fmadd_pd(r1, v, acc[c][1]);
        acc[c][2] = _mm256_fmadd_pd(r2, v, acc[c][2]);
        acc[c][3] = _mm256_fmadd_pd(r3, v, acc[c][3]);
      }
    }
    for (int c = 0; c < NC; ++c) {
      // [sum acc0, sum acc1, sum acc2, sum acc3]
      const __m256d t0 = _mm256_hadd_pd(acc[c][0], acc[c][1]), t1 = _mm256_hadd_pd(acc[c][2], acc[c][3]);
      const __m256d sum = _mm256_add_pd(_mm256_permute2f128_pd(t0, t1, 0x20), _mm256_permute2f128_pd(t0, t1, 0x31));
      double* col = m + (i + c) * ld + jb;
      if (i + c >= jb + 3) {
        _mm256_storeu_pd(col, _mm256_sub_pd(_mm256_loadu_pd(col), sum));
      } else {
        alignas(32) double sv[4];
        _mm256_store_pd(sv, sum);
        for (int r = 0; jb + r <= i + c; ++r) col[r] -= sv[r];
      }
    }
  }
  if (db)
    for (int c = 0; c < NC; ++c) db->solve(m + (i + c) * ld + jb);
}

__attribute__((target("avx2,fma"))) bool cholesky_upper_avx2(Eigen::MatrixXd& a) {
  const int n = static_cast<int>(a.rows());
  const Eigen::Index ld = a.rows();
  double* m = a.data();
  auto at = [m, ld](int r, int c) -> double& { return m[r + c * ld]; };
  int jb = 0;
  for (; jb + 4 <= n; jb += 4) {
    // the diagonal block's columns, then its 4x4 factor
    chol_tile<3>(m, ld, jb, jb, nullptr);
    chol_tile<1>(m, ld, jb, jb + 3, nullptr);
    DiagBlock db{};
    if (!factor_diag_block(at, 1, jb, db)) return false;
    int i = jb + 4;
    for (; i + 3 <= n; i += 3) chol_tile<3>(m, ld, jb, i, &db);
    if (n - i == 2) chol_tile<2>(m, ld, jb, i, &db);
    if (n - i == 1) chol_tile<1>(m, ld, jb, i, &db);
  }
  return factor_last_rows(m, ld, jb, n);
}

// Y := Y U^-1 column by column (Y U = Y0: y_k = (y0_k - sum_{j<k} U(j, k) y_j) / U(k, k)), 8 rows (2 ymm) of every
// column at a time. y.rows() % 8 == 0.
__attribute__((target("avx2,fma"))) void solve_right_upper_avx2(const Eigen::MatrixXd& u, Eigen::MatrixXd& y) {
  const int m = static_cast<int>(y.rows()), k = static_cast<int>(y.cols());
  const Eigen::Index ldy = y.rows(), ldu = u.rows();
  double* yd = y.data();
  const double* ud = u.data();
  for (int r = 0; r < m; r += 8)
    for (int c = 0; c < k; ++c) {
      double* yc = yd + c * ldy + r;
      __m256d a0 = _mm256_loadu_pd(yc), a1 = _mm256_loadu_pd(yc + 4);
      for (int j = 0; j < c; ++j) {
        const __m256d f = _mm256_set1_pd(ud[j + c * ldu]);
        const double* yj = yd + j * ldy + r;
        a0 = _mm256_fnmadd_pd(f, _mm256_loadu_pd(yj), a0);
        a1 = _mm256_fnmadd_pd(f, _mm256_loadu_pd(yj + 4), a1);
      }
      const __m256d inv = _mm256_set1_pd(1.0 / ud[c + c * ldu]);
      _mm256_storeu_pd(yc, _mm256_mul_pd(a0, inv));
      _mm256_storeu_pd(yc + 4, _mm256_mul_pd(a1, inv));
    }
}

// S(r0..r0+7, c0..c0+NC-1) = W .* (B - Y Y') for rows < m (masked tail), as an outer product over Y's columns:
// 2 row vectors x NC broadcasts per column of Y.
template <int NC>
__attribute__((target("avx2,fma"))) inline void schur_tile(const Eigen::MatrixXd& b, const Eigen::MatrixXd& y,
                                                           const Eigen::MatrixXd& wcols, int nh, int r0, int c0,
                                                           Eigen::MatrixXd& s) {
  const int m = static_cast<int>(s.rows()), k = static_cast<int>(y.cols());
  const Eigen::Index ldy = y.rows();
  const double* yd = y.data();
  __m256d acc[NC][2];
#pragma GCC unroll 6
  for (int j = 0; j < NC; ++j) acc[j][0] = acc[j][1] = _mm256_setzero_pd();
  for (int q = 0; q < k; ++q) {
    const double* yq = yd + q * ldy;
    const __m256d a0 = _mm256_loadu_pd(yq + r0), a1 = _mm256_loadu_pd(yq + r0 + 4);
#pragma GCC unroll 6
    for (int j = 0; j < NC; ++j) {
      const __m256d f = _mm256_broadcast_sd(yq + c0 + j);
      acc[j][0] = _mm256_fmadd_pd(a0, f, acc[j][0]);
      acc[j][1] = _mm256_fmadd_pd(a1, f, acc[j][1]);
    }
  }
  const __m256i lane = _mm256_setr_epi64x(0, 1, 2, 3);
  const __m256i m0 = _mm256_cmpgt_epi64(_mm256_set1_epi64x(m - r0), lane);
  const __m256i m1 = _mm256_cmpgt_epi64(_mm256_set1_epi64x(m - r0 - 4), lane);
#pragma GCC unroll 6
  for (int j = 0; j < NC; ++j) {
    const double* bc = b.data() + (c0 + j) * b.rows() + r0;
    const double* wc = wcols.data() + ((c0 + j) % nh) * wcols.rows() + r0;
    double* sc = s.data() + (c0 + j) * s.rows() + r0;
    const __m256d v0 = _mm256_mul_pd(_mm256_loadu_pd(wc), _mm256_sub_pd(_mm256_maskload_pd(bc, m0), acc[j][0]));
    const __m256d v1 = _mm256_mul_pd(_mm256_loadu_pd(wc + 4), _mm256_sub_pd(_mm256_maskload_pd(bc + 4, m1), acc[j][1]));
    _mm256_maskstore_pd(sc, m0, v0);
    _mm256_maskstore_pd(sc + 4, m1, v1);
  }
}

__attribute__((target("avx2,fma"))) void schur_update_upper_avx2(const Eigen::MatrixXd& b, const Eigen::MatrixXd& y,
                                                                 const Eigen::MatrixXd& wcols, int nh,
                                                                 Eigen::MatrixXd& s) {
  const int m = static_cast<int>(s.rows());
  int c0 = 0;
  for (; c0 + 6 <= m; c0 += 6)
    for (int r0 = 0; r0 < c0 + 6; r0 += 8) schur_tile<6>(b, y, wcols, nh, r0, c0, s);
  for (; c0 < m; ++c0)
    for (int r0 = 0; r0 <= c0; r0 += 8) schur_tile<1>(b, y, wcols, nh, r0, c0, s);
}

// Double tanh(x) = sign(x) em1 / (em1 + 2), em1 = exp(2|x|) - 1 = 2^k (1 + q) - 1, q = exp(r) - 1 by its
// Taylor series to r^13 (|r| <= ln2/2: truncation < 1e-17), so small |x| keeps its relative accuracy; |x|
// clamped at 20 (tanh = 1 in double).
__attribute__((target("avx2,fma"))) inline __m256d tanh4d(__m256d x) {
  const __m256d sign_mask = _mm256_set1_pd(-0.0);
  const __m256d sign = _mm256_and_pd(x, sign_mask);
  const __m256d a = _mm256_min_pd(_mm256_andnot_pd(sign_mask, x), _mm256_set1_pd(20.0));
  const __m256d y = _mm256_add_pd(a, a);
  const __m256d k = _mm256_round_pd(_mm256_mul_pd(y, _mm256_set1_pd(1.4426950408889634)),
                                    _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
  __m256d r = _mm256_fnmadd_pd(k, _mm256_set1_pd(6.93147180369123816490e-01), y);
  r = _mm256_fnmadd_pd(k, _mm256_set1_pd(1.90821492927058770002e-10), r);
  static constexpr double kInvFact[] = {1.0 / 6227020800.0, 1.0 / 479001600.0, 1.0 / 39916800.0, 1.0 / 3628800.0,
                                        1.0 / 362880.0,     1.0 / 40320.0,     1.0 / 5040.0,      1.0 / 720.0,
                                        1.0 / 120.0,        1.0 / 24.0,        1.0 / 6.0,         0.5,
                                        1.0};
  __m256d p = _mm256_set1_pd(kInvFact[0]);
  for (int c = 1; c < 13; ++c) p = _mm256_fmadd_pd(p, r, _mm256_set1_pd(kInvFact[c]));
  const __m256d q = _mm256_mul_pd(p, r);
  const __m256i ki = _mm256_cvtepi32_epi64(_mm256_cvtpd_epi32(k));
  const __m256d two_k = _mm256_castsi256_pd(_mm256_slli_epi64(_mm256_add_epi64(ki, _mm256_set1_epi64x(1023)), 52));
  const __m256d em1 = _mm256_fmadd_pd(two_k, q, _mm256_sub_pd(two_k, _mm256_set1_pd(1.0)));
  const __m256d t = _mm256_div_pd(em1, _mm256_add_pd(em1, _mm256_set1_pd(2.0)));
  return _mm256_or_pd(t, sign);
}

__attribute__((target("avx2,fma"))) void tanh_avx2_double_impl(const double* in, double* out, int n) {
  for (int i = 0; i < n; i += 4) _mm256_storeu_pd(out + i, tanh4d(_mm256_loadu_pd(in + i)));
}

__attribute__((target("avx2,fma"))) double forward_avx2(const TrainNet& net, const double* xt, const double* t,
                                                         int n, int ld, double* z, double* e) {
  const int H = net.n_hidden, I = net.n_in, O = net.n_out;
  const __m256d half = _mm256_set1_pd(0.5);
  __m256d sse = _mm256_setzero_pd();
  for (int s = 0; s < n; s += 4) {
    __m256d y[4];
    for (int o = 0; o < O; ++o) y[o] = _mm256_set1_pd(net.b2[o]);
    for (int h = 0; h < H; ++h) {
      __m256d v = _mm256_set1_pd(net.b1[h]);
      for (int i = 0; i < I; ++i) v = _mm256_fmadd_pd(_mm256_set1_pd(net.w1[h + H * i]), _mm256_loadu_pd(xt + i * ld + s), v);
      // logistic(v) = 0.5 + 0.5 tanh(v / 2)
      const __m256d act = net.logistic ? _mm256_fmadd_pd(half, tanh4d(_mm256_mul_pd(half, v)), half) : tanh4d(v);
      _mm256_storeu_pd(z + h * ld + s, act);
      for (int o = 0; o < O; ++o) y[o] = _mm256_fmadd_pd(_mm256_set1_pd(net.w2[o + O * h]), act, y[o]);
    }
    // lanes s + l >= n are padding: error 0
    const __m256d lane = _mm256_add_pd(_mm256_set1_pd(static_cast<double>(s)), _mm256_setr_pd(0, 1, 2, 3));
    const __m256d valid = _mm256_cmp_pd(lane, _mm256_set1_pd(static_cast<double>(n)), _CMP_LT_OQ);
    for (int o = 0; o < O; ++o) {
      const __m256d err = _mm256_and_pd(_mm256_sub_pd(y[o], _mm256_loadu_pd(t + o * ld + s)), valid);
      _mm256_storeu_pd(e + o * ld + s, err);
      sse = _mm256_fmadd_pd(err, err, sse);
    }
  }
  alignas(32) double v[4];
  _mm256_store_pd(v, sse);
  return (v[0] + v[1]) + (v[2] + v[3]);
}
#endif

double forward_portable(const TrainNet& net, const double* xt, const double* t, int n, int ld, double* z, double* e) {
  const int H = net.n_hidden, I = net.n_in, O = net.n_out;
  for (int o = 0; o < O; ++o) Eigen::Map<Eigen::ArrayXd>(e + o * ld, n).setConstant(net.b2[o]);
  for (int h = 0; h < H; ++h) {
    Eigen::Map<Eigen::ArrayXd> a(z + h * ld, n);
    a.setConstant(net.b1[h]);
    for (int i = 0; i < I; ++i) a += net.w1[h + H * i] * Eigen::Map<const Eigen::ArrayXd>(xt + i * ld, n);
    if (net.logistic) {
      a = (1.0 + (-a).exp()).inverse();
    } else {
      a = 1.0 - 2.0 / ((2.0 * a).exp() + 1.0);  // exact to ~1e-16 absolute
    }
    for (int o = 0; o < O; ++o) Eigen::Map<Eigen::ArrayXd>(e + o * ld, n) += net.w2[o + O * h] * a;
  }
  double sse = 0.0;
  for (int o = 0; o < O; ++o) {
    Eigen::Map<Eigen::ArrayXd> eo(e + o * ld, n);
    eo -= Eigen::Map<const Eigen::ArrayXd>(t + o * ld, n);
    sse += eo.square().sum();
    std::fill(e + o * ld + n, e + o * ld + ld, 0.0);
  }
  return sse;
}

}  // namespace

#ifdef FS_LEARN_HAVE_AVX2_KERNELS
__attribute__((target("avx2,fma"))) void transpose8x8_avx2(const float* src, Eigen::Index lda, float* out,
                                                           Eigen::Index out_stride) {
  __m256 r[8];
  for (int j = 0; j < 8; ++j) r[j] = _mm256_loadu_ps(src + j * lda);
  const __m256 t0 = _mm256_unpacklo_ps(r[0], r[1]), t1 = _mm256_unpackhi_ps(r[0], r[1]);
  const __m256 t2 = _mm256_unpacklo_ps(r[2], r[3]), t3 = _mm256_unpackhi_ps(r[2], r[3]);
  const __m256 t4 = _mm256_unpacklo_ps(r[4], r[5]), t5 = _mm256_unpackhi_ps(r[4], r[5]);
  const __m256 t6 = _mm256_unpacklo_ps(r[6], r[7]), t7 = _mm256_unpackhi_ps(r[6], r[7]);
  const __m256 s0 = _mm256_shuffle_ps(t0, t2, 0x44), s1 = _mm256_shuffle_ps(t0, t2, 0xEE);
  const __m256 s2 = _mm256_shuffle_ps(t1, t3, 0x44), s3 = _mm256_shuffle_ps(t1, t3, 0xEE);
  const __m256 s4 = _mm256_shuffle_ps(t4, t6, 0x44), s5 = _mm256_shuffle_ps(t4, t6, 0xEE);
  const __m256 s6 = _mm256_shuffle_ps(t5, t7, 0x44), s7 = _mm256_shuffle_ps(t5, t7, 0xEE);
  const __m256 rows[8] = {_mm256_permute2f128_ps(s0, s4, 0x20), _mm256_permute2f128_ps(s1, s5, 0x20),
                          _mm256_permute2f128_ps(s2, s6, 0x20), _mm256_permute2f128_ps(s3, s7, 0x20),
                          _mm256_permute2f128_ps(s0, s4, 0x31), _mm256_permute2f128_ps(s1, s5, 0x31),
                          _mm256_permute2f128_ps(s2, s6, 0x31), _mm256_permute2f128_ps(s3, s7, 0x31)};
  for (int i = 0; i < 8; ++i) _mm256_store_ps(out + i * out_stride, rows[i]);
}
#endif

bool use_avx2() { return !g_forced_portable.load(std::memory_order_relaxed) && cpu_avx2(); }

void force_portable(bool on) { g_forced_portable.store(on, std::memory_order_relaxed); }

void gram_lower(const Eigen::MatrixXf& a, Eigen::MatrixXf& g) {
  g.resize(a.cols(), a.cols());
#ifdef FS_LEARN_HAVE_AVX2_KERNELS
  if (use_avx2() && a.rows() % kRowPad == 0 && a.cols() % kColPad == 0) {
    gram_lower_avx2(a, g);
    return;
  }
#endif
  gram_lower_portable(a, g);
}

bool cholesky_upper(Eigen::MatrixXd& a) {
#ifdef FS_LEARN_HAVE_AVX2_KERNELS
  if (use_avx2()) return cholesky_upper_avx2(a);
#endif
  Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>, Eigen::Upper> llt(a);
  // Eigen's LLT fails only on a pivot <= 0, so a NaN off the diagonal would pass; it reaches a later pivot
  // (every entry of U's column feeds that column's pivot), so a finite diagonal is the check.
  return llt.info() == Eigen::Success && a.diagonal().allFinite();
}

void transposed_to_double(const float* src, Eigen::Index lds, int rows, int cols, bool upper, double* dst,
                          Eigen::Index ldd) {
  for (int c = 0; c < cols; ++c)
    for (int r = 0; r < (upper ? std::min(c + 1, rows) : rows); ++r) dst[r + c * ldd] = src[c + r * lds];
}

void solve_right_upper(const Eigen::MatrixXd& u, Eigen::MatrixXd& y) {
#ifdef FS_LEARN_HAVE_AVX2_KERNELS
  if (use_avx2() && y.rows() % 8 == 0) {
    solve_right_upper_avx2(u, y);
    return;
  }
#endif
  u.triangularView<Eigen::Upper>().solveInPlace<Eigen::OnTheRight>(y);
}

void schur_update_upper(const Eigen::MatrixXd& b, const Eigen::MatrixXd& y, const Eigen::MatrixXd& wcols, int nh,
                        Eigen::MatrixXd& s) {
#ifdef FS_LEARN_HAVE_AVX2_KERNELS
  if (use_avx2() && y.rows() % 8 == 0 && wcols.rows() == y.rows()) {
    schur_update_upper_avx2(b, y, wcols, nh, s);
    return;
  }
#endif
  const Eigen::Index m = s.rows();
  const auto ym = y.topRows(m);
  for (Eigen::Index c = 0; c < m; ++c)
    for (Eigen::Index r = 0; r <= c; ++r) s(r, c) = wcols(r, c % nh) * (b(r, c) - ym.row(r).dot(ym.row(c)));
}

double forward(const TrainNet& net, const double* xt, const double* t, int n, int ld, double* z, double* e) {
#ifdef FS_LEARN_HAVE_AVX2_KERNELS
  if (use_avx2() && net.n_out <= 4 && ld % 4 == 0) return forward_avx2(net, xt, t, n, ld, z, e);
#endif
  return forward_portable(net, xt, t, n, ld, z, e);
}

bool tanh_avx2_double(const double* in, double* out, int n) {
#ifdef FS_LEARN_HAVE_AVX2_KERNELS
  if (use_avx2()) {
    tanh_avx2_double_impl(in, out, n);
    return true;
  }
#endif
  return false;
}

}  // namespace fs::learn::simd

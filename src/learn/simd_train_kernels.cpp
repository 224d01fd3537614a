#include "fs/learn/simd_train_kernels.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <vector>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
// GCC 12 warns about the _mm512_undefined_*() inside some AVX-512 intrinsics (a false positive, GCC PR 105593).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <immintrin.h>
#pragma GCC diagnostic pop
#define FS_LEARN_HAVE_AVX512_KERNELS 1
#endif

namespace fs::learn::simd {
namespace {

std::atomic<int> g_avx512_mode{static_cast<int>(Avx512::kDefault)};

bool cpu_avx512() {
#ifdef FS_LEARN_HAVE_AVX512_KERNELS
  static const bool has = __builtin_cpu_supports("avx512f");
  return has;
#else
  return false;
#endif
}

bool avx512_wanted() {
  static const bool env_off = std::getenv("FS_LEARN_NO_AVX512") != nullptr;
  switch (static_cast<Avx512>(g_avx512_mode.load(std::memory_order_relaxed))) {
    case Avx512::kOn: return true;
    case Avx512::kOff: return false;
    case Avx512::kDefault: break;
  }
  return !env_off;
}

double forward_float_portable(const TrainNetF& net, const float* xt, const float* t, int n, int ld, float* a,
                              float* e) {
  const int H = net.n_hidden, I = net.n_in, O = net.n_out;
  double sse = 0.0;
  for (int s = 0; s < ld; ++s) {
    for (int o = 0; o < O; ++o) e[o * ld + s] = net.b2[o];  // accumulates y
    for (int h = 0; h < H; ++h) {
      float v = net.b1[h];
      for (int i = 0; i < I; ++i) v += net.w1[h + H * i] * xt[i * ld + s];
      const float act = s >= n ? 0.0f : net.logistic ? 0.5f + 0.5f * std::tanh(0.5f * v) : std::tanh(v);
      a[h * ld + s] = act;
      for (int o = 0; o < O; ++o) e[o * ld + s] += net.w2[o + O * h] * act;
    }
    for (int o = 0; o < O; ++o) {
      const float err = s >= n ? 0.0f : e[o * ld + s] - t[o * ld + s];
      e[o * ld + s] = err;
      sse += static_cast<double>(err) * err;
    }
  }
  return sse;
}

#ifdef FS_LEARN_HAVE_AVX512_KERNELS
// Float tanh(x) = sign(x) em1 / (em1 + 2), em1 = exp(2|x|) - 1 = 2^k (1 + q) - 1, q = exp(r) - 1 by its Taylor
// series to r^7 (|r| <= ln2/2: truncation ~6e-9 relative), so small |x| keeps its relative accuracy; |x| clamped
// at 9 (tanh = 1 in float).
__attribute__((target("avx2,fma"))) inline __m256 tanh8f(__m256 x) {
  const __m256 sign_mask = _mm256_set1_ps(-0.0f);
  const __m256 sign = _mm256_and_ps(x, sign_mask);
  const __m256 ax = _mm256_min_ps(_mm256_andnot_ps(sign_mask, x), _mm256_set1_ps(9.0f));
  const __m256 y = _mm256_add_ps(ax, ax);
  const __m256 k = _mm256_round_ps(_mm256_mul_ps(y, _mm256_set1_ps(1.44269504088896341f)),
                                   _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
  __m256 r = _mm256_fnmadd_ps(k, _mm256_set1_ps(0.693145751953125f), y);
  r = _mm256_fnmadd_ps(k, _mm256_set1_ps(1.42860682030941723e-6f), r);
  __m256 p = _mm256_fmadd_ps(_mm256_set1_ps(1.0f / 5040), r, _mm256_set1_ps(1.0f / 720));
  p = _mm256_fmadd_ps(p, r, _mm256_set1_ps(1.0f / 120));
  p = _mm256_fmadd_ps(p, r, _mm256_set1_ps(1.0f / 24));
  p = _mm256_fmadd_ps(p, r, _mm256_set1_ps(1.0f / 6));
  p = _mm256_fmadd_ps(p, r, _mm256_set1_ps(0.5f));
  p = _mm256_fmadd_ps(p, r, _mm256_set1_ps(1.0f));
  const __m256 q = _mm256_mul_ps(p, r);
  const __m256 two_k =
      _mm256_castsi256_ps(_mm256_slli_epi32(_mm256_add_epi32(_mm256_cvtps_epi32(k), _mm256_set1_epi32(127)), 23));
  const __m256 em1 = _mm256_fmadd_ps(two_k, q, _mm256_sub_ps(two_k, _mm256_set1_ps(1.0f)));
  return _mm256_or_ps(_mm256_div_ps(em1, _mm256_add_ps(em1, _mm256_set1_ps(2.0f))), sign);
}

constexpr int kMaxRegInputs = 8;
// forward_float compares its partial SSE with `stop` once per this many samples.
constexpr int kStopCheckRows = 64;

// (v0 + v1) + (v2 + v3): the SSE's final sum, also of its partial sums (for `stop`).
__attribute__((target("avx2,fma"))) inline double sum4(__m256d sse) {
  alignas(32) double v[4];
  _mm256_store_pd(v, sse);
  return (v[0] + v[1]) + (v[2] + v[3]);
}

// 8 samples per vector; the inputs of the 8 samples stay in registers (n_in <= kMaxRegInputs), the outputs
// accumulate over the hidden units (n_out <= 4).
__attribute__((target("avx2,fma"))) double forward_float_avx2(const TrainNetF& net, const float* xt, const float* t,
                                                               int n, int ld, float* a, float* e, double stop) {
  const int H = net.n_hidden, I = net.n_in, O = net.n_out;
  const __m256 half = _mm256_set1_ps(0.5f);
  const __m256i iota = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  __m256d sse = _mm256_setzero_pd();
  for (int s = 0; s < ld; s += 8) {
    if (s % kStopCheckRows == 0 && s > 0 && sum4(sse) >= stop) return sum4(sse);
    const __m256 valid = _mm256_castsi256_ps(_mm256_cmpgt_epi32(_mm256_set1_epi32(n - s), iota));
    __m256 x[kMaxRegInputs], y[4];
    for (int i = 0; i < I; ++i) x[i] = _mm256_loadu_ps(xt + i * ld + s);
    for (int o = 0; o < O; ++o) y[o] = _mm256_set1_ps(net.b2[o]);
    for (int h = 0; h < H; ++h) {
      __m256 v = _mm256_set1_ps(net.b1[h]);
      for (int i = 0; i < I; ++i) v = _mm256_fmadd_ps(_mm256_set1_ps(net.w1[h + H * i]), x[i], v);
      // logistic(v) = 0.5 + 0.5 tanh(v / 2)
      __m256 act = net.logistic ? _mm256_fmadd_ps(half, tanh8f(_mm256_mul_ps(half, v)), half) : tanh8f(v);
      act = _mm256_and_ps(act, valid);
      _mm256_storeu_ps(a + h * ld + s, act);
      for (int o = 0; o < O; ++o) y[o] = _mm256_fmadd_ps(_mm256_set1_ps(net.w2[o + O * h]), act, y[o]);
    }
    for (int o = 0; o < O; ++o) {
      const __m256 err = _mm256_and_ps(_mm256_sub_ps(y[o], _mm256_loadu_ps(t + o * ld + s)), valid);
      _mm256_storeu_ps(e + o * ld + s, err);
      const __m256d lo = _mm256_cvtps_pd(_mm256_castps256_ps128(err)), hi = _mm256_cvtps_pd(_mm256_extractf128_ps(err, 1));
      sse = _mm256_fmadd_pd(lo, lo, _mm256_fmadd_pd(hi, hi, sse));
    }
  }
  return sum4(sse);
}

// tanh8f in 16 lanes with the same operations in the same order, so every lane's result is bit for bit
// tanh8f's: the trainer's trajectory does not depend on which of the two forward passes ran.
__attribute__((target("avx512f,fma"))) inline __m512 tanh16f(__m512 x) {
  const __m512i sign_mask = _mm512_set1_epi32(static_cast<int>(0x80000000u));
  const __m512i xi = _mm512_castps_si512(x);
  const __m512i sign = _mm512_and_si512(xi, sign_mask);
  const __m512 ax = _mm512_min_ps(_mm512_castsi512_ps(_mm512_andnot_si512(sign_mask, xi)), _mm512_set1_ps(9.0f));
  const __m512 y = _mm512_add_ps(ax, ax);
  const __m512 k = _mm512_roundscale_ps(_mm512_mul_ps(y, _mm512_set1_ps(1.44269504088896341f)),
                                        _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
  __m512 r = _mm512_fnmadd_ps(k, _mm512_set1_ps(0.693145751953125f), y);
  r = _mm512_fnmadd_ps(k, _mm512_set1_ps(1.42860682030941723e-6f), r);
  __m512 p = _mm512_fmadd_ps(_mm512_set1_ps(1.0f / 5040), r, _mm512_set1_ps(1.0f / 720));
  p = _mm512_fmadd_ps(p, r, _mm512_set1_ps(1.0f / 120));
  p = _mm512_fmadd_ps(p, r, _mm512_set1_ps(1.0f / 24));
  p = _mm512_fmadd_ps(p, r, _mm512_set1_ps(1.0f / 6));
  p = _mm512_fmadd_ps(p, r, _mm512_set1_ps(0.5f));
  p = _mm512_fmadd_ps(p, r, _mm512_set1_ps(1.0f));
  const __m512 q = _mm512_mul_ps(p, r);
  const __m512 two_k =
      _mm512_castsi512_ps(_mm512_slli_epi32(_mm512_add_epi32(_mm512_cvtps_epi32(k), _mm512_set1_epi32(127)), 23));
  const __m512 em1 = _mm512_fmadd_ps(two_k, q, _mm512_sub_ps(two_k, _mm512_set1_ps(1.0f)));
  const __m512 t = _mm512_div_ps(em1, _mm512_add_ps(em1, _mm512_set1_ps(2.0f)));
  return _mm512_castsi512_ps(_mm512_or_si512(_mm512_castps_si512(t), sign));
}

// forward_float_avx2 with 16 samples per vector (a last block of 8 masked). Bit for bit the same activations,
// errors and SSE: the lanes compute the same operations, and the SSE takes each 8-sample half's squares in
// forward_float_avx2's order (first half's outputs, then the second half's) into the same 4 double lanes.
// NI, NO > 0: the input and output counts as constants, so that x and y stay in registers (with runtime counts
// GCC keeps y in memory, and every hidden unit's FMA into it waits on a store-to-load forward); 0: net's counts.
template <int NI, int NO>
__attribute__((target("avx512f,fma"))) double forward_float_avx512(const TrainNetF& net, const float* xt,
                                                                   const float* t, int n, int ld, float* a, float* e,
                                                                   double stop) {
  const int H = net.n_hidden, I = NI > 0 ? NI : net.n_in, O = NO > 0 ? NO : net.n_out;
  const __m512 half = _mm512_set1_ps(0.5f);
  const __m512i iota = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  __m256d sse = _mm256_setzero_pd();
  for (int s = 0; s < ld; s += 16) {
    if (s % kStopCheckRows == 0 && s > 0 && sum4(sse) >= stop) return sum4(sse);
    const int halves = ld - s >= 16 ? 2 : 1;
    const __mmask16 rows = halves == 2 ? static_cast<__mmask16>(0xFFFF) : static_cast<__mmask16>(0x00FF);
    const __mmask16 valid = _mm512_cmpgt_epi32_mask(_mm512_set1_epi32(n - s), iota);
    __m512 x[kMaxRegInputs], y[4];
    for (int i = 0; i < I; ++i) x[i] = _mm512_maskz_loadu_ps(rows, xt + i * ld + s);
    for (int o = 0; o < O; ++o) y[o] = _mm512_set1_ps(net.b2[o]);
    for (int h = 0; h < H; ++h) {
      __m512 v = _mm512_set1_ps(net.b1[h]);
      for (int i = 0; i < I; ++i) v = _mm512_fmadd_ps(_mm512_set1_ps(net.w1[h + H * i]), x[i], v);
      __m512 act = net.logistic ? _mm512_fmadd_ps(half, tanh16f(_mm512_mul_ps(half, v)), half) : tanh16f(v);
      act = _mm512_maskz_mov_ps(valid, act);
      _mm512_mask_storeu_ps(a + h * ld + s, rows, act);
      for (int o = 0; o < O; ++o) y[o] = _mm512_fmadd_ps(_mm512_set1_ps(net.w2[o + O * h]), act, y[o]);
    }
    __m512 err[4];
    for (int o = 0; o < O; ++o) {
      err[o] = _mm512_maskz_mov_ps(valid, _mm512_sub_ps(y[o], _mm512_maskz_loadu_ps(rows, t + o * ld + s)));
      _mm512_mask_storeu_ps(e + o * ld + s, rows, err[o]);
    }
    for (int hf = 0; hf < halves; ++hf)
      for (int o = 0; o < O; ++o) {
        const __m512d ed = _mm512_castps_pd(err[o]);  // (the extract's index must be an immediate, also at -O0)
        const __m256 eh = _mm256_castpd_ps(hf == 0 ? _mm512_extractf64x4_pd(ed, 0) : _mm512_extractf64x4_pd(ed, 1));
        const __m256d lo = _mm256_cvtps_pd(_mm256_castps256_ps128(eh)), hi = _mm256_cvtps_pd(_mm256_extractf128_ps(eh, 1));
        sse = _mm256_fmadd_pd(lo, lo, _mm256_fmadd_pd(hi, hi, sse));
      }
  }
  return sum4(sse);
}

// The first `left` of 8 lanes (all for left >= 8, none for left <= 0).
inline __mmask8 rows_mask(int left) {
  return left >= 8 ? static_cast<__mmask8>(0xFF) : static_cast<__mmask8>((1u << std::max(left, 0)) - 1);
}

// schur_update_upper's AVX2 tiles (simd_kernels.cpp) in 16 x 12 tiles of S: per column q of Y, 2 row vectors of
// 8 doubles and 12 broadcasts for 24 FMAs. Every entry is accumulated over q in the same order with the same
// FMAs as in the AVX2 kernel, so S is bit for bit the same. Rows beyond y's (padded) rows are read as zeros,
// rows >= m are not written.
template <int NC, int V>
__attribute__((target("avx512f,fma"))) inline void schur_tile16(const Eigen::MatrixXd& b, const Eigen::MatrixXd& y,
                                                                const Eigen::MatrixXd& wcols, int nh, int r0, int c0,
                                                                Eigen::MatrixXd& s) {
  const int m = static_cast<int>(s.rows()), k = static_cast<int>(y.cols()), ly = static_cast<int>(y.rows());
  const Eigen::Index ldy = y.rows();
  const __mmask8 l0 = rows_mask(ly - r0), l1 = rows_mask(ly - r0 - 8);
  __m512d acc[NC][2];
#pragma GCC unroll 12
  for (int j = 0; j < NC; ++j) acc[j][0] = acc[j][1] = _mm512_setzero_pd();
  // running pointers to Y(r0, q) and Y(c0, q): with yq[c0 + j] GCC kept a register per j and spilled
  const double* ya = y.data() + r0;
  const double* yb = y.data() + c0;
  for (int q = 0; q < k; ++q, ya += ldy, yb += ldy) {
    const __m512d a0 = _mm512_maskz_loadu_pd(l0, ya);
    const __m512d a1 = V > 1 ? _mm512_maskz_loadu_pd(l1, ya + 8) : a0;
#pragma GCC unroll 12
    for (int j = 0; j < NC; ++j) {
      const __m512d f = _mm512_set1_pd(yb[j]);
      acc[j][0] = _mm512_fmadd_pd(a0, f, acc[j][0]);
      if constexpr (V > 1) acc[j][1] = _mm512_fmadd_pd(a1, f, acc[j][1]);
    }
  }
  const __mmask8 m0 = rows_mask(m - r0), m1 = rows_mask(m - r0 - 8);
#pragma GCC unroll 12
  for (int j = 0; j < NC; ++j) {
    const double* bc = b.data() + (c0 + j) * b.rows() + r0;
    const double* wc = wcols.data() + ((c0 + j) % nh) * wcols.rows() + r0;
    double* sc = s.data() + (c0 + j) * s.rows() + r0;
    const __m512d v0 = _mm512_mul_pd(_mm512_maskz_loadu_pd(m0, wc), _mm512_sub_pd(_mm512_maskz_loadu_pd(m0, bc), acc[j][0]));
    _mm512_mask_storeu_pd(sc, m0, v0);
    if constexpr (V > 1) {
      const __m512d v1 =
          _mm512_mul_pd(_mm512_maskz_loadu_pd(m1, wc + 8), _mm512_sub_pd(_mm512_maskz_loadu_pd(m1, bc + 8), acc[j][1]));
      _mm512_mask_storeu_pd(sc + 8, m1, v1);
    }
  }
}

// Tiles of 16 rows, or 8 where the tile's lower 8 rows lie wholly below the diagonal (S's lower triangle is not
// needed).
__attribute__((target("avx512f,fma"))) void schur_update_upper_avx512(const Eigen::MatrixXd& b, const Eigen::MatrixXd& y,
                                                                      const Eigen::MatrixXd& wcols, int nh,
                                                                      Eigen::MatrixXd& s) {
  const int m = static_cast<int>(s.rows());
  int c0 = 0;
  for (; c0 + 12 <= m; c0 += 12)
    for (int r0 = 0; r0 < c0 + 12; r0 += 16) {
      if (r0 + 8 <= c0 + 11) {
        schur_tile16<12, 2>(b, y, wcols, nh, r0, c0, s);
      } else {
        schur_tile16<12, 1>(b, y, wcols, nh, r0, c0, s);
      }
    }
  for (; c0 < m; ++c0)
    for (int r0 = 0; r0 <= c0; r0 += 16) schur_tile16<1, 2>(b, y, wcols, nh, r0, c0, s);
}

// solve_right_upper_avx2's column recurrence on RV vectors of 8 rows at once (the same FMAs per entry, so Y is
// bit for bit the same): y_c = (y0_c - sum_{j<c} U(j, c) y_j) / U(c, c) as a multiply by the inverse. Full vectors
// load without masks (with a mask each, GCC ran out of mask registers and reloaded them from the stack in the
// inner loop); `last` masks the rows of a last partial vector (RV = 1).
template <int RV>
__attribute__((target("avx512f,fma"))) inline void solve_right_rows(const double* ud, Eigen::Index ldu, double* yd,
                                                                    Eigen::Index ldy, int k, int r, __mmask8 last) {
  for (int c = 0; c < k; ++c) {
    double* yc = yd + c * ldy + r;
    __m512d acc[RV];
    for (int v = 0; v < RV; ++v) acc[v] = _mm512_maskz_loadu_pd(last, yc + 8 * v);
    for (int j = 0; j < c; ++j) {
      const __m512d f = _mm512_set1_pd(ud[j + c * ldu]);
      const double* yj = yd + j * ldy + r;
      for (int v = 0; v < RV; ++v) acc[v] = _mm512_fnmadd_pd(f, _mm512_maskz_loadu_pd(last, yj + 8 * v), acc[v]);
    }
    const __m512d inv = _mm512_set1_pd(1.0 / ud[c + c * ldu]);
    for (int v = 0; v < RV; ++v) _mm512_mask_storeu_pd(yc + 8 * v, last, _mm512_mul_pd(acc[v], inv));
  }
}

__attribute__((target("avx512f,fma"))) void solve_right_upper_avx512(const Eigen::MatrixXd& u, Eigen::MatrixXd& y) {
  constexpr int kRv = 7;  // 7 accumulators of 4-cycle FMAs; 112 rows (a 2-36-2 net's) in two passes
  const int m = static_cast<int>(y.rows()), k = static_cast<int>(y.cols());
  const Eigen::Index ldy = y.rows(), ldu = u.rows();
  double* yd = y.data();
  const double* ud = u.data();
  const __mmask8 all = 0xFF;
  int r = 0;
  for (; r + 8 * kRv <= m; r += 8 * kRv) solve_right_rows<kRv>(ud, ldu, yd, ldy, k, r, all);
  switch ((m - r) / 8) {
    case 6: solve_right_rows<6>(ud, ldu, yd, ldy, k, r, all); break;
    case 5: solve_right_rows<5>(ud, ldu, yd, ldy, k, r, all); break;
    case 4: solve_right_rows<4>(ud, ldu, yd, ldy, k, r, all); break;
    case 3: solve_right_rows<3>(ud, ldu, yd, ldy, k, r, all); break;
    case 2: solve_right_rows<2>(ud, ldu, yd, ldy, k, r, all); break;
    case 1: solve_right_rows<1>(ud, ldu, yd, ldy, k, r, all); break;
    default: break;
  }
  r += (m - r) / 8 * 8;
  if (r < m) solve_right_rows<1>(ud, ldu, yd, ldy, k, r, rows_mask(m - r));
}

// hidden_columns in 16 lanes: d = 1 - a a (logistic: a (1 - a)), then d x_i, each product and difference rounded
// on its own as in the Eigen (SSE2) version, whose code has no FMA: the empty asm statements keep GCC from
// contracting them into one. Rows >= n are masked (f'(0) = 1 would put ones into B's padding rows).
__attribute__((target("avx512f,fma"))) void hidden_columns_avx512(Eigen::MatrixXf& m, const HiddenColumns& hc) {
  const int n = hc.n, H = hc.n_hidden, I = hc.n_in, nb = hc.count();
  const Eigen::Index ld = m.rows();
  float* md = m.data();
  const __m512 one = _mm512_set1_ps(1.0f);
  for (int h = 0; h < H; ++h) {
    const float* a = md + (nb + h) * ld;
    float* dcol = md + (h + H * I) * ld;
    for (int s = 0; s < n; s += 16) {
      const __mmask16 k = n - s >= 16 ? static_cast<__mmask16>(0xFFFF) : static_cast<__mmask16>((1u << (n - s)) - 1);
      const __m512 av = _mm512_maskz_loadu_ps(k, a + s);
      __m512 d;
      if (hc.logistic) {
        __m512 om = _mm512_sub_ps(one, av);
        asm("" : "+v"(om));
        d = _mm512_mul_ps(av, om);
      } else {
        __m512 sq = _mm512_mul_ps(av, av);
        asm("" : "+v"(sq));
        d = _mm512_sub_ps(one, sq);
      }
      asm("" : "+v"(d));
      _mm512_mask_storeu_ps(dcol + s, k, d);
      for (int i = 0; i < I; ++i)
        _mm512_mask_storeu_ps(md + (h + H * i) * ld + s, k, _mm512_mul_ps(d, _mm512_maskz_loadu_ps(k, hc.xt + i * hc.ldx + s)));
    }
  }
}

// The AVX-512 form of gram_lower's packed kernel (simd_kernels.cpp): rows in blocks of kGram16Kc, packed into
// panels of 16 columns (P16[t][k][0..15] = A(k0 + k, 16t..16t+15), 64-byte aligned, zeros beyond A's columns).
// G's lower triangle in two parts, each entry in exactly one of them:
//  - columns 0 .. main - 1 (main = whole 12-column tiles), rows below R0 (main rounded down to 16): per tile
//    column, tiles of 32 x 12 (24 zmm accumulators, per k 2 aligned loads and 12 broadcasts for 24 FMAs) from the
//    16-row panel that holds the diagonal down, so the staircase above the diagonal costs at most 16 rows;
//  - rows R0 .. cols - 1 (the last few columns' rows: for 2-36-2 nets the ones and error columns) against every
//    column, 4 rows x 6 panels per tile. (Summing these rows inside the packing's transposes instead was slower:
//    learn.md, Benchmarks, session 8.)
// Every entry is one FMA chain over each row block in row order, added to the buffer per block, whichever tile
// computes it: the result is fixed (deterministic) and does not depend on the tiling. Tiles accumulate in an
// aligned column-major buffer whose lower triangle is copied to g; the first block's tiles store their sums
// instead of adding them to a zeroed buffer (the same bits: a sum that starts at +0 is never -0).
constexpr int kGram16Mr = 32, kGram16Nr = 12, kGram16Kc = 256, kGramRowTileRows = 4, kGramRowTilePanels = 6;

float* thread_buffer16(int slot, size_t floats) {
  thread_local std::vector<float> buf[3];
  std::vector<float>& b = buf[slot];
  if (b.size() < floats + 16) b.resize(floats + 16);
  const auto p = reinterpret_cast<std::uintptr_t>(b.data());
  return reinterpret_cast<float*>((p + 63) & ~std::uintptr_t{63});
}

// Panels of P16 for rows k0..k0+kc-1 of a (kc % 8 == 0) by 8 x 8 transposes; the last panel's columns past a group of
// 8 element-wise, its columns past A's zeroed by vector stores.
__attribute__((target("avx2,fma"))) void pack_panels16(const float* a, Eigen::Index lda, int cols, int k0, int kc,
                                                       float* p, int npanels) {
  const Eigen::Index ps = static_cast<Eigen::Index>(kc) * 16;
  int c = 0;
  for (; c + 8 <= cols; c += 8) {
    const float* src = a + c * lda + k0;
    float* out = p + (c / 16) * ps + c % 16;
    for (int k = 0; k < kc; k += 8, out += 128) transpose8x8_avx2(src + k, lda, out, 16);
  }
  if (c == 16 * npanels) return;
  float* last = p + (c / 16) * ps;
  if (c % 16 == 0) {
    for (int k = 0; k < kc; ++k) _mm256_store_ps(last + 16 * k, _mm256_setzero_ps());
  }
  for (int k = 0; k < kc; ++k) _mm256_store_ps(last + 16 * k + 8, _mm256_setzero_ps());
  for (; c < cols; ++c)
    for (int k = 0; k < kc; ++k) last[k * 16 + c % 16] = a[c * lda + k0 + k];
}

// C(i0..i0+16 V-1, j0..j0+11) += A'B over kc packed rows for V = 1 or 2 row vectors (pa0/pa1: panels of rows i0,
// i0 + 16; pb1: the first column inside its panel, pb2: the next panel, from the S-th column on).
template <int S, int V>
__attribute__((target("avx512f,fma"))) inline void gram_tile16(const float* pa0, const float* pa1, const float* pb1,
                                                               const float* pb2, int kc, float* ct, int ldc, bool first) {
  __m512 acc[kGram16Nr][V];
#pragma GCC unroll 12
  for (int j = 0; j < kGram16Nr; ++j)
    for (int v = 0; v < V; ++v) acc[j][v] = _mm512_setzero_ps();
  for (int k = 0; k < kc; ++k) {
    const __m512 a0 = _mm512_load_ps(pa0 + 16 * k), a1 = V > 1 ? _mm512_load_ps(pa1 + 16 * k) : a0;
#pragma GCC unroll 12
    for (int j = 0; j < kGram16Nr; ++j) {
      const __m512 b = _mm512_set1_ps(j < S ? pb1[16 * k + j] : pb2[16 * k + (j - S)]);
      acc[j][0] = _mm512_fmadd_ps(a0, b, acc[j][0]);
      if constexpr (V > 1) acc[j][1] = _mm512_fmadd_ps(a1, b, acc[j][1]);
    }
  }
#pragma GCC unroll 12
  for (int j = 0; j < kGram16Nr; ++j) {
    float* cj = ct + j * ldc;
    for (int v = 0; v < V; ++v)
      _mm512_store_ps(cj + 16 * v, first ? acc[j][v] : _mm512_add_ps(_mm512_load_ps(cj + 16 * v), acc[j][v]));
  }
}

template <int V>
__attribute__((target("avx512f,fma"))) inline void gram_tile16_at(int shift, const float* pa0, const float* pb1,
                                                                  const float* pb2, Eigen::Index ps, int kc, float* ct,
                                                                  int ldc, bool first) {
  switch (shift) {
    case 8: gram_tile16<8, V>(pa0, pa0 + ps, pb1, pb2, kc, ct, ldc, first); break;
    case 12: gram_tile16<4, V>(pa0, pa0 + ps, pb1, pb2, kc, ct, ldc, first); break;
    default: gram_tile16<12, V>(pa0, pa0 + ps, pb1, pb2, kc, ct, ldc, first); break;
  }
}

// G(r0 + q, 16 (t0 + t) .. + 15) for q < kGramRowTileRows, t < T over kc packed rows, added to rows 0.. of the
// row-major rbuf (leading dimension ldr): A's columns r0.. broadcast from their panels against T whole panels;
// rows past A's columns read the zero padding.
template <int T>
__attribute__((target("avx512f,fma"))) inline void gram_row_tile16(const float* p, Eigen::Index ps, int r0, int t0,
                                                                   int kc, float* rbuf, int ldr, bool first) {
  constexpr int R = kGramRowTileRows;
  __m512 acc[R][T];
  for (int q = 0; q < R; ++q)
    for (int t = 0; t < T; ++t) acc[q][t] = _mm512_setzero_ps();
  const float* pr[R];
  for (int q = 0; q < R; ++q) pr[q] = p + ((r0 + q) / 16) * ps + (r0 + q) % 16;
  for (int k = 0; k < kc; ++k) {
    __m512 a[T];
    for (int t = 0; t < T; ++t) a[t] = _mm512_load_ps(p + (t0 + t) * ps + 16 * k);
    for (int q = 0; q < R; ++q) {
      const __m512 b = _mm512_set1_ps(pr[q][16 * k]);
      for (int t = 0; t < T; ++t) acc[q][t] = _mm512_fmadd_ps(a[t], b, acc[q][t]);
    }
  }
  // acc[q][t] lane l is G(16 (t0 + t) + l, r0 + q) = G(r0 + q, 16 (t0 + t) + l): row r0 + q of the row buffer.
  for (int q = 0; q < R; ++q)
    for (int t = 0; t < T; ++t) {
      float* rq = rbuf + static_cast<Eigen::Index>(q) * ldr + 16 * (t0 + t);
      _mm512_store_ps(rq, first ? acc[q][t] : _mm512_add_ps(_mm512_load_ps(rq), acc[q][t]));
    }
}

__attribute__((target("avx512f,fma"))) void gram_lower_avx512(const Eigen::MatrixXf& a, int cols, Eigen::MatrixXf& g) {
  const int rows = static_cast<int>(a.rows());
  const int main = cols / kGram16Nr * kGram16Nr, r0_rows = main / 16 * 16;
  const int wi = static_cast<int>(padded(cols, 16)), ntiles = wi / 16;
  // A tile column's second panel is read only for columns < main, so it is one of the ntiles panels; the buffer
  // has one panel more for the pointer to it when it is not read.
  const int npanels = ntiles;
  const int ldc = r0_rows, ldr = wi;
  const int nrow = static_cast<int>(padded(cols - r0_rows, kGramRowTileRows));
  float* p = thread_buffer16(0, static_cast<size_t>(std::min(kGram16Kc, rows)) * 16 * (npanels + 1));
  float* c = thread_buffer16(1, static_cast<size_t>(ldc) * main);
  float* rbuf = thread_buffer16(2, static_cast<size_t>(ldr) * nrow);
  for (int k0 = 0; k0 < rows; k0 += kGram16Kc) {
    const int kc = std::min(kGram16Kc, rows - k0);
    const Eigen::Index ps = static_cast<Eigen::Index>(kc) * 16;
    const bool first = k0 == 0;  // tiles store their sums: the buffers need no zeroing (0 + x is x, as no sum is -0)
    pack_panels16(a.data(), a.rows(), cols, k0, kc, p, npanels);
    for (int j0 = 0; j0 < main; j0 += kGram16Nr) {
      const float* pb1 = p + (j0 / 16) * ps + j0 % 16;
      const float* pb2 = p + (j0 / 16 + 1) * ps;
      int i0 = j0 / 16 * 16;
      for (; i0 + kGram16Mr <= r0_rows; i0 += kGram16Mr)
        gram_tile16_at<2>(j0 % 16, p + (i0 / 16) * ps, pb1, pb2, ps, kc, c + j0 * ldc + i0, ldc, first);
      if (i0 < r0_rows) gram_tile16_at<1>(j0 % 16, p + (i0 / 16) * ps, pb1, pb2, ps, kc, c + j0 * ldc + i0, ldc, first);
    }
    for (int q0 = 0; q0 < nrow; q0 += kGramRowTileRows) {
      float* rq = rbuf + static_cast<Eigen::Index>(q0) * ldr;
      int t0 = 0;
      for (; t0 + kGramRowTilePanels <= ntiles; t0 += kGramRowTilePanels)
        gram_row_tile16<kGramRowTilePanels>(p, ps, r0_rows + q0, t0, kc, rq, ldr, first);
      switch (ntiles - t0) {
        case 1: gram_row_tile16<1>(p, ps, r0_rows + q0, t0, kc, rq, ldr, first); break;
        case 2: gram_row_tile16<2>(p, ps, r0_rows + q0, t0, kc, rq, ldr, first); break;
        case 3: gram_row_tile16<3>(p, ps, r0_rows + q0, t0, kc, rq, ldr, first); break;
        case 4: gram_row_tile16<4>(p, ps, r0_rows + q0, t0, kc, rq, ldr, first); break;
        case 5: gram_row_tile16<5>(p, ps, r0_rows + q0, t0, kc, rq, ldr, first); break;
        default: break;
      }
    }
  }
  const Eigen::Index ldg = g.rows();
  for (int j = 0; j < r0_rows; ++j) std::copy(c + j * ldc + j, c + j * ldc + r0_rows, g.data() + j * ldg + j);
  for (int i = r0_rows; i < cols; ++i)
    for (int j = 0; j <= i; ++j) g(i, j) = rbuf[static_cast<Eigen::Index>(i - r0_rows) * ldr + j];
  for (Eigen::Index j = 0; j < g.cols(); ++j)
    for (Eigen::Index i = std::max<Eigen::Index>(j, cols); i < g.rows(); ++i) g(i, j) = 0.0f;
}

// Lower Cholesky (A = L L', L in the lower triangle of column-major storage, so L's columns are contiguous),
// left-looking by blocks of 4 columns. The block's update A(jb:, jb..jb+3) -= L(jb:, :jb) L(jb..jb+3, :jb)'
// runs down the rows, 8 per vector and RC vectors per pass, with L(jb + c, k) broadcast: no horizontal sums
// (the dot-product form of cholesky_upper needs one per entry). Then the block's 4 columns are factored in
// turn (axpy, sqrt, scale), again down the rows. Fixed order: deterministic. n % 4 == 0.
template <int RC>
__attribute__((target("avx512f,fma"))) inline void chol_update(double* m, Eigen::Index ld, int jb, int r0, int n) {
  __mmask8 mask[RC];
  __m512d acc[RC][4];
  for (int rc = 0; rc < RC; ++rc) {
    mask[rc] = rows_mask(n - (r0 + 8 * rc));
    for (int c = 0; c < 4; ++c) acc[rc][c] = _mm512_maskz_loadu_pd(mask[rc], m + (jb + c) * ld + r0 + 8 * rc);
  }
  for (int k = 0; k < jb; ++k) {
    const double* lk = m + k * ld;
    const __m512d b0 = _mm512_set1_pd(lk[jb]), b1 = _mm512_set1_pd(lk[jb + 1]), b2 = _mm512_set1_pd(lk[jb + 2]),
                  b3 = _mm512_set1_pd(lk[jb + 3]);
    for (int rc = 0; rc < RC; ++rc) {
      const __m512d v = _mm512_maskz_loadu_pd(mask[rc], lk + r0 + 8 * rc);
      acc[rc][0] = _mm512_fnmadd_pd(v, b0, acc[rc][0]);
      acc[rc][1] = _mm512_fnmadd_pd(v, b1, acc[rc][1]);
      acc[rc][2] = _mm512_fnmadd_pd(v, b2, acc[rc][2]);
      acc[rc][3] = _mm512_fnmadd_pd(v, b3, acc[rc][3]);
    }
  }
  for (int rc = 0; rc < RC; ++rc)
    for (int c = 0; c < 4; ++c) _mm512_mask_storeu_pd(m + (jb + c) * ld + r0 + 8 * rc, mask[rc], acc[rc][c]);
}

__attribute__((target("avx512f,fma"))) bool cholesky_lower_avx512(Eigen::MatrixXd& a) {
  const int n = static_cast<int>(a.rows());
  const Eigen::Index ld = a.rows();
  double* m = a.data();
  for (int jb = 0; jb < n; jb += 4) {
    int r0 = jb;
    for (; r0 + 32 <= n; r0 += 32) chol_update<4>(m, ld, jb, r0, n);
    for (; r0 < n; r0 += 8) chol_update<1>(m, ld, jb, r0, n);
    for (int c = 0; c < 4; ++c) {
      const int j = jb + c;
      double* col = m + j * ld;
      // col(j:) -= sum_{c2 < c} L(j, jb + c2) L(j:, jb + c2)
      for (int c2 = 0; c2 < c; ++c2) {
        const double* l2 = m + (jb + c2) * ld;
        const __m512d f = _mm512_set1_pd(l2[j]);
        for (int r = j; r < n; r += 8) {
          const __mmask8 mk = rows_mask(n - r);
          _mm512_mask_storeu_pd(col + r, mk,
                                _mm512_fnmadd_pd(_mm512_maskz_loadu_pd(mk, l2 + r), f, _mm512_maskz_loadu_pd(mk, col + r)));
        }
      }
      const double d = col[j];
      if (!(d > 0.0) || !std::isfinite(d)) return false;
      const double ljj = std::sqrt(d);
      col[j] = ljj;
      const __m512d inv = _mm512_set1_pd(1.0 / ljj);
      for (int r = j + 1; r < n; r += 8) {
        const __mmask8 mk = rows_mask(n - r);
        _mm512_mask_storeu_pd(col + r, mk, _mm512_mul_pd(_mm512_maskz_loadu_pd(mk, col + r), inv));
      }
    }
  }
  return true;
}

// p + c with the product p rounded first: the empty asm keeps GCC from contracting the two into an FMA.
__attribute__((target("avx512f"))) inline __m512d add_rounded(__m512d p, __m512d c) {
  asm("" : "+v"(p));
  return _mm512_add_pd(p, c);
}

// y = A(0..rows-1, :) x as Eigen's column-major GEMV computes `y.noalias() = a.topRows(rows) * x` (Eigen 3.4 without
// FMA, as this library is built): per row one sum from 0 over the columns in order, each product rounded before
// it is added. Here 8 rows per vector, so the same sums bit for bit.
__attribute__((target("avx512f"))) void gemv_cols_avx512(const Eigen::MatrixXd& a, int rows, const double* x, double* y) {
  const int cols = static_cast<int>(a.cols());
  const Eigen::Index lda = a.rows();
  for (int r = 0; r < rows; r += 32) {
    __mmask8 mk[4];
    __m512d c[4];
    for (int v = 0; v < 4; ++v) {
      mk[v] = rows_mask(rows - r - 8 * v);
      c[v] = _mm512_setzero_pd();
    }
    const double* col = a.data() + r;
    for (int j = 0; j < cols; ++j, col += lda) {
      const __m512d b = _mm512_set1_pd(x[j]);
      for (int v = 0; v < 4; ++v) c[v] = add_rounded(_mm512_mul_pd(_mm512_maskz_loadu_pd(mk[v], col + 8 * v), b), c[v]);
    }
    for (int v = 0; v < 4; ++v) _mm512_mask_storeu_pd(y + r + 8 * v, mk[v], c[v]);
  }
}

// y -= A(0..k-1, :)' x as Eigen's row-major GEMV computes `y -= a.topRows(k).transpose() * x` (SSE2 packets of 2,
// no FMA): per output two sums from 0, over the even and over the odd k in order, products rounded on their own;
// then (even + odd), plus the last product for an odd k; then subtracted. Here 8 outputs per vector, read from
// at = A' (at(i, kk) = a(kk, i): a row of A is a column of at), so the same sums bit for bit.
__attribute__((target("avx512f"))) void gemv_rows_sub_avx512(const Eigen::MatrixXd& at, int k, const double* x,
                                                             double* y) {
  const int outs = static_cast<int>(at.rows());
  const Eigen::Index ldt = at.rows();
  for (int i = 0; i < outs; i += 8) {
    const __mmask8 mk = rows_mask(outs - i);
    __m512d ce = _mm512_setzero_pd(), co = _mm512_setzero_pd();
    const double* col = at.data() + i;
    int kk = 0;
    for (; kk + 2 <= k; kk += 2, col += 2 * ldt) {
      ce = add_rounded(_mm512_mul_pd(_mm512_maskz_loadu_pd(mk, col), _mm512_set1_pd(x[kk])), ce);
      co = add_rounded(_mm512_mul_pd(_mm512_maskz_loadu_pd(mk, col + ldt), _mm512_set1_pd(x[kk + 1])), co);
    }
    __m512d cc = _mm512_add_pd(ce, co);
    if (kk < k) cc = add_rounded(_mm512_mul_pd(_mm512_maskz_loadu_pd(mk, col), _mm512_set1_pd(x[kk])), cc);
    _mm512_mask_storeu_pd(y + i, mk, _mm512_sub_pd(_mm512_maskz_loadu_pd(mk, y + i), cc));
  }
}
#endif

}  // namespace

// use_avx512()'s answer once known (-1: not yet): an inference call asks it once, and the function calls and static
// guards behind it had cost 2-4% of a call. set_avx512 and force_portable (tests, single-threaded) reset it.
std::atomic<int> g_avx512_answer{-1};

bool use_avx512() {
  int a = g_avx512_answer.load(std::memory_order_relaxed);
  if (a < 0) {
    a = use_avx2() && cpu_avx512() && avx512_wanted() ? 1 : 0;
    g_avx512_answer.store(a, std::memory_order_relaxed);
  }
  return a != 0;
}

void reset_avx512_answer() { g_avx512_answer.store(-1, std::memory_order_relaxed); }

void set_avx512(Avx512 mode) {
  g_avx512_mode.store(static_cast<int>(mode), std::memory_order_relaxed);
  reset_avx512_answer();
}

double forward_float(const TrainNetF& net, const float* xt, const float* t, int n, int ld, float* a, float* e,
                     double stop) {
#ifdef FS_LEARN_HAVE_AVX512_KERNELS
  if (use_avx2() && net.n_in <= kMaxRegInputs && net.n_out <= 4 && ld % 8 == 0) {
    if (!use_avx512()) return forward_float_avx2(net, xt, t, n, ld, a, e, stop);
    if (net.n_out == 2 && net.n_in == 2) return forward_float_avx512<2, 2>(net, xt, t, n, ld, a, e, stop);
    if (net.n_out == 2 && net.n_in == 4) return forward_float_avx512<4, 2>(net, xt, t, n, ld, a, e, stop);
    return forward_float_avx512<0, 0>(net, xt, t, n, ld, a, e, stop);
  }
#endif
  return forward_float_portable(net, xt, t, n, ld, a, e);
}

void gram_lower_train(const Eigen::MatrixXf& a, Eigen::MatrixXf& g, Eigen::Index nonzero_cols) {
#ifdef FS_LEARN_HAVE_AVX512_KERNELS
  if (use_avx512() && a.rows() % 8 == 0) {
    g.resize(a.cols(), a.cols());
    gram_lower_avx512(a, static_cast<int>(nonzero_cols < 0 ? a.cols() : std::min(nonzero_cols, a.cols())), g);
    return;
  }
#endif
  gram_lower(a, g);
}

void schur_update_upper_train(const Eigen::MatrixXd& b, const Eigen::MatrixXd& y, const Eigen::MatrixXd& wcols, int nh,
                              Eigen::MatrixXd& s) {
#ifdef FS_LEARN_HAVE_AVX512_KERNELS
  if (use_avx512() && wcols.rows() == y.rows() && y.rows() >= s.rows()) {
    schur_update_upper_avx512(b, y, wcols, nh, s);
    return;
  }
#endif
  schur_update_upper(b, y, wcols, nh, s);
}

void hidden_columns(Eigen::MatrixXf& m, const HiddenColumns& hc) {
#ifdef FS_LEARN_HAVE_AVX512_KERNELS
  if (use_avx512()) {
    hidden_columns_avx512(m, hc);
    return;
  }
#endif
  const Eigen::Index n = hc.n;
  const Eigen::Map<const Eigen::MatrixXf> xt(hc.xt, hc.ldx, hc.n_in);
  for (int h = 0; h < hc.n_hidden; ++h) {
    const auto a = m.col(hc.count() + h).head(n).array();
    auto d = m.col(h + hc.n_hidden * hc.n_in).head(n).array();
    if (hc.logistic) {
      d = a * (1.0f - a);
    } else {
      d = 1.0f - a.square();
    }
    for (int i = 0; i < hc.n_in; ++i) m.col(h + hc.n_hidden * i).head(n).array() = d * xt.col(i).head(n).array();
  }
}

void solve_right_upper_train(const Eigen::MatrixXd& u, Eigen::MatrixXd& y) {
#ifdef FS_LEARN_HAVE_AVX512_KERNELS
  if (use_avx512()) {
    solve_right_upper_avx512(u, y);
    return;
  }
#endif
  solve_right_upper(u, y);
}

void gemv_cols_train(const Eigen::MatrixXd& a, int rows, const double* x, double* y) {
#ifdef FS_LEARN_HAVE_AVX512_KERNELS
  if (use_avx512()) {
    gemv_cols_avx512(a, rows, x, y);
    return;
  }
#endif
  Eigen::Map<Eigen::VectorXd>(y, rows).noalias() = a.topRows(rows) * Eigen::Map<const Eigen::VectorXd>(x, a.cols());
}

void gemv_rows_sub_train(const Eigen::MatrixXd& a, const Eigen::MatrixXd& at, int k, const double* x, double* y) {
#ifdef FS_LEARN_HAVE_AVX512_KERNELS
  if (use_avx512()) {
    gemv_rows_sub_avx512(at, k, x, y);
    return;
  }
#endif
  Eigen::Map<Eigen::VectorXd>(y, a.cols()).noalias() -= a.topRows(k).transpose() * Eigen::Map<const Eigen::VectorXd>(x, k);
}

bool cholesky_lower(Eigen::MatrixXd& a) {
#ifdef FS_LEARN_HAVE_AVX512_KERNELS
  if (use_avx512() && a.rows() % 4 == 0) return cholesky_lower_avx512(a);
#endif
  Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>, Eigen::Lower> llt(a);
  return llt.info() == Eigen::Success;
}

}  // namespace fs::learn::simd

#include "fs/learn/simd_train_kernels.h"

#include <cmath>

#include "simd_x86.h"

namespace fs::learn::simd {
namespace {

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

#ifdef FS_LEARN_HAVE_AVX2_KERNELS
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
#endif

}  // namespace

double forward_float(const TrainNetF& net, const float* xt, const float* t, int n, int ld, float* a, float* e,
                     double stop) {
#ifdef FS_LEARN_HAVE_AVX2_KERNELS
  if (use_avx2() && net.n_in <= kMaxRegInputs && net.n_out <= 4 && ld % 8 == 0)
    return forward_float_avx2(net, xt, t, n, ld, a, e, stop);
#endif
  return forward_float_portable(net, xt, t, n, ld, a, e);
}

void hidden_columns(Eigen::MatrixXf& m, const HiddenColumns& hc) {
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

}  // namespace fs::learn::simd

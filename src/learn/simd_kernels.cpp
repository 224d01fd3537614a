#include "fs/learn/simd_kernels.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define FS_LEARN_HAVE_AVX2_KERNELS 1
#endif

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

// Dot products of column blocks: a tile of 4 columns r x 3 columns q keeps 12 accumulators and the 3 q
// columns in registers (15 of the 16 ymm), 7 loads per 12 FMAs. Fixed summation order: deterministic.
__attribute__((target("avx2,fma"))) void gram_lower_avx2(const Eigen::MatrixXf& a, Eigen::MatrixXf& g) {
  const int rows = static_cast<int>(a.rows()), cols = static_cast<int>(a.cols());
  const float* base = a.data();
  const Eigen::Index lda = a.rows(), ldg = g.rows();
  float* out = g.data();
  for (int q = 0; q < cols; q += 3) {
    const float* x0 = base + q * lda;
    const float* x1 = x0 + lda;
    const float* x2 = x1 + lda;
    for (int r = q / 4 * 4; r < cols; r += 4) {
      const float* y0 = base + r * lda;
      const float* y1 = y0 + lda;
      const float* y2 = y1 + lda;
      const float* y3 = y2 + lda;
      __m256 c[4][3];
      for (auto& row : c)
        for (auto& v : row) v = _mm256_setzero_ps();
      for (int k = 0; k < rows; k += 8) {
        const __m256 q0 = _mm256_loadu_ps(x0 + k), q1 = _mm256_loadu_ps(x1 + k), q2 = _mm256_loadu_ps(x2 + k);
        const float* ys[4] = {y0 + k, y1 + k, y2 + k, y3 + k};
        for (int i = 0; i < 4; ++i) {
          const __m256 y = _mm256_loadu_ps(ys[i]);
          c[i][0] = _mm256_fmadd_ps(y, q0, c[i][0]);
          c[i][1] = _mm256_fmadd_ps(y, q1, c[i][1]);
          c[i][2] = _mm256_fmadd_ps(y, q2, c[i][2]);
        }
      }
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 3; ++j)
          if (r + i >= q + j) out[(r + i) + (q + j) * ldg] = hsum(c[i][j]);
    }
  }
}

// Left-looking (column) Cholesky: column j of L is A(j:, j) - L(j:, :j) L(j, :j)', then scaled. Rows in
// chunks of 16 (4 ymm accumulators), each k a broadcast of L(j, k) and 4 FMAs. Fixed order: deterministic.
__attribute__((target("avx2,fma"))) bool cholesky_lower_avx2(Eigen::MatrixXd& a) {
  const int n = static_cast<int>(a.rows());
  const Eigen::Index ld = a.rows();
  double* m = a.data();
  for (int j = 0; j < n; ++j) {
    const double* rowj = m + j;  // L(j, k) = rowj[k * ld]
    int i = j;
    for (; i + 16 <= n; i += 16) {
      double* c = m + i + j * ld;
      __m256d s0 = _mm256_loadu_pd(c), s1 = _mm256_loadu_pd(c + 4), s2 = _mm256_loadu_pd(c + 8),
              s3 = _mm256_loadu_pd(c + 12);
      for (int k = 0; k < j; ++k) {
        const __m256d b = _mm256_broadcast_sd(rowj + k * ld);
        const double* l = m + i + k * ld;
        s0 = _mm256_fnmadd_pd(_mm256_loadu_pd(l), b, s0);
        s1 = _mm256_fnmadd_pd(_mm256_loadu_pd(l + 4), b, s1);
        s2 = _mm256_fnmadd_pd(_mm256_loadu_pd(l + 8), b, s2);
        s3 = _mm256_fnmadd_pd(_mm256_loadu_pd(l + 12), b, s3);
      }
      _mm256_storeu_pd(c, s0);
      _mm256_storeu_pd(c + 4, s1);
      _mm256_storeu_pd(c + 8, s2);
      _mm256_storeu_pd(c + 12, s3);
    }
    for (; i + 4 <= n; i += 4) {
      double* c = m + i + j * ld;
      __m256d s0 = _mm256_loadu_pd(c);
      for (int k = 0; k < j; ++k) s0 = _mm256_fnmadd_pd(_mm256_loadu_pd(m + i + k * ld), _mm256_broadcast_sd(rowj + k * ld), s0);
      _mm256_storeu_pd(c, s0);
    }
    for (; i < n; ++i) {
      double s = m[i + j * ld];
      for (int k = 0; k < j; ++k) s -= m[i + k * ld] * rowj[k * ld];
      m[i + j * ld] = s;
    }
    const double d = m[j + j * ld];
    if (!(d > 0.0) || !std::isfinite(d)) return false;
    const double r = std::sqrt(d);
    m[j + j * ld] = r;
    const double inv = 1.0 / r;
    for (int q = j + 1; q < n; ++q) m[q + j * ld] *= inv;
  }
  return true;
}

// tanh(x) = sign(x) em1 / (em1 + 2), em1 = exp(2|x|) - 1 = 2^k (1 + q) - 1 with q = exp(r) - 1 (Taylor to r^7,
// |r| <= ln2/2) so that small |x| keeps its relative accuracy; |x| clamped at 9 (tanh = 1 in float).
__attribute__((target("avx2,fma"))) inline __m256 tanh8(__m256 x) {
  const __m256 sign_mask = _mm256_set1_ps(-0.0f);
  const __m256 sign = _mm256_and_ps(x, sign_mask);
  const __m256 a = _mm256_min_ps(_mm256_andnot_ps(sign_mask, x), _mm256_set1_ps(9.0f));
  const __m256 y = _mm256_add_ps(a, a);
  const __m256 k = _mm256_round_ps(_mm256_mul_ps(y, _mm256_set1_ps(1.44269504088896341f)),
                                   _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
  __m256 r = _mm256_fnmadd_ps(k, _mm256_set1_ps(0.693145751953125f), y);
  r = _mm256_fnmadd_ps(k, _mm256_set1_ps(1.42860682030941723e-6f), r);
  __m256 p = _mm256_set1_ps(1.0f / 5040);
  p = _mm256_fmadd_ps(p, r, _mm256_set1_ps(1.0f / 720));
  p = _mm256_fmadd_ps(p, r, _mm256_set1_ps(1.0f / 120));
  p = _mm256_fmadd_ps(p, r, _mm256_set1_ps(1.0f / 24));
  p = _mm256_fmadd_ps(p, r, _mm256_set1_ps(1.0f / 6));
  p = _mm256_fmadd_ps(p, r, _mm256_set1_ps(0.5f));
  p = _mm256_fmadd_ps(p, r, _mm256_set1_ps(1.0f));
  const __m256 q = _mm256_mul_ps(p, r);
  const __m256 two_k = _mm256_castsi256_ps(_mm256_slli_epi32(_mm256_add_epi32(_mm256_cvtps_epi32(k), _mm256_set1_epi32(127)), 23));
  const __m256 em1 = _mm256_fmadd_ps(two_k, q, _mm256_sub_ps(two_k, _mm256_set1_ps(1.0f)));
  const __m256 t = _mm256_div_ps(em1, _mm256_add_ps(em1, _mm256_set1_ps(2.0f)));
  return _mm256_or_ps(t, sign);
}

__attribute__((target("avx2,fma"))) void fused_net_avx2(const FusedNet& n, const float* x, float out[2]) {
  __m256 o0 = _mm256_setzero_ps(), o1 = _mm256_setzero_ps();
  for (int h = 0; h < n.n_pad; h += 8) {
    __m256 z = _mm256_loadu_ps(n.b1 + h);
    for (int i = 0; i < n.n_in; ++i) z = _mm256_fmadd_ps(_mm256_loadu_ps(n.w1t + i * n.n_pad + h), _mm256_set1_ps(x[i]), z);
    z = tanh8(z);
    o0 = _mm256_fmadd_ps(_mm256_loadu_ps(n.w2 + h), z, o0);
    o1 = _mm256_fmadd_ps(_mm256_loadu_ps(n.w2 + n.n_pad + h), z, o1);
  }
  out[0] += hsum(o0) + n.b2[0];
  out[1] += hsum(o1) + n.b2[1];
}

__attribute__((target("avx2,fma"))) void tanh_avx2_impl(const float* in, float* out, int n) {
  for (int i = 0; i < n; i += 8) _mm256_storeu_ps(out + i, tanh8(_mm256_loadu_ps(in + i)));
}
#endif

void fused_net_portable(const FusedNet& n, const float* x, float out[2]) {
  alignas(32) float z[512];
  const int np = n.n_pad;
  std::copy(n.b1, n.b1 + np, z);
  for (int i = 0; i < n.n_in; ++i) {
    const float xi = x[i];
    const float* w = n.w1t + i * np;
    for (int h = 0; h < np; ++h) z[h] += w[h] * xi;
  }
  Eigen::Map<Eigen::ArrayXf> zm(z, np);
  zm = zm.tanh();
  const Eigen::Map<const Eigen::VectorXf> w0(n.w2, np), w1(n.w2 + np, np);
  out[0] += w0.dot(zm.matrix()) + n.b2[0];
  out[1] += w1.dot(zm.matrix()) + n.b2[1];
}

}  // namespace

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

}  // namespace fs::learn::simd

namespace fs::learn::simd {

void fused_net(const FusedNet& net, const float* x, float out[2]) {
#ifdef FS_LEARN_HAVE_AVX2_KERNELS
  if (use_avx2()) return fused_net_avx2(net, x, out);
#endif
  fused_net_portable(net, x, out);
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

bool cholesky_lower(Eigen::MatrixXd& a) {
#ifdef FS_LEARN_HAVE_AVX2_KERNELS
  if (use_avx2()) return cholesky_lower_avx2(a);
#endif
  // Eigen's in-place LLT on the lower triangle (no copy, no allocation).
  Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(a);
  return llt.info() == Eigen::Success;
}

}  // namespace fs::learn::simd

// The float training path's kernels against double references, on each path the CPU offers: AVX2+FMA and
// portable.
#include "fs/learn/simd_train_kernels.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>
#include <random>
#include <tuple>
#include <vector>

#include "fs/learn/mlp.h"
#include "test_util.h"

namespace fs::learn {
namespace {

enum class Path { kAvx2, kPortable };

class TrainKernelPaths : public ::testing::TestWithParam<Path> {
 protected:
  void SetUp() override {
    simd::force_portable(GetParam() == Path::kPortable);
    if (GetParam() == Path::kAvx2 && !simd::use_avx2()) GTEST_SKIP() << "CPU without AVX2+FMA";
  }
  void TearDown() override { simd::force_portable(false); }
};

// Against Mlp::forward_scaled in double: activations and errors to float accuracy, zeros in the padding rows
// (they are rows of M), the SSE; tanh and logistic, a sample count that is not a multiple of 8.
TEST_P(TrainKernelPaths, FloatForwardPassEqualsTheMlp) {
  for (const Activation act : {Activation::kTanh, Activation::kLogistic}) {
    const int n = 29, ld = 32, ni = 2, nh = 13, no = 2;
    Mlp net(ni, nh, no, act);
    std::mt19937_64 rng(8);
    net.init_nguyen_widrow(rng);
    std::uniform_real_distribution<double> u(-1.5, 1.5);
    std::vector<float> xt(ni * ld, 0.0f), t(no * ld, 0.0f), a(nh * ld, 9.0f), e(no * ld, 9.0f);
    for (int s = 0; s < n; ++s) {
      for (int i = 0; i < ni; ++i) xt[i * ld + s] = static_cast<float>(u(rng));
      for (int o = 0; o < no; ++o) t[o * ld + s] = static_cast<float>(u(rng));
    }
    const Eigen::VectorXf w = net.params().cast<float>();
    const simd::TrainNetF tn{w.data(), w.data() + nh * ni, w.data() + nh * (ni + 1), w.data() + nh * (ni + 1) + no * nh,
                             ni, nh, no, act == Activation::kLogistic};
    const double sse = simd::forward_float(tn, xt.data(), t.data(), n, ld, a.data(), e.data());
    double ref_sse = 0.0;
    for (int s = 0; s < n; ++s) {
      double x[ni], y[no];
      for (int i = 0; i < ni; ++i) x[i] = xt[i * ld + s];
      net.forward_scaled(x, y);
      for (int o = 0; o < no; ++o) {
        const double err = y[o] - t[o * ld + s];
        EXPECT_NEAR(e[o * ld + s], err, 2e-6) << s;
        ref_sse += err * err;
      }
      for (int h = 0; h < nh; ++h) {
        double zz = net.b1()[h];
        for (int i = 0; i < ni; ++i) zz += net.w1()(h, i) * x[i];
        EXPECT_NEAR(a[h * ld + s], Mlp::act(act, zz), 5e-7) << s << " " << h;
      }
    }
    for (int s = n; s < ld; ++s) {
      for (int o = 0; o < no; ++o) EXPECT_EQ(e[o * ld + s], 0.0f);
      for (int h = 0; h < nh; ++h) EXPECT_EQ(a[h * ld + s], 0.0f);
    }
    EXPECT_NEAR(sse, ref_sse, 1e-5 * ref_sse);
  }
}

// B's columns of M from its A columns: f'(a) x_i and f'(a) for tanh and logistic, each product and difference
// rounded on its own (the values the trainer's trajectory rests on), and the padding rows left alone (f'(0) = 1
// there); row counts with and without a last partial vector.
TEST(HiddenColumns, AreTheDerivativeProductsAndKeepPaddingRows) {
  std::mt19937 rng(22);
  std::uniform_real_distribution<float> u(-1, 1);
  for (const bool logistic : {false, true})
    for (const auto& [n, ld, ni, nh] : {std::tuple{668, 672, 2, 36}, std::tuple{29, 32, 3, 5}, std::tuple{96, 96, 4, 7},
                                             std::tuple{41, 48, 2, 9}}) {
      const int nb = nh * (ni + 1);
      Eigen::MatrixXf m = Eigen::MatrixXf::Constant(ld, nb + nh + 3, 5.0f), xt = Eigen::MatrixXf::Zero(ld, ni);
      for (int s = 0; s < n; ++s) {
        for (int i = 0; i < ni; ++i) xt(s, i) = u(rng);
        for (int h = 0; h < nh; ++h) m(s, nb + h) = logistic ? 0.5f + 0.5f * u(rng) : u(rng);
      }
      const simd::HiddenColumns hc{xt.data(), xt.rows(), n, ni, nh, logistic};
      simd::hidden_columns(m, hc);
      int wrong = 0;
      for (int s = 0; s < n; ++s)
        for (int h = 0; h < nh; ++h) {
          const float a = m(s, nb + h), d = logistic ? a * (1.0f - a) : 1.0f - a * a;
          wrong += m(s, h + nh * ni) != d;
          for (int i = 0; i < ni; ++i) wrong += m(s, h + nh * i) != d * xt(s, i);
        }
      EXPECT_EQ(wrong, 0) << n << (logistic ? " logistic" : " tanh");
      if (ld > n) {
        EXPECT_EQ(m.bottomRows(ld - n).leftCols(nb).cwiseAbs().minCoeff(), 5.0f) << n;  // untouched
      }
      const float a = m(n - 1, nb), d = logistic ? a * (1.0f - a) : 1.0f - a * a;
      EXPECT_EQ(m(n - 1, nh * ni), d);
      EXPECT_EQ(m(n - 1, 0), d * xt(n - 1, 0));
    }
}

// Row counts that are and are not multiples of the 256-row block; column counts whose tiles overhang the matrix.
TEST_P(TrainKernelPaths, GramLowerEqualsTheProduct) {
  std::mt19937 rng(6);
  std::uniform_real_distribution<float> u(-1, 1);
  for (int rows : {8, 40, 264, 672})
    for (int cols : {5, 12, 36, 60, 156}) {
      Eigen::MatrixXf a = Eigen::MatrixXf::Zero(rows, cols);
      for (int c = 0; c < cols - 5; ++c)
        for (int r = 0; r < rows - 3; ++r) a(r, c) = u(rng);
      Eigen::MatrixXf g;
      simd::gram_lower(a, g);
      ASSERT_EQ(g.rows(), cols);
      EXPECT_LT(test::gram_lower_error(a, g), 2e-6 * rows) << rows << " x " << cols;
    }
}

// A stop below the SSE: the AVX2 path returns a partial SSE >= stop after fewer samples, and the full SSE is >= it;
// a stop above the SSE changes nothing (LmTrainer rejects a trial step on either result alike).
TEST_P(TrainKernelPaths, FloatForwardPassStopsOnceTheSseReachesStop) {
  const int n = 300, ld = 304, ni = 2, nh = 12, no = 2;
  Mlp net(ni, nh, no, Activation::kTanh);
  std::mt19937_64 rng(9);
  net.init_nguyen_widrow(rng);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  std::vector<float> xt(ni * ld, 0.0f), t(no * ld, 0.0f), a(nh * ld), e(no * ld);
  for (int s = 0; s < n; ++s) {
    for (int i = 0; i < ni; ++i) xt[i * ld + s] = static_cast<float>(u(rng));
    for (int o = 0; o < no; ++o) t[o * ld + s] = static_cast<float>(u(rng));
  }
  const Eigen::VectorXf w = net.params().cast<float>();
  const simd::TrainNetF tn{w.data(), w.data() + nh * ni, w.data() + nh * (ni + 1), w.data() + nh * (ni + 1) + no * nh,
                           ni, nh, no, false};
  const double full = simd::forward_float(tn, xt.data(), t.data(), n, ld, a.data(), e.data());
  const std::vector<float> a_full = a, e_full = e;
  EXPECT_EQ(simd::forward_float(tn, xt.data(), t.data(), n, ld, a.data(), e.data(), full * 1.0001), full);
  EXPECT_EQ(a, a_full);
  EXPECT_EQ(e, e_full);
  EXPECT_EQ(simd::forward_float(tn, xt.data(), t.data(), n, ld, a.data(), e.data(), full), full);
  const double stop = 0.2 * full;
  std::fill(e.begin(), e.end(), 9.0f);
  const double part = simd::forward_float(tn, xt.data(), t.data(), n, ld, a.data(), e.data(), stop);
  EXPECT_GE(part, stop);
  EXPECT_LE(part, full);
  if (GetParam() != Path::kPortable) {
    EXPECT_LT(part, full);
    EXPECT_EQ(e[(no - 1) * ld + n - 1], 9.0f) << "the last sample's error was computed: no early stop";
  }
}

// The copies out of the float Gram matrix: every entry in range (the upper triangle only with `upper`) is the
// transposed source entry, exactly; everything else in dst keeps its value. Sizes with partial 8 x 8 blocks and a
// source offset, as LmTrainer calls it.
TEST_P(TrainKernelPaths, TransposedToDoubleCopiesTheRangeAndNothingElse) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<float> u(-1, 1);
  for (const auto& [rows, cols] : {std::pair{108, 108}, std::pair{108, 37}, std::pair{37, 37}, std::pair{5, 13}, std::pair{1, 1}}) {
    for (bool upper : {false, true}) {
      Eigen::MatrixXf src(cols + 19, rows + 11);
      for (Eigen::Index i = 0; i < src.size(); ++i) src.data()[i] = u(rng);
      Eigen::MatrixXd dst = Eigen::MatrixXd::Constant(rows + 4, cols + 2, 7.0);
      const int off = 3;  // source rows from 3 on
      simd::transposed_to_double(src.data() + off, src.rows(), rows, cols, upper, dst.data(), dst.rows());
      int wrong = 0;
      for (int c = 0; c < dst.cols(); ++c)
        for (int r = 0; r < dst.rows(); ++r) {
          const bool in = r < rows && c < cols && (!upper || r <= c);
          wrong += dst(r, c) != (in ? static_cast<double>(src(off + c, r)) : 7.0);
        }
      EXPECT_EQ(wrong, 0) << rows << " x " << cols << (upper ? " upper" : "");
    }
  }
}

INSTANTIATE_TEST_SUITE_P(SimdTrainKernels, TrainKernelPaths, ::testing::Values(Path::kAvx2, Path::kPortable),
                         [](const auto& info) { return info.param == Path::kAvx2 ? "avx2" : "portable"; });

}  // namespace
}  // namespace fs::learn

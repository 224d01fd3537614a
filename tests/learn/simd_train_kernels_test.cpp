// The float training path's kernels against double references, on each path the CPU offers: AVX2+FMA
// (AVX-512 off), AVX-512 (forced on where the CPU has it) and portable.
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

enum class Path { kAvx2, kAvx512, kPortable };

// Whether the AVX-512 kernels run when switched on (the CPU has them), for the tests that compare both paths.
bool cpu_runs_avx512() {
  simd::set_avx512(simd::Avx512::kOn);
  const bool on = simd::use_avx512();
  simd::set_avx512(simd::Avx512::kDefault);
  return on;
}

class TrainKernelPaths : public ::testing::TestWithParam<Path> {
 protected:
  void SetUp() override {
    simd::force_portable(GetParam() == Path::kPortable);
    simd::set_avx512(GetParam() == Path::kAvx512 ? simd::Avx512::kOn : simd::Avx512::kOff);
    if (GetParam() == Path::kAvx512 && !simd::use_avx512()) GTEST_SKIP() << "CPU without AVX-512F";
  }
  void TearDown() override {
    simd::force_portable(false);
    simd::set_avx512(simd::Avx512::kDefault);
  }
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

// The AVX-512 forward pass must reproduce the AVX2 one bit for bit (activations, errors, SSE), so the trainer's
// trajectory does not depend on which one ran: row counts with and without a last 8-sample half, padding rows.
TEST(FloatForwardPass, Avx512IsBitwiseTheAvx2Pass) {
  if (!simd::use_avx2()) GTEST_SKIP() << "CPU without AVX2";
  if (!cpu_runs_avx512()) GTEST_SKIP() << "CPU without AVX-512F";
  // 2 and 4 inputs with 2 outputs: the kernels with constant counts; 3 inputs, 1 output: the general one.
  for (const auto& [ni, no] : {std::pair{2, 2}, std::pair{4, 2}, std::pair{3, 1}})
  for (const Activation act : {Activation::kTanh, Activation::kLogistic})
    for (const auto& [n, ld] : {std::pair{29, 32}, std::pair{37, 40}, std::pair{668, 672}, std::pair{96, 96}}) {
      const int nh = 36;
      Mlp net(ni, nh, no, act);
      std::mt19937_64 rng(static_cast<std::uint64_t>(n));
      net.init_nguyen_widrow(rng);
      std::uniform_real_distribution<double> u(-1.0, 1.0);
      std::vector<float> xt(ni * ld, 0.0f), t(no * ld, 0.0f);
      for (int s = 0; s < n; ++s) {
        for (int i = 0; i < ni; ++i) xt[i * ld + s] = static_cast<float>(u(rng));
        for (int o = 0; o < no; ++o) t[o * ld + s] = static_cast<float>(u(rng));
      }
      const Eigen::VectorXf w = (3.0 * net.params()).cast<float>();  // larger pre-activations: tanh's whole range
      const simd::TrainNetF tn{w.data(), w.data() + nh * ni, w.data() + nh * (ni + 1), w.data() + nh * (ni + 1) + no * nh,
                               ni, nh, no, act == Activation::kLogistic};
      std::vector<float> a2(nh * ld, 9.0f), e2(no * ld, 9.0f), a5(nh * ld, 7.0f), e5(no * ld, 7.0f);
      simd::set_avx512(simd::Avx512::kOff);
      const double sse2 = simd::forward_float(tn, xt.data(), t.data(), n, ld, a2.data(), e2.data());
      simd::set_avx512(simd::Avx512::kOn);
      const double sse5 = simd::forward_float(tn, xt.data(), t.data(), n, ld, a5.data(), e5.data());
      simd::set_avx512(simd::Avx512::kDefault);
      EXPECT_EQ(sse5, sse2) << n << " " << ni << " " << no;
      EXPECT_EQ(a5, a2) << n << " " << ni << " " << no;
      EXPECT_EQ(e5, e2) << n << " " << ni << " " << no;
    }
}

// The AVX-512 Schur kernels must give the AVX2 kernels' Y U^-1 and upper triangle of S bit for bit (same
// trajectory whichever runs), for sizes whose 16 x 12 tiles overhang (m not a multiple of 16 or 12, a column tail) and Y's padding rows.
TEST(SchurKernels, Avx512IsBitwiseTheAvx2Kernels) {
  if (!simd::use_avx2()) GTEST_SKIP() << "CPU without AVX2";
  if (!cpu_runs_avx512()) GTEST_SKIP() << "CPU without AVX-512F";
  std::mt19937 rng(13);
  std::normal_distribution<double> nd;
  for (const auto& [m, k, nh] : {std::tuple{108, 37, 36}, std::tuple{13, 5, 4}, std::tuple{50, 9, 7}, std::tuple{6, 1, 3},
                                 std::tuple{30, 11, 10}}) {
    const int mp = static_cast<int>(simd::padded(m, 8));
    Eigen::MatrixXd y = Eigen::MatrixXd::Zero(mp, k), wcols = Eigen::MatrixXd::Zero(mp, nh);
    for (int c = 0; c < k; ++c)
      for (int r = 0; r < m; ++r) y(r, c) = nd(rng);
    wcols.topRows(m).setRandom();
    Eigen::MatrixXd u = Eigen::MatrixXd::Zero(k, k);
    for (int c = 0; c < k; ++c) {
      for (int r = 0; r < c; ++r) u(r, c) = 0.3 * nd(rng);
      u(c, c) = 1.0 + std::abs(nd(rng));
    }
    Eigen::MatrixXd y2 = y, y5 = y;
    simd::set_avx512(simd::Avx512::kOff);
    simd::solve_right_upper_train(u, y2);
    simd::set_avx512(simd::Avx512::kOn);
    simd::solve_right_upper_train(u, y5);
    EXPECT_TRUE(y5 == y2) << m << " " << k;
    EXPECT_FALSE(y5 == y);
    const Eigen::MatrixXd b = Eigen::MatrixXd::Random(m, m);
    Eigen::MatrixXd s2 = Eigen::MatrixXd::Constant(m, m, 7.0), s5 = s2;
    simd::set_avx512(simd::Avx512::kOff);
    simd::schur_update_upper_train(b, y, wcols, nh, s2);
    simd::set_avx512(simd::Avx512::kOn);
    simd::schur_update_upper_train(b, y, wcols, nh, s5);
    simd::set_avx512(simd::Avx512::kDefault);
    int differ = 0;
    for (int c = 0; c < m; ++c)
      for (int r = 0; r <= c; ++r) differ += s5(r, c) != s2(r, c);
    EXPECT_EQ(differ, 0) << m << " " << k;
    EXPECT_NE(s5(0, m - 1), 7.0);
  }
}

// The AVX-512 upper Cholesky (cholesky_upper from 64 rows on) must give the AVX2 kernel's U bit for bit (the
// trainer factors S with it), for sizes with 0-3 last rows after the blocks of 4 and a last partial vector of 8
// columns, leave the strict lower triangle alone and reject a matrix that is not positive definite wherever the
// failing pivot is.
TEST(UpperCholesky, Avx512IsBitwiseTheAvx2Kernel) {
  if (!simd::use_avx2()) GTEST_SKIP() << "CPU without AVX2";
  if (!cpu_runs_avx512()) GTEST_SKIP() << "CPU without AVX-512F";
  std::mt19937 rng(17);
  std::normal_distribution<double> nd;
  for (int n : {64, 65, 66, 67, 70, 77, 108, 182}) {
    Eigen::MatrixXd b(n, n + 3);
    for (Eigen::Index i = 0; i < b.size(); ++i) b.data()[i] = nd(rng);
    Eigen::MatrixXd spd = b * b.transpose() + 1e-3 * Eigen::MatrixXd::Identity(n, n);
    spd.triangularView<Eigen::StrictlyLower>().setConstant(7.0);
    Eigen::MatrixXd u2 = spd, u5 = spd;
    simd::set_avx512(simd::Avx512::kOff);
    ASSERT_TRUE(simd::cholesky_upper(u2)) << n;
    simd::set_avx512(simd::Avx512::kOn);
    ASSERT_TRUE(simd::cholesky_upper(u5)) << n;
    int differ = 0;
    for (int c = 0; c < n; ++c)
      for (int r = 0; r < n; ++r) differ += u5(r, c) != u2(r, c);
    EXPECT_EQ(differ, 0) << n;
    EXPECT_NE(u5(n - 1, n - 1), spd(n - 1, n - 1)) << n;
    for (int c = 0; c < n; ++c)
      for (int r = c + 1; r < n; ++r) ASSERT_EQ(u5(r, c), 7.0) << n;
    for (int k : {0, n / 2, n - 1}) {
      Eigen::MatrixXd bad = spd;
      bad(k, k) = -1.0;
      EXPECT_FALSE(simd::cholesky_upper(bad)) << n << " " << k;
      bad(k, k) = std::numeric_limits<double>::quiet_NaN();
      EXPECT_FALSE(simd::cholesky_upper(bad)) << n << " " << k;
    }
    simd::set_avx512(simd::Avx512::kDefault);
  }
}

// The Schur step's two GEMVs must give Eigen's results bit for bit on every path (the trainer's trajectory rests on
// them): the Schur shape of a 2-36-2 net, odd inner sizes and outputs that are not a multiple of 8.
TEST_P(TrainKernelPaths, GemvsAreBitwiseEigensProducts) {
  std::mt19937 rng(24);
  std::normal_distribution<double> nd;
  for (const auto& [rows, cols] : {std::pair{108, 37}, std::pair{45, 9}, std::pair{7, 3}, std::pair{33, 12}}) {
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(simd::padded(rows, 8), cols);
    for (int c = 0; c < cols; ++c)
      for (int r = 0; r < rows; ++r) a(r, c) = nd(rng);
    const Eigen::MatrixXd at = a.topRows(rows).transpose();
    Eigen::VectorXd x(cols), xr(rows), y(rows), yref(rows), z(cols);
    for (auto* v : {&x, &xr, &z})
      for (Eigen::Index i = 0; i < v->size(); ++i) (*v)[i] = nd(rng);
    simd::gemv_cols_train(a, rows, x.data(), y.data());
    yref.noalias() = a.topRows(rows) * x;
    EXPECT_TRUE(y == yref) << rows << " x " << cols;
    Eigen::VectorXd zref = z;
    simd::gemv_rows_sub_train(a, at, rows, xr.data(), z.data());
    zref.noalias() -= a.topRows(rows).transpose() * xr;
    EXPECT_TRUE(z == zref) << rows << " x " << cols;
    EXPECT_NE(y[0], 0.0);
  }
}

// B's columns of M from its A columns: the AVX-512 kernel must write the Eigen version's values bit for bit (the
// trainer's trajectory must not change), f'(a) x_i and f'(a) for tanh and logistic, and leave the padding rows
// alone (f'(0) = 1 there); row counts with and without a last partial vector.
TEST(HiddenColumns, Avx512IsBitwiseTheEigenVersionAndKeepsPaddingRows) {
  if (!cpu_runs_avx512()) GTEST_SKIP() << "CPU without AVX-512F";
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
      Eigen::MatrixXf ref = m;
      const simd::HiddenColumns hc{xt.data(), xt.rows(), n, ni, nh, logistic};
      simd::set_avx512(simd::Avx512::kOff);
      simd::hidden_columns(ref, hc);
      simd::set_avx512(simd::Avx512::kOn);
      simd::hidden_columns(m, hc);
      simd::set_avx512(simd::Avx512::kDefault);
      EXPECT_TRUE(m == ref) << n << (logistic ? " logistic" : " tanh");
      if (ld > n) {
        EXPECT_EQ(m.bottomRows(ld - n).leftCols(nb).cwiseAbs().minCoeff(), 5.0f) << n;  // untouched
      }
      const float a = m(n - 1, nb), d = logistic ? a * (1.0f - a) : 1.0f - a * a;
      EXPECT_EQ(m(n - 1, nh * ni), d);
      EXPECT_EQ(m(n - 1, 0), d * xt(n - 1, 0));
    }
}

// Row counts that are and are not multiples of the 16-lane vector or of the 256-row block; column counts whose
// tiles overhang the matrix, with tile columns at every offset inside a 16-column panel.
TEST_P(TrainKernelPaths, GramLowerEqualsTheProduct) {
  std::mt19937 rng(6);
  std::uniform_real_distribution<float> u(-1, 1);
  for (int rows : {8, 40, 264, 672})
    for (int cols : {5, 12, 36, 60, 156}) {
      Eigen::MatrixXf a = Eigen::MatrixXf::Zero(rows, cols);
      for (int c = 0; c < cols - 5; ++c)
        for (int r = 0; r < rows - 3; ++r) a(r, c) = u(rng);
      Eigen::MatrixXf g;
      simd::gram_lower_train(a, g);
      ASSERT_EQ(g.rows(), cols);
      EXPECT_LT(test::gram_lower_error(a, g), 2e-6 * rows) << rows << " x " << cols;
    }
}

// A stop below the SSE: the SIMD paths return a partial SSE >= stop after fewer samples, and the full SSE is >= it;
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

// The AVX-512 Gram's contract (LmTrainer's trajectory, and so the shipped weights, rest on it): whichever tile
// computes an entry, it is one float FMA chain over each block of 256 rows in row order, the blocks' sums added in
// turn. Shapes: M of 2-36-2 and 4-36-2 nets (147 and 219 columns: rows below and above the 12-column tiles'
// staircase), a few columns only, and row counts across the 256-row blocks.
TEST_P(TrainKernelPaths, GramLowerAvx512SumsEachEntryInBlockOrder) {
  if (GetParam() != Path::kAvx512) GTEST_SKIP() << "the AVX-512 kernel's summation order";
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1, 1);
  for (int rows : {8, 264})  // one block, two blocks
    for (int cols : {5, 36, 145, 147, 148, 156, 219}) {
      Eigen::MatrixXf a = Eigen::MatrixXf::Zero(rows, cols);
      for (int c = 0; c < cols; ++c)
        for (int r = 0; r < rows - 3; ++r) a(r, c) = u(rng);
      // As LmTrainer calls it: zero columns padded to 12 and skipped.
      const int pad = static_cast<int>(simd::padded(cols, simd::kColPad));
      Eigen::MatrixXf a_pad = Eigen::MatrixXf::Zero(rows, pad);
      a_pad.leftCols(cols) = a;
      Eigen::MatrixXf g, g_pad;
      simd::gram_lower_train(a, g);
      simd::gram_lower_train(a_pad, g_pad, cols);
      int wrong = 0, wrong_pad = 0;
      for (int j = 0; j < cols; ++j)
        for (int i = j; i < cols; ++i) {
          const float* ai = a.data() + static_cast<Eigen::Index>(i) * rows;
          const float* aj = a.data() + static_cast<Eigen::Index>(j) * rows;
          float sum = 0.0f;
          for (int k0 = 0; k0 < rows; k0 += 256) {
            float acc = 0.0f;
            for (int k = k0; k < std::min(rows, k0 + 256); ++k) acc = std::fmaf(ai[k], aj[k], acc);
            sum += acc;
          }
          wrong += g(i, j) != sum;
          wrong_pad += g_pad(i, j) != sum;
        }
      EXPECT_EQ(wrong, 0) << rows << " x " << cols;
      EXPECT_EQ(wrong_pad, 0) << rows << " x " << cols << " in " << pad;
      ASSERT_EQ(g_pad.rows(), pad);
      for (int j = 0; j < pad; ++j)
        for (int i = std::max(j, cols); i < pad; ++i) ASSERT_EQ(g_pad(i, j), 0.0f) << i << " " << j;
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

TEST_P(TrainKernelPaths, LowerCholeskyMatchesEigenAndRejectsIndefinite) {
  std::mt19937 rng(11);
  std::normal_distribution<double> nd;
  for (int n : {4, 8, 24, 36, 184}) {
    Eigen::MatrixXd b(n, n + 3);
    for (Eigen::Index i = 0; i < b.size(); ++i) b.data()[i] = nd(rng);
    const Eigen::MatrixXd spd = b * b.transpose() + 1e-3 * Eigen::MatrixXd::Identity(n, n);
    Eigen::MatrixXd l = spd;
    l.triangularView<Eigen::StrictlyUpper>().setConstant(std::nan(""));  // must not be read
    ASSERT_TRUE(simd::cholesky_lower(l)) << n;
    const Eigen::MatrixXd lo = l.triangularView<Eigen::Lower>();
    EXPECT_LT((lo * lo.transpose() - spd).cwiseAbs().maxCoeff(), 1e-10 * spd.cwiseAbs().maxCoeff()) << n;
    const Eigen::LLT<Eigen::MatrixXd> ref(spd);
    EXPECT_LT((lo - Eigen::MatrixXd(ref.matrixL())).cwiseAbs().maxCoeff(), 1e-8) << n;
    for (int k : {0, n / 2, n - 1}) {
      Eigen::MatrixXd bad = spd;
      bad(k, k) = -1.0;
      EXPECT_FALSE(simd::cholesky_lower(bad)) << n << " " << k;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(SimdTrainKernels, TrainKernelPaths, ::testing::Values(Path::kAvx2, Path::kAvx512, Path::kPortable),
                         [](const auto& info) {
                           return info.param == Path::kAvx2 ? "avx2" : info.param == Path::kAvx512 ? "avx512" : "portable";
                         });

}  // namespace
}  // namespace fs::learn

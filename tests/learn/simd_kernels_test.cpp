// The runtime-dispatched kernels: each against Eigen's (portable) result, on the CPU's path (AVX2+FMA where
// the CPU has it) and on the forced portable path; the AVX2 tanh's error bound; inference on both paths.
#include "fs/learn/simd_kernels.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <iterator>
#include <limits>
#include <random>
#include <tuple>

#include "fs/learn/formation_model.h"
#include "fs/learn/simd_infer.h"
#include "fs/learn/simd_train_kernels.h"
#include "test_util.h"

namespace fs::learn {
namespace {

class BothPaths : public ::testing::TestWithParam<bool> {
 protected:
  void SetUp() override { simd::force_portable(GetParam()); }
  void TearDown() override { simd::force_portable(false); }
};

TEST_P(BothPaths, GramLowerEqualsTheProduct) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-1, 1);
  Eigen::MatrixXf a = Eigen::MatrixXf::Zero(48, 36);
  for (int c = 0; c < 30; ++c)
    for (int r = 0; r < 45; ++r) a(r, c) = u(rng);
  Eigen::MatrixXf g;
  simd::gram_lower(a, g);
  const Eigen::MatrixXd ref = a.cast<double>().transpose() * a.cast<double>();
  ASSERT_EQ(g.rows(), 36);
  for (int q = 0; q < 36; ++q)
    for (int r = q; r < 36; ++r) EXPECT_NEAR(g(r, q), ref(r, q), 1e-5) << r << "," << q;
}

// The packed kernel's edges: row blocks (256 rows each) with a partial last one, column counts whose 16 x 6
// tiles overhang the matrix, tile columns starting at every offset inside an 8-column panel; zero padding rows.
TEST_P(BothPaths, GramLowerEqualsTheProductForOddShapes) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1, 1);
  for (int rows : {8, 264, 520, 672})
    for (int cols : {12, 36, 60, 156}) {
      Eigen::MatrixXf a = Eigen::MatrixXf::Zero(rows, cols);
      for (int c = 0; c < cols; ++c)
        for (int r = 0; r < rows - 3; ++r) a(r, c) = u(rng);
      Eigen::MatrixXf g = Eigen::MatrixXf::Constant(cols, cols, 5.0f);
      simd::gram_lower(a, g);
      ASSERT_EQ(g.rows(), cols);
      EXPECT_LT(test::gram_lower_error(a, g), 2e-6 * rows) << rows << " x " << cols;
    }
}

// The Schur complement step's kernels against Eigen: Y U^-1, and W .* (B - Y Y') with W(r, c) = wcols(r, c % nh),
// for sizes whose 8 x 6 tiles overhang (m not a multiple of 8 or 6) and Y's padding rows.
TEST_P(BothPaths, SchurKernelsEqualEigen) {
  std::mt19937 rng(12);
  std::normal_distribution<double> nd;
  for (const auto& [m, k, nh] : {std::tuple{108, 37, 36}, std::tuple{13, 5, 4}, std::tuple{50, 9, 7}, std::tuple{6, 1, 3}}) {
    const int mp = static_cast<int>(simd::padded(m, 8));
    Eigen::MatrixXd u = Eigen::MatrixXd::Zero(k, k);
    for (int c = 0; c < k; ++c) {
      for (int r = 0; r < c; ++r) u(r, c) = 0.3 * nd(rng);
      u(c, c) = 1.0 + std::abs(nd(rng));
    }
    Eigen::MatrixXd y = Eigen::MatrixXd::Zero(mp, k);
    y.topRows(m).setRandom();
    const Eigen::MatrixXd y0 = y;
    simd::solve_right_upper(u, y);
    const Eigen::MatrixXd ref_y = y0 * Eigen::MatrixXd(u.triangularView<Eigen::Upper>()).inverse();
    EXPECT_LT((y - ref_y).cwiseAbs().maxCoeff(), 1e-12 * ref_y.cwiseAbs().maxCoeff()) << m << " " << k;
    EXPECT_EQ(y.bottomRows(mp - m).cwiseAbs().maxCoeff(), 0.0);

    Eigen::MatrixXd b = Eigen::MatrixXd::Random(m, m), wcols = Eigen::MatrixXd::Zero(mp, nh);
    wcols.topRows(m).setRandom();
    Eigen::MatrixXd s = Eigen::MatrixXd::Constant(m, m, 7.0);
    simd::schur_update_upper(b, y, wcols, nh, s);
    const Eigen::MatrixXd yy = y.topRows(m) * y.topRows(m).transpose();
    double err = 0.0;
    for (int c = 0; c < m; ++c)
      for (int r = 0; r <= c; ++r) err = std::max(err, std::abs(s(r, c) - wcols(r, c % nh) * (b(r, c) - yy(r, c))));
    EXPECT_LT(err, 1e-12 * (1.0 + yy.cwiseAbs().maxCoeff())) << m << " " << k;
  }
}

TEST_P(BothPaths, UpperCholeskyMatchesEigenAndRejectsIndefinite) {
  std::mt19937 rng(10);
  std::normal_distribution<double> nd;
  for (int n : {1, 3, 4, 5, 8, 23, 37, 182}) {
    Eigen::MatrixXd b(n, n + 3);
    for (Eigen::Index i = 0; i < b.size(); ++i) b.data()[i] = nd(rng);
    const Eigen::MatrixXd spd = b * b.transpose() + 1e-3 * Eigen::MatrixXd::Identity(n, n);
    Eigen::MatrixXd u = spd;
    u.triangularView<Eigen::StrictlyLower>().setConstant(7.0);  // must stay untouched
    ASSERT_TRUE(simd::cholesky_upper(u)) << n;
    const Eigen::MatrixXd up = u.triangularView<Eigen::Upper>();
    EXPECT_LT((up.transpose() * up - spd).cwiseAbs().maxCoeff(), 1e-10 * spd.cwiseAbs().maxCoeff()) << n;
    const Eigen::LLT<Eigen::MatrixXd> ref(spd);
    EXPECT_LT((up - Eigen::MatrixXd(ref.matrixU())).cwiseAbs().maxCoeff(), 1e-8) << n;
    for (int c = 0; c < n; ++c)
      for (int r = c + 1; r < n; ++r) ASSERT_EQ(u(r, c), 7.0) << n;
    for (int k : {0, n / 2, n - 1}) {
      Eigen::MatrixXd bad = spd;
      bad(k, k) = -1.0;
      EXPECT_FALSE(simd::cholesky_upper(bad)) << n << " " << k;
      if (k == 0) continue;
      bad = spd;
      bad(0, k) = std::numeric_limits<double>::quiet_NaN();  // off the diagonal: no pivot is negative
      EXPECT_FALSE(simd::cholesky_upper(bad)) << n << " NaN at (0, " << k << ")";
    }
  }
}

// The training forward pass against Mlp::forward_scaled sample by sample (activations, errors, SSE; the
// padding lanes get error 0), for tanh and logistic units and a sample count that is not a multiple of 4.
TEST_P(BothPaths, TrainingForwardPassEqualsTheMlp) {
  for (const Activation act : {Activation::kTanh, Activation::kLogistic}) {
    const int n = 23, ld = 24, ni = 3, nh = 9, no = 2;
    Mlp net(ni, nh, no, act);
    std::mt19937_64 rng(4);
    net.init_nguyen_widrow(rng);
    std::uniform_real_distribution<double> u(-1.5, 1.5);
    std::vector<double> xt(ni * ld, 0.0), t(no * ld, 0.0), z(nh * ld), e(no * ld, 9.0);
    for (int s = 0; s < n; ++s) {
      for (int i = 0; i < ni; ++i) xt[i * ld + s] = u(rng);
      for (int o = 0; o < no; ++o) t[o * ld + s] = u(rng);
    }
    const Eigen::VectorXd w = net.params();
    const simd::TrainNet tn{w.data(), w.data() + nh * ni, w.data() + nh * (ni + 1), w.data() + nh * (ni + 1) + no * nh,
                            ni, nh, no, act == Activation::kLogistic};
    const double sse = simd::forward(tn, xt.data(), t.data(), n, ld, z.data(), e.data());
    double ref_sse = 0.0;
    for (int s = 0; s < n; ++s) {
      double x[ni], y[no];
      for (int i = 0; i < ni; ++i) x[i] = xt[i * ld + s];
      net.forward_scaled(x, y);
      for (int o = 0; o < no; ++o) {
        EXPECT_NEAR(e[o * ld + s], y[o] - t[o * ld + s], 1e-14);
        ref_sse += (y[o] - t[o * ld + s]) * (y[o] - t[o * ld + s]);
      }
      for (int h = 0; h < nh; ++h) {
        double zz = net.b1()[h];
        for (int i = 0; i < ni; ++i) zz += net.w1()(h, i) * x[i];
        EXPECT_NEAR(z[h * ld + s], Mlp::act(act, zz), 1e-15);
      }
    }
    for (int o = 0; o < no; ++o) EXPECT_EQ(e[o * ld + n], 0.0);
    EXPECT_NEAR(sse, ref_sse, 1e-13 * ref_sse);
  }
}

// The AVX2 path's double tanh against libm: absolute error <= 5e-16, relative <= 1e-15 (small |x| too).
TEST(SimdKernels, Avx2DoubleTanhErrorBound) {
  std::vector<double> x;
  for (double v = -25.0; v <= 25.0; v += 1.0 / 8192) x.push_back(v);
  for (double v = 1e-300; v < 1e-2; v *= 1.37) x.push_back(v);
  while (x.size() % 4) x.push_back(0.0);
  std::vector<double> y(x.size());
  if (!simd::tanh_avx2_double(x.data(), y.data(), static_cast<int>(x.size()))) GTEST_SKIP() << "CPU without AVX2+FMA";
  double abs_err = 0, rel_err = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    const double ref = std::tanh(x[i]);
    const double e = std::abs(y[i] - ref);
    abs_err = std::max(abs_err, e);
    if (ref != 0) rel_err = std::max(rel_err, e / std::abs(ref));
  }
  std::printf("AVX2 double tanh: max abs error %.3g, max rel error %.3g\n", abs_err, rel_err);
  EXPECT_LT(abs_err, 5e-16);
  EXPECT_LT(rel_err, 1e-15);
}

// Random nets of the trained shapes: scheme `scheme`, `members` nets per agent with `hidden[m]` units and
// activation `act`, the benchmark's input/output scaling.
FormationWeights random_weights(const Scheme& scheme, std::vector<int> hidden, Activation act) {
  FormationWeights w;
  w.context = "t";
  w.scheme = scheme;
  std::mt19937_64 rng(1);
  for (int u = 1; u <= kNumAgents; ++u) {
    AgentWeights& a = w.agents[u - 1];
    a.unum = u;
    a.inputs = w.scheme.sources(u);
    for (const int h : hidden) {
      Mlp net(static_cast<int>(2 * a.inputs.size()), h, 2, act);
      net.init_nguyen_widrow(rng);
      net.input_scaling().min = Eigen::Vector4d(-52.5, -34, -52.5, -34).head(net.inputs());
      net.input_scaling().gain = Eigen::VectorXd::Constant(net.inputs(), 2.0 / 100.0);
      net.output_scaling().min = Eigen::Vector2d(-52.5, -34);
      net.output_scaling().gain = Eigen::Vector2d(2.0 / 105, 2.0 / 68);
      a.nets.push_back(net);
    }
  }
  return w;
}

// The inference kernels of the dispatch (simd_infer.h) as a test switches them: AVX2 (where the CPU has it) and
// portable.
enum class InferPath { kAvx2, kPortable };
constexpr InferPath kInferPaths[] = {InferPath::kAvx2, InferPath::kPortable};
constexpr int kNumInferPaths = static_cast<int>(std::size(kInferPaths));
const char* name(InferPath p) { return p == InferPath::kAvx2 ? "AVX2" : "portable"; }
void restore_paths() { simd::force_portable(false); }
// Switches to path p; false (and the default paths restored) where the CPU lacks it.
bool use_path(InferPath p) {
  const bool portable = p == InferPath::kPortable;
  simd::force_portable(portable);
  const bool ok = portable != simd::use_avx2();
  if (!ok) restore_paths();
  return ok;
}

// The float inference on every path against the double-precision nets, over the pitch: the 11 targets within
// 1e-4 m. The benchmark's 2-36-2 ball nets and 2-/4-36-2
// modular nets, and ensembles of 2 members of different sizes (36 + 7 units: blocks shared across members) with
// logistic units; small ball nets whose units share blocks across agents in every way the packing allows (3 units:
// a net that would begin and end inside one block moves to the next; 5 + 6 and 20: nets ending at varying lanes
// and spanning 2-3 blocks).
TEST(SimdKernels, InferenceTargetsMatchTheDoubleNetsOnEveryPath) {
  struct Case {
    const char* scheme;
    std::vector<int> hidden;
    Activation act;
  };
  for (const Case& c : {Case{"ball", {36}, Activation::kTanh}, Case{"modular", {36}, Activation::kTanh},
                        Case{"modular", {36, 7}, Activation::kLogistic}, Case{"ball", {3}, Activation::kTanh},
                        Case{"ball", {5, 6}, Activation::kLogistic}, Case{"ball", {20}, Activation::kTanh},
                        Case{"modular", {13}, Activation::kTanh}}) {
    const FormationWeights w = random_weights(*Scheme::builtin(c.scheme), c.hidden, c.act);
    const auto m = FormationModel::create(w);
    ASSERT_TRUE(m.ok()) << m.error().message;
    double worst[kNumInferPaths] = {};
    bool ran[kNumInferPaths] = {};
    // 21 x 21 ball positions over the field. A 41 x 41 grid took ~45 s under the sanitizers and found worst errors
    // up to 1.4x larger, all under 6.3e-5 m: far from the limit either way.
    for (double bx = -52; bx <= 52; bx += 5.2)
      for (double by = -34; by <= 34; by += 3.4) {
        const Targets want = test::reference_targets(w, {bx, by});
        for (int k = 0; k < kNumInferPaths; ++k) {
          if (!use_path(kInferPaths[k])) continue;
          ran[k] = true;
          const Targets got = m->targets({Vector2D{bx, by}});
          for (int i = 0; i < kNumAgents; ++i) {
            worst[k] = std::max(worst[k], (got[i] - want[i]).length());
            ASSERT_EQ(m->target(i + 1, {Vector2D{bx, by}}), got[i]) << name(kInferPaths[k]) << ", agent " << i + 1;
          }
        }
        restore_paths();
      }
    for (int k = 0; k < kNumInferPaths; ++k) {
      if (!ran[k]) {
        std::printf("%s %zu member(s): %s not run (not on this CPU or switched off)\n", c.scheme, c.hidden.size(),
                    name(kInferPaths[k]));
        continue;
      }
      EXPECT_LT(worst[k], 1e-4) << c.scheme << " " << name(kInferPaths[k]);
      std::printf("%s %zu member(s), %s: max target error vs double %.3g m\n", c.scheme, c.hidden.size(),
                  name(kInferPaths[k]), worst[k]);
    }
  }
}

// Nets of one shape that read each other: chains ball -> 1 -> 2 -> 3, ball -> 4 -> 5 -> 6, ... of 2-input nets,
// so a kernel that ran consecutive nets of one shape side by side without looking at the DAG would read a
// leader's slot before it is written.
TEST(SimdKernels, InferenceSameShapeChainsReadTheLeadersEstimates) {
  std::vector<SchemeAgent> agents;
  for (int u = 1; u <= kNumAgents; ++u)
    agents.push_back({u, {u % 3 == 1 ? SchemeSource{0, "ball"} : SchemeSource{u - 1, ""}}});
  const auto scheme = Scheme::from_agents("chains", agents);
  ASSERT_TRUE(scheme.ok()) << scheme.error().message;
  const FormationWeights w = random_weights(*scheme, {36}, Activation::kTanh);
  const auto m = FormationModel::create(w);
  ASSERT_TRUE(m.ok()) << m.error().message;
  for (const InferPath path : kInferPaths) {
    if (!use_path(path)) continue;
    for (const Vector2D ball : {Vector2D{0, 0}, Vector2D{-40, 20}, Vector2D{51, -33}}) {
      const Targets want = test::reference_targets(w, ball), got = m->targets({ball});
      for (int u = 1; u <= kNumAgents; ++u) {
        EXPECT_LT((got[u - 1] - want[u - 1]).length(), 1e-4) << name(path) << ", agent " << u;
        EXPECT_EQ(m->target(u, {ball}), got[u - 1]) << name(path) << ", agent " << u;
      }
    }
  }
  restore_paths();
}

// The SIMD (rational) tanh of a path against libm's double tanh on a dense grid: absolute error <= 3e-7 (~4 ulp
// of 1; the exp-based form before was 9e-8, the targets' error is dominated by the float pre-activations either
// way), relative <= 4e-7; odd (the sign of -0 and of tiny values kept).
void expect_tanh_bound(bool (*tanh_simd)(const float*, float*, int), const char* path) {
  std::vector<float> x;
  for (double v = -12.0; v <= 12.0; v += 1.0 / 4096) x.push_back(static_cast<float>(v));
  for (float v = 1e-30f; v < 1e-2f; v *= 1.5f) {
    x.push_back(v);
    x.push_back(-v);
  }
  x.push_back(-0.0f);
  x.push_back(1e30f);
  x.push_back(-1e30f);
  while (x.size() % 16) x.push_back(0.0f);
  std::vector<float> y(x.size());
  if (!tanh_simd(x.data(), y.data(), static_cast<int>(x.size()))) GTEST_SKIP() << "CPU without " << path;
  double abs_err = 0, rel_err = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    const double ref = std::tanh(static_cast<double>(x[i]));
    const double e = std::abs(y[i] - ref);
    abs_err = std::max(abs_err, e);
    if (ref != 0) rel_err = std::max(rel_err, e / std::abs(ref));
    EXPECT_EQ(std::signbit(y[i]), std::signbit(x[i])) << x[i];
  }
  std::printf("%s tanh: max abs error %.3g, max rel error %.3g\n", path, abs_err, rel_err);
  EXPECT_LT(abs_err, 3e-7);
  EXPECT_LT(rel_err, 4e-7);
}

TEST(SimdKernels, Avx2TanhErrorBound) { expect_tanh_bound(simd::tanh_avx2, "AVX2"); }


INSTANTIATE_TEST_SUITE_P(SimdKernels, BothPaths, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "portable" : "dispatched"; });

}  // namespace
}  // namespace fs::learn

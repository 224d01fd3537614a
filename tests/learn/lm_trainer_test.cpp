#include "fs/learn/lm_trainer.h"

#include <gtest/gtest.h>

#include <unsupported/Eigen/NonLinearOptimization>

namespace fs::learn {
namespace {

// Scaled inputs in [-1, 1] and a smooth 2-output target.
void make_data(int n, Eigen::MatrixXd& x, Eigen::MatrixXd& t, unsigned seed = 3) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  x.resize(2, n);
  t.resize(2, n);
  for (int k = 0; k < n; ++k) {
    x(0, k) = u(rng);
    x(1, k) = u(rng);
    t(0, k) = std::sin(2.0 * x(0, k)) * 0.5 + 0.3 * x(1, k);
    t(1, k) = x(0, k) * x(1, k) - 0.2;
  }
}

Mlp make_net(int hidden, Activation a, unsigned seed) {
  Mlp net(2, hidden, 2, a);
  std::mt19937_64 rng(seed);
  net.init_nguyen_widrow(rng);
  return net;
}

TEST(LmTrainer, ObjectiveDecreasesOnEveryAcceptedStep) {
  Eigen::MatrixXd x, t;
  make_data(60, x, t);
  for (Activation a : {Activation::kTanh, Activation::kLogistic}) {
    for (double decay : {0.0, 1e-3}) {
      Mlp net = make_net(6, a, 11);
      LmOptions o;
      o.max_epochs = 60;
      o.max_fail = 0;
      o.weight_decay = decay;
      o.record_history = true;
      LmTrainer tr(o);
      const LmSummary s = tr.train(net, x, t, Eigen::MatrixXd(2, 0), Eigen::MatrixXd(2, 0));
      ASSERT_GE(s.objective_history.size(), 10u);
      for (size_t k = 1; k < s.objective_history.size(); ++k)
        EXPECT_LT(s.objective_history[k], s.objective_history[k - 1]) << "step " << k;
      EXPECT_LT(s.final_mse, 0.1 * s.initial_mse);
    }
  }
}

TEST(LmTrainer, AnalyticJacobianMatchesFiniteDifferences) {
  Eigen::MatrixXd x, t;
  make_data(7, x, t);
  for (Activation a : {Activation::kTanh, Activation::kLogistic}) {
    Mlp net = make_net(5, a, 5);
    LmTrainer tr;
    const Eigen::MatrixXd j = tr.jacobian(net, x);
    const Eigen::VectorXd p0 = net.params();
    ASSERT_EQ(j.rows(), 14);
    ASSERT_EQ(j.cols(), p0.size());
    const double h = 1e-6;
    for (Eigen::Index k = 0; k < p0.size(); ++k) {
      Mlp plus = net, minus = net;
      Eigen::VectorXd pp = p0, pm = p0;
      pp[k] += h;
      pm[k] -= h;
      plus.set_params(pp);
      minus.set_params(pm);
      for (int s = 0; s < 7; ++s) {
        double yp[2], ym[2];
        plus.forward_scaled(x.col(s).data(), yp);
        minus.forward_scaled(x.col(s).data(), ym);
        for (int o = 0; o < 2; ++o) EXPECT_NEAR(j(s * 2 + o, k), (yp[o] - ym[o]) / (2 * h), 1e-7) << "param " << k;
      }
    }
  }
}

class NormalEquations : public ::testing::TestWithParam<int> {};

// 30 samples: double products; 300: the float path (LmTrainer::kFloatProductsMinSamples).
TEST_P(NormalEquations, StructuredEqualDenseJacobianProducts) {
  const int n = GetParam();
  Eigen::MatrixXd x, t;
  make_data(n, x, t);
  Mlp net = make_net(7, Activation::kTanh, 9);
  LmTrainer tr;
  const Eigen::MatrixXd j = tr.jacobian(net, x);
  Eigen::VectorXd e(2 * n);
  for (int s = 0; s < n; ++s) {
    double y[2];
    net.forward_scaled(x.col(s).data(), y);
    e[2 * s] = y[0] - t(0, s);
    e[2 * s + 1] = y[1] - t(1, s);
  }
  Eigen::MatrixXd jtj;
  Eigen::VectorXd g;
  tr.normal_equations_for_test(net, x, t, jtj, g);
  const Eigen::MatrixXd dense = j.transpose() * j;
  const double tol = n >= LmTrainer::kFloatProductsMinSamples ? 1e-6 : 1e-13;
  EXPECT_LT((jtj - dense).cwiseAbs().maxCoeff(), tol * dense.cwiseAbs().maxCoeff());
  // The float path's errors and gradient are float (J'e comes out of the float Gram of [B A 1 E]).
  const double gtol = n >= LmTrainer::kFloatProductsMinSamples
                          ? 1e-5 * (j.cwiseAbs().transpose() * e.cwiseAbs()).maxCoeff()
                          : 1e-10 * n;
  EXPECT_LT((g - j.transpose() * e).cwiseAbs().maxCoeff(), gtol);
}
INSTANTIATE_TEST_SUITE_P(LmTrainer, NormalEquations, ::testing::Values(30, 300));

// The float path's step (Schur complement of the output block) against the dense Cholesky solve of the same
// J'J + d I: random nets of several sizes and both activations, a trained net (J'J ill-conditioned), dampings
// from small to large; both reject an indefinite system (negative damping). (The smallest damping stays above
// the float Gram's resolution, ~1e-7 of J'J's largest entry, below which J'J + d I need not be positive
// definite in either order of elimination.)
TEST(LmTrainer, SchurComplementStepEqualsTheDenseSolve) {
  struct Case {
    int n, hidden;
    Activation act;
    unsigned seed;
    int train_epochs;
  };
  for (const Case& c : {Case{300, 7, Activation::kTanh, 9, 0}, Case{300, 12, Activation::kLogistic, 4, 0},
                        Case{700, 36, Activation::kTanh, 5, 0}, Case{400, 12, Activation::kTanh, 6, 40}}) {
    Eigen::MatrixXd x, t;
    make_data(c.n, x, t, c.seed);
    Mlp net = make_net(c.hidden, c.act, c.seed);
    if (c.train_epochs > 0) {
      LmOptions o;
      o.max_epochs = c.train_epochs;
      LmTrainer(o).train(net, x, t, Eigen::MatrixXd(2, 0), Eigen::MatrixXd(2, 0));
    }
    for (double rel_d : {1e-6, 1e-4, 1e-2, 10.0}) {  // relative to J'J's largest entry, the bias's n
      const double d = rel_d * c.n;
      LmTrainer tr;
      Eigen::VectorXd dw, dense;
      tr.step_for_test(net, x, t, d, dw, dense);
      ASSERT_EQ(dense.size(), net.num_params());
      ASSERT_EQ(dw.size(), net.num_params()) << c.hidden << " d=" << d;
      const double rel = (dw - dense).norm() / dense.norm();
      std::printf("n %d hidden %d d %g: |dw - dense| / |dense| = %.2g\n", c.n, c.hidden, d, rel);
      EXPECT_LT(rel, rel_d >= 1e-4 ? 1e-9 : 1e-6) << c.n << " " << c.hidden << " d=" << d;
    }
    LmTrainer tr;
    Eigen::VectorXd dw, dense;
    tr.step_for_test(net, x, t, -1e9, dw, dense);
    EXPECT_EQ(dw.size(), 0);
    EXPECT_EQ(dense.size(), 0);
  }
}

TEST(LmTrainer, FirstStepIsTheDampedGaussNewtonStep) {
  // Brute force: w1 = w0 - (J'J + mu I)^-1 J'e with the dense Jacobian, when the first try is accepted.
  Eigen::MatrixXd x, t;
  make_data(40, x, t);
  Mlp net = make_net(4, Activation::kTanh, 21);
  LmTrainer probe;
  const Eigen::MatrixXd j = probe.jacobian(net, x);
  Eigen::VectorXd e(80);
  for (int s = 0; s < 40; ++s) {
    double y[2];
    net.forward_scaled(x.col(s).data(), y);
    e[2 * s] = y[0] - t(0, s);
    e[2 * s + 1] = y[1] - t(1, s);
  }
  const Eigen::VectorXd w0 = net.params();
  auto sse_at = [&](const Eigen::VectorXd& p) {
    Mlp m = net;
    m.set_params(p);
    double s = 0;
    for (int k = 0; k < 40; ++k) {
      double y[2];
      m.forward_scaled(x.col(k).data(), y);
      s += (y[0] - t(0, k)) * (y[0] - t(0, k)) + (y[1] - t(1, k)) * (y[1] - t(1, k));
    }
    return s;
  };
  // mu = 1e-3, times 10 until the step lowers the SSE (trainlm's rule).
  Eigen::VectorXd expect;
  int tries = 0;
  for (double mu = 1e-3; mu < 1e10; mu *= 10, ++tries) {
    const Eigen::MatrixXd a = j.transpose() * j + mu * Eigen::MatrixXd::Identity(w0.size(), w0.size());
    expect = w0 - a.ldlt().solve(j.transpose() * e);
    if (sse_at(expect) < sse_at(w0)) break;
  }
  LmOptions o;
  o.max_epochs = 1;
  o.max_fail = 0;
  LmTrainer tr(o);
  tr.train(net, x, t, Eigen::MatrixXd(2, 0), Eigen::MatrixXd(2, 0));
  EXPECT_LT((net.params() - expect).cwiseAbs().maxCoeff(), 1e-8) << tries << " rejected tries";
}

// Eigen's MINPACK-style Levenberg-Marquardt on the same least-squares problem, as a reference.
struct NetFunctor {
  using Scalar = double;
  using InputType = Eigen::VectorXd;
  using ValueType = Eigen::VectorXd;
  using JacobianType = Eigen::MatrixXd;
  enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };
  Mlp net;
  Eigen::MatrixXd x, t;
  LmTrainer jac;
  NetFunctor(Mlp n, Eigen::MatrixXd xx, Eigen::MatrixXd tt) : net(std::move(n)), x(std::move(xx)), t(std::move(tt)) {}
  int inputs() const { return net.num_params(); }
  int values() const { return static_cast<int>(2 * x.cols()); }
  int operator()(const Eigen::VectorXd& p, Eigen::VectorXd& f) {
    net.set_params(p);
    for (Eigen::Index s = 0; s < x.cols(); ++s) {
      double y[2];
      net.forward_scaled(x.col(s).data(), y);
      f[2 * s] = y[0] - t(0, s);
      f[2 * s + 1] = y[1] - t(1, s);
    }
    return 0;
  }
  int df(const Eigen::VectorXd& p, Eigen::MatrixXd& j) {
    net.set_params(p);
    j = jac.jacobian(net, x);
    return 0;
  }
};

TEST(LmTrainer, ReachesTheSameFitAsEigensLevenbergMarquardt) {
  Eigen::MatrixXd x, t;
  make_data(60, x, t);
  const Mlp init = make_net(6, Activation::kTanh, 4);
  NetFunctor f(init, x, t);
  Eigen::LevenbergMarquardt<NetFunctor> eig(f);
  // The same budget as ours below (200 epochs); Eigen's MINPACK-style QR steps are the slow part of this test
  // under the sanitizers, and 200 evaluations already take it to an MSE of ~7e-8.
  eig.parameters.maxfev = 200;
  Eigen::VectorXd p = init.params();
  eig.minimize(p);
  Eigen::VectorXd fv(120);
  f(p, fv);
  const double eigen_mse = fv.squaredNorm() / 120.0;

  Mlp net = init;
  LmOptions o;
  o.max_fail = 0;
  o.max_epochs = 200;
  LmTrainer tr(o);
  const LmSummary s = tr.train(net, x, t, Eigen::MatrixXd(2, 0), Eigen::MatrixXd(2, 0));
  EXPECT_LT(s.final_mse, 1e-3);
  EXPECT_LT(eigen_mse, 1e-3);
  EXPECT_LT(s.final_mse, eigen_mse + 1e-5) << "ours " << s.final_mse << " eigen " << eigen_mse;
}

TEST(LmTrainer, EarlyStoppingRestoresTheBestValidationWeights) {
  Eigen::MatrixXd x, t, xv, tv;
  make_data(25, x, t, 1);
  make_data(25, xv, tv, 2);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0.0, 0.3);
  for (Eigen::Index k = 0; k < t.size(); ++k) t.data()[k] += noise(rng);  // noisy targets: overfitting
  Mlp net = make_net(20, Activation::kTanh, 8);
  LmOptions o;
  o.max_epochs = 300;
  LmTrainer tr(o);
  const LmSummary s = tr.train(net, x, t, xv, tv);
  EXPECT_EQ(s.status, LmStatus::kValidationStop);
  double sse = 0;
  for (int k = 0; k < 25; ++k) {
    double y[2];
    net.forward_scaled(xv.col(k).data(), y);
    sse += (y[0] - tv(0, k)) * (y[0] - tv(0, k)) + (y[1] - tv(1, k)) * (y[1] - tv(1, k));
  }
  EXPECT_NEAR(sse / 50.0, s.best_val_mse, 1e-12);
}

TEST(LmTrainer, BayesianRegularisationFindsAPositiveDecayAndFewerEffectiveParams) {
  Eigen::MatrixXd x, t;
  make_data(40, x, t);
  Mlp net = make_net(15, Activation::kTanh, 2);
  LmOptions o;
  o.bayesian = true;
  o.max_fail = 0;
  o.max_epochs = 200;
  LmTrainer tr(o);
  const LmSummary s = tr.train(net, x, t, Eigen::MatrixXd(2, 0), Eigen::MatrixXd(2, 0));
  EXPECT_GT(s.lambda, 0.0);
  EXPECT_LT(s.effective_params, net.num_params());
  EXPECT_GT(s.effective_params, 1.0);
}

TEST(LmOptions, ValidateNamesTheField) {
  LmOptions o;
  EXPECT_TRUE(o.validate().ok());
  o.mu_inc = 0.5;
  auto st = o.validate();
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("mu_inc"), std::string::npos);
}

}  // namespace
}  // namespace fs::learn

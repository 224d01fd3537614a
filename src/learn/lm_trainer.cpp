#include "fs/learn/lm_trainer.h"

#include <cmath>
#include <limits>

#include "fs/learn/simd_kernels.h"

namespace fs::learn {
namespace {

// Solves L L' x = b in place for the Cholesky factor L in the lower triangle of `l`.
template <class Rhs>
void cholesky_solve(const Eigen::MatrixXd& l, Rhs& b) {
  l.triangularView<Eigen::Lower>().solveInPlace(b);
  l.triangularView<Eigen::Lower>().adjoint().solveInPlace(b);
}

}  // namespace

Status LmOptions::validate() const {
  auto bad = [](const std::string& field, double v, const std::string& rule) {
    return Status(Error{"LmOptions." + field + " = " + std::to_string(v) + ": must be " + rule});
  };
  if (max_epochs < 0) return bad("max_epochs", max_epochs, ">= 0");
  if (!(mu > 0)) return bad("mu", mu, "> 0");
  if (!(mu_dec > 0 && mu_dec < 1)) return bad("mu_dec", mu_dec, "in (0, 1)");
  if (!(mu_inc > 1)) return bad("mu_inc", mu_inc, "> 1");
  if (!(mu_max > mu)) return bad("mu_max", mu_max, "> mu");
  if (!(min_grad >= 0)) return bad("min_grad", min_grad, ">= 0");
  if (!(goal >= 0)) return bad("goal", goal, ">= 0");
  if (max_fail < 0) return bad("max_fail", max_fail, ">= 0");
  if (!(weight_decay >= 0)) return bad("weight_decay", weight_decay, ">= 0");
  return ok_status();
}

std::string to_string(LmStatus s) {
  switch (s) {
    case LmStatus::kMaxEpochs: return "max_epochs";
    case LmStatus::kGoal: return "goal";
    case LmStatus::kMinGrad: return "min_grad";
    case LmStatus::kMuMax: return "mu_max";
    case LmStatus::kValidationStop: return "validation_stop";
  }
  return "?";
}

LmTrainer::LmTrainer(LmOptions options) : options_(options) {}

void LmTrainer::setup(const Mlp& net, Eigen::Index n, Eigen::Index nval) {
  act_ = net.activation();
  const bool same = ni_ == net.inputs() && nh_ == net.hidden() && no_ == net.outputs() && z_.cols() == n &&
                    zv_.cols() == nval;
  if (same) return;
  ni_ = net.inputs();
  nh_ = net.hidden();
  no_ = net.outputs();
  np_ = net.num_params();
  b_.resize(n, nh_ * (ni_ + 1));
  at_.resize(n, nh_ + 1);
  btb_.resize(nh_ * (ni_ + 1), nh_ * (ni_ + 1));
  bta_.resize(nh_ * (ni_ + 1), nh_ + 1);
  ata_.resize(nh_ + 1, nh_ + 1);
  ww_.resize(nh_, nh_);
  // bf_ holds M = [B A] zero-padded for the Gram kernel, btbf_ its Gram matrix.
  bf_.setZero(simd::padded(n, simd::kRowPad), simd::padded(nh_ * (ni_ + 2) + 1, simd::kColPad));
  btbf_.resize(bf_.cols(), bf_.cols());
  se_.resize(n, nh_);
  ge_.resize(nh_ + 1, no_);
  jtj_.resize(np_, np_);
  a_.resize(np_, np_);
  inv_.resize(np_, np_);
  a_.setIdentity();
  g_.resize(np_);
  dw_.resize(np_);
  w_.resize(np_);
  wtry_.resize(np_);
  wbest_.resize(np_);
  z_.resize(nh_, n);
  y_.resize(no_, n);
  e_.resize(no_, n);
  zv_.resize(nh_, nval);
  yv_.resize(no_, nval);
}

// Forward pass for parameter vector w; z receives the hidden activations, y the outputs. Returns the SSE.
double LmTrainer::sse(const Eigen::VectorXd& w, const Eigen::MatrixXd& x, const Eigen::MatrixXd& t,
                      Eigen::MatrixXd& z, Eigen::MatrixXd& y) {
  if (x.cols() == 0) return 0.0;
  const Eigen::Map<const Eigen::MatrixXd> w1(w.data(), nh_, ni_);
  const Eigen::Map<const Eigen::VectorXd> b1(w.data() + nh_ * ni_, nh_);
  const Eigen::Map<const Eigen::MatrixXd> w2(w.data() + nh_ * (ni_ + 1), no_, nh_);
  const Eigen::Map<const Eigen::VectorXd> b2(w.data() + nh_ * (ni_ + 1) + no_ * nh_, no_);
  z.noalias() = w1 * x;
  z.colwise() += b1;
  if (act_ == Activation::kTanh) {
    // tanh via Eigen's vectorised exp (libm's scalar tanh was ~25% of an epoch); exact to ~1e-16 absolute.
    z.array() = 1.0 - 2.0 / ((2.0 * z.array()).exp() + 1.0);
  } else {
    z.array() = (1.0 + (-z.array()).exp()).inverse();
  }
  y.noalias() = w2 * z;
  y.colwise() += b2;
  return (y - t).squaredNorm();
}

void LmTrainer::fill_jacobian(const Eigen::VectorXd& w, const Eigen::MatrixXd& x) {
  const Eigen::Map<const Eigen::MatrixXd> w2(w.data() + nh_ * (ni_ + 1), no_, nh_);
  const int p1 = nh_ * (ni_ + 1);
  const Eigen::Index n = x.cols();
  for (Eigen::Index s = 0; s < n; ++s) {
    for (int o = 0; o < no_; ++o) {
      double* col = jt_.col(s * no_ + o).data();
      for (int h = 0; h < nh_; ++h) {
        const double a = z_(h, s);
        const double c = w2(o, h) * Mlp::act_deriv_from_value(act_, a);
        for (int i = 0; i < ni_; ++i) col[h + nh_ * i] = c * x(i, s);
        col[nh_ * ni_ + h] = c;
        col[p1 + o + no_ * h] = a;
      }
      col[p1 + no_ * nh_ + o] = 1.0;
    }
  }
}

// J'J and J'e without forming J: a row of J for (sample n, output o) is
//   hidden part (h, i):  w2(o,h) f'(z_nh) xt_ni   (xt = [x; 1])      output part (o, h'): at_nh' (at = [a; 1])
// so with B(n, h + H i) = f'(z_nh) xt_ni and A = [a 1]:
//   hid-hid = (W2'W2)(h,h') .* (B'B),  hid-out(o) = w2(o,h) .* (B'A),  out(o)-out(o') = delta_oo' A'A.
// This needs ~3x fewer flops than the dense J'J (and no J), which dominates an epoch.
void LmTrainer::normal_equations(const Eigen::VectorXd& w, const Eigen::MatrixXd& x, const Eigen::MatrixXd& t) {
  const Eigen::Map<const Eigen::MatrixXd> w2(w.data() + nh_ * (ni_ + 1), no_, nh_);
  const Eigen::Index n = x.cols();
  const int nhid = nh_ * (ni_ + 1), p1 = nhid;
  for (int h = 0; h < nh_; ++h) {
    for (Eigen::Index s = 0; s < n; ++s) {
      const double a = z_(h, s);
      const double d = Mlp::act_deriv_from_value(act_, a);
      for (int i = 0; i < ni_; ++i) b_(s, h + nh_ * i) = d * x(i, s);
      b_(s, h + nh_ * ni_) = d;
      at_(s, h) = a;
    }
  }
  at_.col(nh_).setOnes();
  // The three products dominate an epoch; for large problems they run in float, as one Gram matrix of
  // M = [B A] (zero-padded for the SIMD kernel: AVX2+FMA when the CPU has it, 8 lanes), which is 4-8x
  // cheaper than double on SSE2. J'J is only the curvature model of the step (a step is kept only if F
  // decreases) and the gradient stays double. Small problems and the Bayesian trace (which needs J'J's
  // small eigenvalues) use double.
  if (n < kFloatProductsMinSamples || options_.bayesian) {
    btb_.setZero();
    btb_.selfadjointView<Eigen::Lower>().rankUpdate(b_.transpose());
    bta_.noalias() = b_.transpose() * at_;
    ata_.setZero();
    ata_.selfadjointView<Eigen::Lower>().rankUpdate(at_.transpose());
  } else {
    bf_.topLeftCorner(n, nhid) = b_.cast<float>();
    bf_.block(0, nhid, n, nh_ + 1) = at_.cast<float>();
    simd::gram_lower(bf_, btbf_);
    btb_.triangularView<Eigen::Lower>() = btbf_.topLeftCorner(nhid, nhid).cast<double>();
    bta_ = btbf_.block(nhid, 0, nh_ + 1, nhid).transpose().cast<double>();
    ata_.triangularView<Eigen::Lower>() = btbf_.block(nhid, nhid, nh_ + 1, nh_ + 1).cast<double>();
  }
  ww_.noalias() = w2.transpose() * w2;
  // Lower triangle of J'J (row >= column), which is all the Cholesky reads.
  for (int q = 0; q < nhid; ++q) {
    const int hq = q % nh_;
    for (int r = q; r < nhid; ++r) jtj_(r, q) = ww_(r % nh_, hq) * btb_(r, q);
    for (int o = 0; o < no_; ++o)
      for (int hp = 0; hp <= nh_; ++hp) jtj_(p1 + o + no_ * hp, q) = w2(o, hq) * bta_(q, hp);
  }
  for (int hp = 0; hp <= nh_; ++hp)
    for (int o = 0; o < no_; ++o) {
      const int q = p1 + o + no_ * hp;
      for (int hr = hp; hr <= nh_; ++hr)
        for (int o2 = (hr == hp ? o : 0); o2 < no_; ++o2) jtj_(p1 + o2 + no_ * hr, q) = o2 == o ? ata_(hr, hp) : 0.0;
    }
  // Gradient J'e: hidden part sum_n B(n,(h,i)) (E'W2)(n,h); output part A'E'.
  e_.noalias() = y_ - t;
  se_.noalias() = e_.transpose() * w2;
  for (int i = 0; i <= ni_; ++i)
    for (int h = 0; h < nh_; ++h) g_[h + nh_ * i] = b_.col(h + nh_ * i).dot(se_.col(h));
  ge_.noalias() = at_.transpose() * e_.transpose();
  for (int hp = 0; hp <= nh_; ++hp)
    for (int o = 0; o < no_; ++o) g_[p1 + o + no_ * hp] = ge_(hp, o);
}

Eigen::MatrixXd LmTrainer::jacobian(const Mlp& net, const Eigen::MatrixXd& x) {
  setup(net, x.cols(), 0);
  net.get_params(w_);
  Eigen::MatrixXd t = Eigen::MatrixXd::Zero(no_, x.cols());
  sse(w_, x, t, z_, y_);
  jt_ = Eigen::MatrixXd::Zero(np_, x.cols() * no_);
  fill_jacobian(w_, x);
  return jt_.transpose();
}

void LmTrainer::normal_equations_for_test(const Mlp& net, const Eigen::MatrixXd& x, const Eigen::MatrixXd& t,
                                          Eigen::MatrixXd& jtj, Eigen::VectorXd& g) {
  setup(net, x.cols(), 0);
  net.get_params(w_);
  sse(w_, x, t, z_, y_);
  normal_equations(w_, x, t);
  jtj = jtj_.selfadjointView<Eigen::Lower>();
  g = g_;
}

LmSummary LmTrainer::train(Mlp& net, const Eigen::MatrixXd& x, const Eigen::MatrixXd& t,
                           const Eigen::MatrixXd& xval, const Eigen::MatrixXd& tval) {
  FS_DEMAND(x.rows() == net.inputs() && t.rows() == net.outputs() && x.cols() == t.cols() && x.cols() > 0);
  FS_DEMAND(xval.cols() == tval.cols());
  const LmOptions& op = options_;
  setup(net, x.cols(), xval.cols());
  LmSummary sum;
  if (op.record_history) sum.objective_history.reserve(static_cast<size_t>(op.max_epochs) + 1);
  const double n_err = static_cast<double>(x.cols() * no_);
  const bool use_val = xval.cols() > 0 && op.max_fail > 0;

  net.get_params(w_);
  double lambda = op.bayesian ? 0.0 : op.weight_decay;
  double e_d = sse(w_, x, t, z_, y_);
  double f = e_d + lambda * w_.squaredNorm();
  sum.initial_mse = e_d / n_err;
  if (op.record_history) sum.objective_history.push_back(f);
  double mu = op.mu;
  double best_val = use_val ? sse(w_, xval, tval, zv_, yv_) : 0.0;
  wbest_ = w_;
  int fails = 0;
  sum.status = LmStatus::kMaxEpochs;
  sum.message = "maximum epochs reached";
  double gamma = np_;

  int epoch = 0;
  for (; epoch < op.max_epochs; ++epoch) {
    if (e_d / n_err <= op.goal) {
      sum.status = LmStatus::kGoal;
      sum.message = "performance goal met";
      break;
    }
    // z_ holds the activations at w_ (the last sse() call on the training set was for w_).
    normal_equations(w_, x, t);
    if (lambda > 0) g_ += lambda * w_;
    if (g_.norm() < op.min_grad) {
      sum.status = LmStatus::kMinGrad;
      sum.message = "minimum gradient reached";
      break;
    }
    bool accepted = false;
    double f_try = f, ed_try = e_d;
    while (mu <= op.mu_max) {
      a_.triangularView<Eigen::Lower>() = jtj_;
      a_.diagonal().array() += mu + lambda;
      if (simd::cholesky_lower(a_)) {
        dw_ = -g_;
        cholesky_solve(a_, dw_);
        wtry_ = w_ + dw_;
        ed_try = sse(wtry_, x, t, z_, y_);
        f_try = ed_try + lambda * wtry_.squaredNorm();
        if (f_try < f) {
          accepted = true;
          break;
        }
      }
      mu *= op.mu_inc;
    }
    if (!accepted) {
      sse(w_, x, t, z_, y_);  // restore activations/outputs at w_
      sum.status = LmStatus::kMuMax;
      sum.message = "maximum mu reached";
      break;
    }
    w_.swap(wtry_);
    e_d = ed_try;
    f = f_try;
    mu = std::max(mu * op.mu_dec, 1e-20);
    if (op.record_history) sum.objective_history.push_back(f);

    if (op.bayesian) {
      // MacKay's evidence update (as MATLAB trainbr): gamma = P - lambda tr((J'J + lambda I)^-1),
      // lambda = alpha / beta = gamma E_D / ((N - gamma) E_W); F is re-based on the new lambda.
      // First update as trainbr (gamma = P, from alpha = 0), then the trace at the current lambda.
      if (lambda > 0) {
        normal_equations(w_, x, t);
        a_.triangularView<Eigen::Lower>() = jtj_;
        a_.diagonal().array() += lambda;
        if (simd::cholesky_lower(a_)) {
          inv_.setIdentity();
          cholesky_solve(a_, inv_);
          gamma = np_ - lambda * inv_.trace();
        }
      }
      gamma = std::clamp(gamma, 1.0, std::min<double>(np_, n_err - 1.0));
      const double ew = std::max(w_.squaredNorm(), 1e-12);
      lambda = gamma * e_d / ((n_err - gamma) * ew);
      f = e_d + lambda * w_.squaredNorm();
    }

    if (use_val) {
      const double v = sse(w_, xval, tval, zv_, yv_);
      if (v < best_val) {
        best_val = v;
        wbest_ = w_;
        fails = 0;
      } else if (++fails >= op.max_fail) {
        ++epoch;
        sum.status = LmStatus::kValidationStop;
        sum.message = "validation stop";
        break;
      }
    }
  }
  sum.epochs = epoch;
  if (use_val) {
    w_ = wbest_;
    sum.best_val_mse = best_val / static_cast<double>(xval.cols() * no_);
  }
  net.set_params(w_);
  sum.final_mse = sse(w_, x, t, z_, y_) / n_err;
  sum.lambda = lambda;
  sum.effective_params = gamma;
  return sum;
}

}  // namespace fs::learn

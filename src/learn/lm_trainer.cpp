#include "fs/learn/lm_trainer.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>

#include "fs/learn/simd_kernels.h"
#include "fs/learn/simd_train_kernels.h"

namespace fs::learn {
namespace {

// Solves U'U x = b in place for the Cholesky factor U in the upper triangle of `u`.
template <class Mat, class Rhs>
void cholesky_solve(const Mat& u, Rhs& b) {
  u.template triangularView<Eigen::Upper>().transpose().solveInPlace(b);
  u.template triangularView<Eigen::Upper>().solveInPlace(b);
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
  const bool same = ni_ == net.inputs() && nh_ == net.hidden() && no_ == net.outputs() && n_ == n && nval_ == nval;
  if (same) return;
  ni_ = net.inputs();
  nh_ = net.hidden();
  no_ = net.outputs();
  np_ = net.num_params();
  n_ = n;
  nval_ = nval;
  // Sample-contiguous buffers, rows padded to the float Gram kernel's 8 (padding rows stay zero).
  const Eigen::Index ld = simd::padded(n, simd::kRowPad), ldv = simd::padded(nval, simd::kRowPad);
  xt_.setZero(ld, ni_);
  tt_.setZero(ld, no_);
  z_.setZero(ld, nh_);
  e_.setZero(ld, no_);
  xvt_.setZero(ldv, ni_);
  tvt_.setZero(ldv, no_);
  zv_.setZero(ldv, nh_);
  ev_.setZero(ldv, no_);
  d_.setZero(ld);
  u_.setZero(ld);
  // M = [B A] (see normal_equations), plain in double, or [B A 1 E] zero-padded for the float Gram kernel.
  const int ncols = m_cols();
  float_path_ = n >= kFloatProductsMinSamples && !options_.bayesian;
  if (float_path_) {
    mf_.setZero(ld, simd::padded(ncols + no_, simd::kColPad));
    mf_.col(ncols - 1).head(n).setOnes();
    md_.resize(0, 0);
    xtf_.setZero(ld, ni_);
    ttf_.setZero(ld, no_);
    xvtf_.setZero(ldv, ni_);
    tvtf_.setZero(ldv, no_);
    avf_.setZero(ldv, nh_);
    evf_.setZero(ldv, no_);
    const int nhid = nh_ * (ni_ + 1);
    bb_.setZero(nhid, nhid);
    ba_.setZero(simd::padded(nhid, 8), nh_ + 1);
    wwx_.setZero(simd::padded(nhid, 8), nh_);
    kaa_.setZero(nh_ + 1, nh_ + 1);
    ku_.setZero(nh_ + 1, nh_ + 1);
    xk_.setZero(simd::padded(nhid, 8), nh_ + 1);
    sc_.setZero(nhid, nhid);
    ro_.setZero(nh_ + 1, no_);
    rh_.setZero(nhid);
    tmp_.setZero(nhid);
  } else {
    md_.setZero(n, ncols);
    mf_.resize(0, 0);
  }
  jtj_.resize(np_, np_);
  a_.resize(np_, np_);
  inv_.resize(np_, np_);
  g_.resize(np_);
  dw_.resize(np_);
  w_.resize(np_);
  wtry_.resize(np_);
  wbest_.resize(np_);
}

void LmTrainer::load(const Eigen::MatrixXd& x, const Eigen::MatrixXd& t, Eigen::MatrixXd& xt, Eigen::MatrixXd& tt) {
  xt.topRows(x.cols()) = x.transpose();
  tt.topRows(t.cols()) = t.transpose();
}

// Forward pass for parameter vector w on sample-contiguous data; z receives the hidden activations, e the
// errors y - t. Returns the SSE.
double LmTrainer::sse(const Eigen::VectorXd& w, const Eigen::MatrixXd& xt, const Eigen::MatrixXd& tt, Eigen::Index n,
                      Eigen::MatrixXd& z, Eigen::MatrixXd& e) {
  if (n == 0) return 0.0;
  const simd::TrainNet net{w.data(),        w.data() + nh_ * ni_, w.data() + nh_ * (ni_ + 1),
                           w.data() + nh_ * (ni_ + 1) + no_ * nh_, ni_, nh_, no_, act_ == Activation::kLogistic};
  return simd::forward(net, xt.data(), tt.data(), static_cast<int>(n), static_cast<int>(xt.rows()), z.data(),
                       e.data());
}

void LmTrainer::load_float() {
  if (!float_path_) return;
  xtf_ = xt_.cast<float>();
  ttf_ = tt_.cast<float>();
  xvtf_ = xvt_.cast<float>();
  tvtf_ = tvt_.cast<float>();
}

double LmTrainer::sse_float(const Eigen::VectorXd& w, const Eigen::MatrixXf& xt, const Eigen::MatrixXf& tt,
                            Eigen::Index n, float* a, float* e, double stop) {
  if (n == 0) return 0.0;
  wf_ = w.cast<float>();
  const simd::TrainNetF net{wf_.data(),        wf_.data() + nh_ * ni_, wf_.data() + nh_ * (ni_ + 1),
                            wf_.data() + nh_ * (ni_ + 1) + no_ * nh_, ni_, nh_, no_, act_ == Activation::kLogistic};
  return simd::forward_float(net, xt.data(), tt.data(), static_cast<int>(n), static_cast<int>(xt.rows()), a, e, stop);
}

// The training SSE at w; the activations and errors land where normal_equations reads them (z_/e_, or the A
// and E columns of the float M).
double LmTrainer::sse_train(const Eigen::VectorXd& w, double stop) {
  if (!float_path_) return sse(w, xt_, tt_, n_, z_, e_);
  const Eigen::Index ld = mf_.rows(), nhid = nh_ * (ni_ + 1);
  return sse_float(w, xtf_, ttf_, n_, mf_.data() + nhid * ld, mf_.data() + (nhid + nh_ + 1) * ld, stop);
}

double LmTrainer::sse_val(const Eigen::VectorXd& w) {
  if (!float_path_) return sse(w, xvt_, tvt_, nval_, zv_, ev_);
  return sse_float(w, xvtf_, tvtf_, nval_, avf_.data(), evf_.data(), std::numeric_limits<double>::infinity());
}

void LmTrainer::fill_jacobian(const Eigen::VectorXd& w, const Eigen::MatrixXd& x) {
  const Eigen::Map<const Eigen::MatrixXd> w2(w.data() + nh_ * (ni_ + 1), no_, nh_);
  const int p1 = nh_ * (ni_ + 1);
  const Eigen::Index n = x.cols();
  for (Eigen::Index s = 0; s < n; ++s) {
    for (int o = 0; o < no_; ++o) {
      double* col = jt_.col(s * no_ + o).data();
      for (int h = 0; h < nh_; ++h) {
        const double a = z_(s, h);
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
// so with B(n, h + H i) = f'(z_nh) xt_ni and A = [a 1], and G = [B A]'[B A]:
//   hid-hid = (W2'W2)(h,h') .* (B'B),  hid-out(o) = w2(o,h) .* (B'A),  out(o)-out(o') = delta_oo' A'A.
// This needs ~3x fewer flops than the dense J'J (and no J), which dominates an epoch.
template <class MatM>
void LmTrainer::build_m(MatM& m) {
  using S = typename MatM::Scalar;
  const Eigen::Index n = n_;
  const int nhid = nh_ * (ni_ + 1);
  for (int h = 0; h < nh_; ++h) {
    const auto a = z_.col(h).head(n).array();
    if (act_ == Activation::kTanh) {
      d_.head(n).array() = 1.0 - a.square();
    } else {
      d_.head(n).array() = a * (1.0 - a);
    }
    for (int i = 0; i < ni_; ++i) m.col(h + nh_ * i).head(n) = (d_.head(n).array() * xt_.col(i).head(n).array()).template cast<S>();
    m.col(h + nh_ * ni_).head(n) = d_.head(n).template cast<S>();
    m.col(nhid + h).head(n) = a.template cast<S>();
  }
  m.col(nhid + nh_).head(n).setOnes();
}

// J'e from the Gram of [B A 1 E]: output part (o, h) = A'E, hidden part (h, i) = sum_o w2(o, h) (B'E)((h, i), o).
void LmTrainer::gradient_from_gram(const Eigen::VectorXd& w) {
  const Eigen::Map<const Eigen::MatrixXd> w2(w.data() + nh_ * (ni_ + 1), no_, nh_);
  const int nhid = nh_ * (ni_ + 1), ce = nhid + nh_ + 1;
  for (int o = 0; o < no_; ++o)
    for (int h = 0; h <= nh_; ++h) g_[nhid + o + no_ * h] = gf_(ce + o, nhid + h);
  for (int q0 = 0; q0 < nhid; q0 += nh_)
    for (int h = 0; h < nh_; ++h) {
      double v = 0.0;
      for (int o = 0; o < no_; ++o) v += w2(o, h) * static_cast<double>(gf_(ce + o, q0 + h));
      g_[q0 + h] = v;
    }
}

template <class MatG>
void LmTrainer::assemble_jtj(const MatG& gm, const Eigen::VectorXd& w) {
  const Eigen::Map<const Eigen::MatrixXd> w2(w.data() + nh_ * (ni_ + 1), no_, nh_);
  const int nhid = nh_ * (ni_ + 1), p1 = nhid;
  // ww = W2'W2 (H x H); G's lower triangle (row >= column) is what the Gram kernels write.
  ww_.noalias() = w2.transpose() * w2;
  // Upper triangle of J'J (row <= column), which is all the Cholesky reads.
  // (parameter index q = h + H i: the loops run over i and h instead of taking q % H)
  for (int c = 0; c < nhid; ++c) {
    const double* wwc = ww_.col(c % nh_).data();
    double* col = jtj_.col(c).data();
    for (int r0 = 0; r0 <= c; r0 += nh_)
      for (int h = 0, r = r0; h < nh_ && r <= c; ++h, ++r) col[r] = wwc[h] * static_cast<double>(gm(c, r));
  }
  for (int hp = 0; hp <= nh_; ++hp)
    for (int o = 0; o < no_; ++o) {
      const int c = p1 + o + no_ * hp;
      double* col = jtj_.col(c).data();
      for (int q0 = 0; q0 < nhid; q0 += nh_)
        for (int h = 0; h < nh_; ++h) col[q0 + h] = w2(o, h) * static_cast<double>(gm(nhid + hp, q0 + h));
      for (int hr = 0; hr <= hp; ++hr)
        for (int o2 = 0; o2 < no_ && p1 + o2 + no_ * hr <= c; ++o2)
          col[p1 + o2 + no_ * hr] = o2 == o ? static_cast<double>(gm(nhid + hp, nhid + hr)) : 0.0;
    }
}

void LmTrainer::normal_equations(const Eigen::VectorXd& w) {
  // The Gram matrix dominates an epoch; for large problems it runs in float, zero-padded for the SIMD
  // kernel (AVX2+FMA when the CPU has it, 8 lanes), which is 4-8x cheaper than double on SSE2. J'J is only
  // the curvature model of the step (a step is kept only if F decreases) and the gradient stays double.
  // Small problems and the Bayesian trace (which needs J'J's small eigenvalues) use double.
  if (float_path_) {
    // The forward pass at w wrote A and E; E's columns make the gradient a by-product of the Gram matrix.
    simd::hidden_columns(mf_, {xtf_.data(), xtf_.rows(), static_cast<int>(n_), ni_, nh_, act_ == Activation::kLogistic});
    simd::gram_lower(mf_, gf_);
    gradient_from_gram(w);
    schur_blocks(w);
    return;
  }
  if (md_.rows() != n_) md_.setZero(n_, m_cols());
  build_m(md_);
  gd_.setZero(md_.cols(), md_.cols());
  gd_.selfadjointView<Eigen::Lower>().rankUpdate(md_.transpose());
  assemble_jtj(gd_, w);
  // Gradient J'e: hidden part sum_n B(n,(h,i)) (E W2)(n,h); output part A'E.
  const Eigen::Map<const Eigen::MatrixXd> w2(w.data() + nh_ * (ni_ + 1), no_, nh_);
  const Eigen::Index n = n_;
  const int p1 = nh_ * (ni_ + 1);
  for (int h = 0; h < nh_; ++h) {
    const auto a = z_.col(h).head(n).array();
    u_.head(n).noalias() = e_.topRows(n) * w2.col(h);
    if (act_ == Activation::kTanh) {
      u_.head(n).array() *= 1.0 - a.square();
    } else {
      u_.head(n).array() *= a * (1.0 - a);
    }
    for (int i = 0; i < ni_; ++i) g_[h + nh_ * i] = xt_.col(i).head(n).dot(u_.head(n));
    g_[h + nh_ * ni_] = u_.head(n).sum();
    for (int o = 0; o < no_; ++o) g_[p1 + o + no_ * h] = z_.col(h).head(n).dot(e_.col(o).head(n));
  }
  for (int o = 0; o < no_; ++o) g_[p1 + o + no_ * nh_] = e_.col(o).head(n).sum();
}

// The float path's step by the Schur complement of J'J's output block. Ordered [hidden; outputs], J'J is
//   [Hid  C_o ...]   Hid = WW .* B'B,  C_o = D_o B'A (D_o = diag w2(o, h(q))),  out(o)-out(o') = delta_oo' A'A
//   [C_o'  A'A   ]   (A = [a 1]),
// so with K = A'A + d I (shared by the outputs) the hidden block's Schur complement is
//   S = Hid + d I - sum_o C_o K^-1 C_o' = WW .* (B'B - B'A K^-1 A'B) + d I
// (sum_o D_o X D_o = WW .* X): one 37 x 37 and one 108 x 108 Cholesky (for 2-36-2) instead of one 182 x 182.
// schur_blocks copies the blocks out of the float Gram once per epoch, solve_step_schur runs per damping.
void LmTrainer::schur_blocks(const Eigen::VectorXd& w) {
  const Eigen::Map<const Eigen::MatrixXd> w2(w.data() + nh_ * (ni_ + 1), no_, nh_);
  const int nhid = nh_ * (ni_ + 1);
  // W2'W2 by loops: Eigen's GEMM packs its operands first, which for 36 x 2 x 36 cost more than the product
  // (the same sums: each entry from 0 over the outputs in order, without FMA).
  ww_.resize(nh_, nh_);
  for (int c = 0; c < nh_; ++c)
    for (int r = 0; r < nh_; ++r) {
      double v = 0.0;
      for (int o = 0; o < no_; ++o) v += w2(o, r) * w2(o, c);
      ww_(r, c) = v;
    }
  for (int q0 = 0; q0 < nhid; q0 += nh_) wwx_.middleRows(q0, nh_) = ww_;
  // from G's lower triangle: the upper triangles of B'B and A'A, and B'A
  const Eigen::Index ldg = gf_.rows();
  simd::transposed_to_double(gf_.data(), ldg, nhid, nhid, true, bb_.data(), bb_.rows());
  simd::transposed_to_double(gf_.data() + nhid, ldg, nhid, nh_ + 1, false, ba_.data(), ba_.rows());
  simd::transposed_to_double(gf_.data() + nhid + nhid * ldg, ldg, nh_ + 1, nh_ + 1, true, kaa_.data(), kaa_.rows());
}

bool LmTrainer::solve_step_schur(double damping) {
  const Eigen::Map<const Eigen::MatrixXd> w2(w_.data() + nh_ * (ni_ + 1), no_, nh_);
  const int nhid = nh_ * (ni_ + 1), p1 = nhid;
  // K = U'U
  ku_.triangularView<Eigen::Upper>() = kaa_;
  ku_.diagonal().array() += damping;
  if (!simd::cholesky_upper(ku_)) return false;
  // Y = B'A U^-1, S = WW .* (B'B - Y Y') + d I (upper triangles)
  xk_ = ba_;
  simd::solve_right_upper(ku_, xk_);
  simd::schur_update_upper(bb_, xk_, wwx_, nh_, sc_);
  sc_.diagonal().array() += damping;
  if (!simd::cholesky_upper(sc_)) return false;
  // Right-hand side -g = [rh; ro]: z_o = K^-1 ro_o, S x = rh - sum_o C_o z_o, y_o = K^-1 (ro_o - C_o' x).
  rh_ = -g_.head(nhid);
  for (int o = 0; o < no_; ++o)
    for (int h = 0; h <= nh_; ++h) ro_(h, o) = -g_[p1 + o + no_ * h];
  for (int o = 0; o < no_; ++o) {
    auto z = dw_.head(nh_ + 1);
    z = ro_.col(o);
    cholesky_solve(ku_, z);
    // B'A z (the expression and so the rounding the float path has always used)
    Eigen::Map<Eigen::VectorXd>(tmp_.data(), nhid).noalias() =
        ba_.topRows(nhid) * Eigen::Map<const Eigen::VectorXd>(z.data(), ba_.cols());
    for (int q0 = 0; q0 < nhid; q0 += nh_)  // parameter q = h + H i
      for (int h = 0; h < nh_; ++h) rh_[q0 + h] -= w2(o, h) * tmp_[q0 + h];
  }
  cholesky_solve(sc_, rh_);
  for (int o = 0; o < no_; ++o) {
    for (int q0 = 0; q0 < nhid; q0 += nh_)
      for (int h = 0; h < nh_; ++h) tmp_[q0 + h] = w2(o, h) * rh_[q0 + h];
    Eigen::Map<Eigen::VectorXd>(ro_.col(o).data(), ba_.cols()).noalias() -=
        ba_.topRows(nhid).transpose() * Eigen::Map<const Eigen::VectorXd>(tmp_.data(), nhid);
  }
  cholesky_solve(ku_, ro_);
  dw_.head(nhid) = rh_;
  for (int o = 0; o < no_; ++o)
    for (int h = 0; h <= nh_; ++h) dw_[p1 + o + no_ * h] = ro_(h, o);
  return true;
}

// dw = -(J'J + damping I)^-1 g: the float path by the Schur complement, else a dense Cholesky of J'J.
bool LmTrainer::solve_step(double damping) {
  if (float_path_) return solve_step_schur(damping);
  dw_ = -g_;
  a_.triangularView<Eigen::Upper>() = jtj_;
  a_.diagonal().array() += damping;
  if (!simd::cholesky_upper(a_)) return false;
  cholesky_solve(a_, dw_);
  return true;
}

Eigen::MatrixXd LmTrainer::jacobian(const Mlp& net, const Eigen::MatrixXd& x) {
  setup(net, x.cols(), 0);
  net.get_params(w_);
  load(x, Eigen::MatrixXd::Zero(no_, x.cols()), xt_, tt_);
  sse(w_, xt_, tt_, n_, z_, e_);
  jt_ = Eigen::MatrixXd::Zero(np_, x.cols() * no_);
  fill_jacobian(w_, x);
  return jt_.transpose();
}

void LmTrainer::normal_equations_for_test(const Mlp& net, const Eigen::MatrixXd& x, const Eigen::MatrixXd& t,
                                          Eigen::MatrixXd& jtj, Eigen::VectorXd& g) {
  setup(net, x.cols(), 0);
  net.get_params(w_);
  load(x, t, xt_, tt_);
  load_float();
  sse_train(w_);
  normal_equations(w_);
  if (float_path_) assemble_jtj(gf_, w_);
  jtj = jtj_.selfadjointView<Eigen::Upper>();
  g = g_;
}

void LmTrainer::step_for_test(const Mlp& net, const Eigen::MatrixXd& x, const Eigen::MatrixXd& t, double damping,
                              Eigen::VectorXd& dw, Eigen::VectorXd& dw_dense) {
  Eigen::MatrixXd jtj;
  Eigen::VectorXd g;
  normal_equations_for_test(net, x, t, jtj, g);
  dw.resize(0);
  if (solve_step(damping)) dw = dw_;
  jtj.diagonal().array() += damping;
  const Eigen::LLT<Eigen::MatrixXd> llt(jtj);
  dw_dense.resize(0);
  if (llt.info() == Eigen::Success) dw_dense = llt.solve(-g);
}

LmSummary LmTrainer::train(Mlp& net, const Eigen::MatrixXd& x, const Eigen::MatrixXd& t,
                           const Eigen::MatrixXd& xval, const Eigen::MatrixXd& tval) {
  FS_DEMAND(x.rows() == net.inputs() && t.rows() == net.outputs() && x.cols() == t.cols() && x.cols() > 0);
  FS_DEMAND(xval.cols() == tval.cols());
  const LmOptions& op = options_;
  setup(net, x.cols(), xval.cols());
  load(x, t, xt_, tt_);
  load(xval, tval, xvt_, tvt_);
  load_float();
  LmSummary sum;
  if (op.record_history) sum.objective_history.reserve(static_cast<size_t>(op.max_epochs) + 1);
  const double n_err = static_cast<double>(x.cols() * no_);
  const bool use_val = xval.cols() > 0 && op.max_fail > 0;

  net.get_params(w_);
  double lambda = op.bayesian ? 0.0 : op.weight_decay;
  double e_d = sse_train(w_);
  double f = e_d + lambda * w_.squaredNorm();
  sum.initial_mse = e_d / n_err;
  if (op.record_history) sum.objective_history.push_back(f);
  double mu = op.mu;
  double best_val = use_val ? sse_val(w_) : 0.0;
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
    normal_equations(w_);
    if (lambda > 0) g_ += lambda * w_;
    if (g_.norm() < op.min_grad) {
      sum.status = LmStatus::kMinGrad;
      sum.message = "minimum gradient reached";
      break;
    }
    bool accepted = false;
    double f_try = f, ed_try = e_d;
    while (mu <= op.mu_max) {
      if (solve_step(mu + lambda)) {
        wtry_ = w_ + dw_;
        // A trial SSE >= f fails whatever the decay term adds, so its forward pass may stop there (the float
        // path's partial sums never exceed the full one: the same decisions, the same trajectory).
        ed_try = sse_train(wtry_, f);
        f_try = ed_try + lambda * wtry_.squaredNorm();
        if (f_try < f) {
          accepted = true;
          break;
        }
      }
      mu *= op.mu_inc;
    }
    if (!accepted) {
      sse_train(w_);  // restore activations/outputs at w_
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
        normal_equations(w_);
        a_.triangularView<Eigen::Upper>() = jtj_;
        a_.diagonal().array() += lambda;
        if (simd::cholesky_upper(a_)) {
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
      const double v = sse_val(w_);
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
  sum.final_mse = sse_train(w_) / n_err;
  sum.lambda = lambda;
  sum.effective_params = gamma;
  return sum;
}

}  // namespace fs::learn

#include "fs/learn/mlp.h"

#include <cmath>

namespace fs::learn {

std::string to_string(Activation a) { return a == Activation::kTanh ? "tanh" : "logistic"; }

Result<Activation> activation_from_string(const std::string& s) {
  if (s == "tanh" || s == "tansig") return Activation::kTanh;
  if (s == "logistic" || s == "logsig") return Activation::kLogistic;
  return Error{"unknown activation '" + s + "' (tanh or logistic)"};
}

MinMaxScaling MinMaxScaling::fit(const Eigen::MatrixXd& data) {
  MinMaxScaling s;
  s.min = data.rowwise().minCoeff();
  const Eigen::VectorXd max = data.rowwise().maxCoeff();
  s.gain.resize(s.min.size());
  for (Eigen::Index i = 0; i < s.min.size(); ++i) {
    const double range = max[i] - s.min[i];
    s.gain[i] = range > 1e-12 ? 2.0 / range : 1.0;
    if (range <= 1e-12) s.min[i] -= 1.0;  // constant component maps to 0
  }
  return s;
}

Mlp::Mlp(int inputs, int hidden, int outputs, Activation act)
    : act_(act),
      w1_(Eigen::MatrixXd::Zero(hidden, inputs)),
      w2_(Eigen::MatrixXd::Zero(outputs, hidden)),
      b1_(Eigen::VectorXd::Zero(hidden)),
      b2_(Eigen::VectorXd::Zero(outputs)) {
  set_identity_scaling();
}

void Mlp::set_identity_scaling() {
  in_.min = Eigen::VectorXd::Constant(inputs(), -1.0);
  in_.gain = Eigen::VectorXd::Ones(inputs());
  out_.min = Eigen::VectorXd::Constant(outputs(), -1.0);
  out_.gain = Eigen::VectorXd::Ones(outputs());
}

void Mlp::get_params(Eigen::Ref<Eigen::VectorXd> p) const {
  FS_DEMAND(p.size() == num_params());
  Eigen::Index k = 0;
  p.segment(k, w1_.size()) = w1_.reshaped();
  k += w1_.size();
  p.segment(k, b1_.size()) = b1_;
  k += b1_.size();
  p.segment(k, w2_.size()) = w2_.reshaped();
  k += w2_.size();
  p.segment(k, b2_.size()) = b2_;
}

Eigen::VectorXd Mlp::params() const {
  Eigen::VectorXd p(num_params());
  get_params(p);
  return p;
}

void Mlp::set_params(const Eigen::Ref<const Eigen::VectorXd>& p) {
  FS_DEMAND(p.size() == num_params());
  Eigen::Index k = 0;
  w1_.reshaped() = p.segment(k, w1_.size());
  k += w1_.size();
  b1_ = p.segment(k, b1_.size());
  k += b1_.size();
  w2_.reshaped() = p.segment(k, w2_.size());
  k += w2_.size();
  b2_ = p.segment(k, b2_.size());
}

void Mlp::init_nguyen_widrow(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double beta = 0.7 * std::pow(static_cast<double>(hidden()), 1.0 / std::max(1, inputs()));
  for (int h = 0; h < hidden(); ++h) {
    for (int i = 0; i < inputs(); ++i) w1_(h, i) = u(rng);
    const double n = w1_.row(h).norm();
    if (n > 0) w1_.row(h) *= beta / n;
    // Biases spread evenly over [-beta, beta] (as MATLAB's initnw) with the sign of a random draw.
    const double frac = hidden() > 1 ? 2.0 * h / (hidden() - 1) - 1.0 : 0.0;
    b1_[h] = beta * frac * (u(rng) < 0 ? -1.0 : 1.0);
  }
  for (Eigen::Index i = 0; i < w2_.size(); ++i) w2_.data()[i] = 0.5 * u(rng);
  for (Eigen::Index i = 0; i < b2_.size(); ++i) b2_[i] = 0.5 * u(rng);
}

void Mlp::forward_scaled(const double* xs, double* ys) const {
  const int I = inputs(), H = hidden(), O = outputs();
  for (int o = 0; o < O; ++o) ys[o] = b2_[o];
  for (int h = 0; h < H; ++h) {
    double z = b1_[h];
    for (int i = 0; i < I; ++i) z += w1_(h, i) * xs[i];
    const double a = act(act_, z);
    for (int o = 0; o < O; ++o) ys[o] += w2_(o, h) * a;
  }
}

void Mlp::predict(const double* x, double* y) const {
  constexpr int kMax = 64;
  FS_DEMAND(inputs() <= kMax && outputs() <= kMax);
  double xs[kMax], ys[kMax];
  for (int i = 0; i < inputs(); ++i) xs[i] = in_.apply(i, x[i]);
  forward_scaled(xs, ys);
  for (int o = 0; o < outputs(); ++o) y[o] = out_.invert(o, ys[o]);
}

}  // namespace fs::learn

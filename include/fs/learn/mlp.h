#pragma once
/// @file
/// Mlp: a feed-forward net with one hidden layer (tanh or logistic units) and a linear output layer, with
/// MATLAB-style mapminmax scaling of inputs and outputs to [-1, 1] stored with the weights. Inputs and outputs
/// of `predict` are in raw units (metres for positions); the weights act on scaled values.
///
/// Parameter vector layout (used by the trainer and the weight file): W1 (hidden x inputs, column-major),
/// b1 (hidden), W2 (outputs x hidden, column-major), b2 (outputs).

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <string>

#include "fs/common/result.h"

namespace fs::learn {

enum class Activation : std::uint8_t { kTanh = 0, kLogistic = 1 };
std::string to_string(Activation a);
Result<Activation> activation_from_string(const std::string& s);

/// Affine map of each component to [-1, 1] from its [min, max] (MATLAB mapminmax); a constant component
/// (max == min) maps to 0 ... passes through with gain 1.
struct MinMaxScaling {
  Eigen::VectorXd min;   ///< per component, raw units
  Eigen::VectorXd gain;  ///< 2 / (max - min), or 1 when max == min

  /// Fits to the columns of `data` (components x samples).
  static MinMaxScaling fit(const Eigen::MatrixXd& data);
  int size() const { return static_cast<int>(min.size()); }
  double apply(int i, double raw) const { return (raw - min[i]) * gain[i] - 1.0; }
  double invert(int i, double scaled) const { return (scaled + 1.0) / gain[i] + min[i]; }
};

class Mlp {
 public:
  Mlp() = default;
  Mlp(int inputs, int hidden, int outputs, Activation act = Activation::kTanh);

  int inputs() const { return static_cast<int>(w1_.cols()); }
  int hidden() const { return static_cast<int>(w1_.rows()); }
  int outputs() const { return static_cast<int>(w2_.rows()); }
  Activation activation() const { return act_; }
  /// Number of weights and biases.
  int num_params() const { return hidden() * (inputs() + 1) + outputs() * (hidden() + 1); }

  const Eigen::MatrixXd& w1() const { return w1_; }
  const Eigen::VectorXd& b1() const { return b1_; }
  const Eigen::MatrixXd& w2() const { return w2_; }
  const Eigen::VectorXd& b2() const { return b2_; }

  /// Copies the parameters into `p` (size num_params(), layout above).
  void get_params(Eigen::Ref<Eigen::VectorXd> p) const;
  Eigen::VectorXd params() const;
  /// Sets the parameters from `p` (size num_params()).
  void set_params(const Eigen::Ref<const Eigen::VectorXd>& p);

  MinMaxScaling& input_scaling() { return in_; }
  MinMaxScaling& output_scaling() { return out_; }
  const MinMaxScaling& input_scaling() const { return in_; }
  const MinMaxScaling& output_scaling() const { return out_; }
  /// Identity-like scaling (min -1, gain 1) so that raw == scaled.
  void set_identity_scaling();

  /// Nguyen-Widrow initialisation of the hidden layer (inputs assumed scaled to [-1, 1]) and uniform
  /// [-0.5, 0.5] output weights, from `rng`.
  void init_nguyen_widrow(std::mt19937_64& rng);

  /// Hidden activation and its derivative (as a function of the activation value a).
  static double act(Activation a, double z) { return a == Activation::kTanh ? std::tanh(z) : 1.0 / (1.0 + std::exp(-z)); }
  static double act_deriv_from_value(Activation a, double v) { return a == Activation::kTanh ? 1.0 - v * v : v * (1.0 - v); }

  /// Output for scaled input `xs` (inputs()) into scaled `ys` (outputs()); no allocation.
  void forward_scaled(const double* xs, double* ys) const;
  /// Output in raw units for raw input `x` (inputs()); no allocation.
  void predict(const double* x, double* y) const;

 private:
  Activation act_ = Activation::kTanh;
  Eigen::MatrixXd w1_, w2_;
  Eigen::VectorXd b1_, b2_;
  MinMaxScaling in_, out_;
};

}  // namespace fs::learn

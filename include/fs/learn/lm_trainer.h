#pragma once
/// @file
/// LmTrainer: Levenberg-Marquardt training of an Mlp with MATLAB `trainlm` semantics (mu adaptation, min_grad,
/// goal, max epochs, early stopping on a validation set with the best weights restored), an analytic Jacobian,
/// optional weight decay and `trainbr`-style Bayesian regularisation (MacKay's evidence update of the decay).
/// Style of Ceres' TinySolver: Options with defaults, a Summary with a Status; every buffer is allocated in
/// `setup()` (once per problem size) and the epoch loop allocates nothing.
///
/// Data are given in *scaled* units (the net's MinMaxScaling already applied): X is inputs x samples, T is
/// outputs x samples. The objective is F(w) = SSE(w) + lambda * |w|^2 (lambda = 0 without regularisation).

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "fs/common/result.h"
#include "fs/learn/mlp.h"

namespace fs::learn {

struct LmOptions {
  int max_epochs = 1000;      ///< trainlm epochs
  double mu = 1e-3;           ///< initial damping
  double mu_dec = 0.1;        ///< factor on mu after an accepted step
  double mu_inc = 10.0;       ///< factor on mu after a rejected step
  double mu_max = 1e10;       ///< stop when mu exceeds this
  double min_grad = 1e-7;     ///< stop when |gradient of F| (scaled units) is below this
  double goal = 0.0;          ///< stop when the training mse (scaled units) is <= this
  int max_fail = 6;           ///< validation checks: stop after this many epochs without a new best (0 = off)
  double weight_decay = 0.0;  ///< lambda in F = SSE + lambda |w|^2 (fixed unless `bayesian`)
  bool bayesian = false;      ///< update lambda each epoch by MacKay's evidence rule (as MATLAB trainbr)
  bool record_history = false;  ///< keep F after every accepted step in Summary::objective_history

  Status validate() const;
};

enum class LmStatus { kMaxEpochs, kGoal, kMinGrad, kMuMax, kValidationStop };
std::string to_string(LmStatus s);

struct LmSummary {
  LmStatus status = LmStatus::kMaxEpochs;
  int epochs = 0;                ///< epochs run (accepted or final rejected)
  double final_mse = 0.0;        ///< training mse (scaled units) of the returned weights
  double best_val_mse = -1.0;    ///< validation mse of the returned weights (-1 without validation)
  double initial_mse = 0.0;      ///< training mse before the first epoch
  double lambda = 0.0;           ///< final weight decay (Bayesian: the evidence estimate)
  double effective_params = 0.0; ///< Bayesian: gamma, the effective number of parameters
  std::string message;           ///< human-readable stop reason
  std::vector<double> objective_history;  ///< F after each accepted step (when record_history)
};

class LmTrainer {
 public:
  /// From this many training samples on (and without `bayesian`), the float path: forward passes, J'J's
  /// products and J'e in float (F accumulated in double, the step solved in double).
  static constexpr int kFloatProductsMinSamples = 256;

  explicit LmTrainer(LmOptions options = {});

  /// Trains `net` in place from its current weights. `xval`/`tval` may be empty (0 columns): no early stop.
  LmSummary train(Mlp& net, const Eigen::MatrixXd& x, const Eigen::MatrixXd& t, const Eigen::MatrixXd& xval,
                  const Eigen::MatrixXd& tval);

  /// The analytic Jacobian of the outputs (row n*outputs+o, column = parameter) at `net`'s weights for the
  /// scaled inputs `x`; for tests (gradient check) and diagnostics.
  Eigen::MatrixXd jacobian(const Mlp& net, const Eigen::MatrixXd& x);

  /// J'J and J'e as the epoch loop builds them (structured, without J), for tests against the dense J.
  void normal_equations_for_test(const Mlp& net, const Eigen::MatrixXd& x, const Eigen::MatrixXd& t,
                                 Eigen::MatrixXd& jtj, Eigen::VectorXd& g);

  /// The step the epoch loop takes at `net`'s weights for damping `damping` (the float path: by the Schur
  /// complement of the output block) and the dense Cholesky solve of (J'J + damping I) dw = -J'e from the same
  /// J'J and J'e; either is empty when its factorisation fails. For tests.
  void step_for_test(const Mlp& net, const Eigen::MatrixXd& x, const Eigen::MatrixXd& t, double damping,
                     Eigen::VectorXd& dw, Eigen::VectorXd& dw_dense);
  const LmOptions& options() const { return options_; }

 private:
  void setup(const Mlp& net, Eigen::Index n, Eigen::Index nval);
  // Columns of M = [B A 1] (normal_equations); the float M has the error columns E after them.
  int m_cols() const { return nh_ * (ni_ + 2) + 1; }
  static void load(const Eigen::MatrixXd& x, const Eigen::MatrixXd& t, Eigen::MatrixXd& xt, Eigen::MatrixXd& tt);
  double sse(const Eigen::VectorXd& w, const Eigen::MatrixXd& xt, const Eigen::MatrixXd& tt, Eigen::Index n,
             Eigen::MatrixXd& z, Eigen::MatrixXd& e);
  double sse_float(const Eigen::VectorXd& w, const Eigen::MatrixXf& xt, const Eigen::MatrixXf& tt, Eigen::Index n,
                   float* a, float* e, double stop);
  // With a finite stop the float path may return a partial SSE >= stop (simd::forward_float).
  double sse_train(const Eigen::VectorXd& w, double stop = std::numeric_limits<double>::infinity());
  double sse_val(const Eigen::VectorXd& w);
  void load_float();
  bool solve_step(double damping);
  void schur_blocks(const Eigen::VectorXd& w);
  bool solve_step_schur(double damping);
  void fill_jacobian(const Eigen::VectorXd& w, const Eigen::MatrixXd& x);
  template <class MatM>
  void build_m(MatM& m);
  void gradient_from_gram(const Eigen::VectorXd& w);
  template <class MatG>
  void assemble_jtj(const MatG& gm, const Eigen::VectorXd& w);
  void normal_equations(const Eigen::VectorXd& w);

  LmOptions options_;
  int ni_ = 0, nh_ = 0, no_ = 0, np_ = 0;
  Eigen::Index n_ = -1, nval_ = -1;
  Activation act_ = Activation::kTanh;
  Eigen::MatrixXd jt_;               // np x (n*no): transposed Jacobian (tests only)
  // Samples are rows (padded with zero rows): inputs, targets, activations, errors y - t.
  Eigen::MatrixXd xt_, tt_, z_, e_;  // training
  Eigen::MatrixXd xvt_, tvt_, zv_, ev_;  // validation
  Eigen::VectorXd d_, u_;            // activation derivatives, gradient terms (one hidden unit)
  // Float path (float_path_: >= kFloatProductsMinSamples samples, not Bayesian): M = [B A 1 E] zero-padded in
  // float, the forward pass writing A and E into it, and M's Gram matrix (which then also holds J'e's terms).
  bool float_path_ = false;
  Eigen::MatrixXf mf_, gf_;
  Eigen::MatrixXf xtf_, ttf_, xvtf_, tvtf_, avf_, evf_;  // float inputs/targets; validation activations/errors
  Eigen::VectorXf wf_;               // weights in float
  // The Schur complement solve (float path): B'B (upper), B'A (rows padded to 8), A'A (upper) in double,
  // WW(q % H, h) (rows padded); K's factor, Y = B'A U^-1, S, the output part of the right-hand side.
  Eigen::MatrixXd bb_, ba_, kaa_, wwx_, ku_, xk_, sc_, ro_;
  Eigen::VectorXd rh_, tmp_;
  Eigen::MatrixXd md_, gd_;          // the same in double (small problems, Bayesian)
  Eigen::MatrixXd ww_;               // W2'W2
  Eigen::MatrixXd jtj_, a_;          // np x np (upper triangles)
  Eigen::MatrixXd inv_;              // np x np (Bayesian trace)
  Eigen::VectorXd g_, dw_, w_, wtry_, wbest_;
};

}  // namespace fs::learn

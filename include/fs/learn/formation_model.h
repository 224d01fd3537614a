#pragma once
/// @file
/// FormationModel: fast inference of one context's trained formation (FormationWeights) for fs_player and the
/// tools. Agents are evaluated in the scheme's learning order, so leaders are computed first and followers
/// read the leaders' *estimated* positions (paper §4.2). Weights are compiled at load time into one fused
/// affine-tanh-affine float net per ensemble member (input/output scaling and logistic units folded into the
/// weights); `targets()` uses fixed-size stack buffers: no allocation, thread-safe, ~2 us for 11 2-36-2
/// nets (bench/learn). Features: the ball, plus `extra_features()` in order.
///
/// FormationSet loads one weight file per context and picks the model by context name.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "fs/common/result.h"
#include "fs/learn/formation_function.h"
#include "fs/learn/formation_weights.h"

namespace fs::learn {

class FormationModel final : public FormationFunction {
 public:
  static constexpr int kMaxInputs = 64;   ///< per net
  static constexpr int kMaxHidden = 256;  ///< per net

  /// Compiles `weights` (validated); error on shapes beyond kMaxInputs/kMaxHidden.
  static Result<FormationModel> create(const FormationWeights& weights);
  /// Loads and compiles a weight file; errors name the file and the problem (missing, corrupt, checksum,
  /// version, shape).
  static Result<FormationModel> load(const std::string& path);

  Targets targets(const FormationFeatures& f) const override;
  Vector2D target(int unum, const FormationFeatures& f) const override;
  const std::vector<std::string>& extra_features() const override { return extra_; }
  std::string kind() const override { return "nets"; }

  const std::string& context() const { return context_; }
  const std::vector<int>& order() const { return order_; }
  const FormationWeights& weights() const { return weights_; }

 private:
  struct Net {
    int n_in = 0, n_hidden = 0, n_pad = 0;  // n_pad: hidden rounded up to a multiple of 4
    std::vector<float> w1t;                 // n_in x n_pad (input-major), raw-input weights
    std::vector<float> b1;                  // n_pad
    std::vector<float> w2;                  // 2 x n_pad (row-major), raw-output weights incl. 1/ensemble
    float b2[2] = {0, 0};
  };
  struct Agent {
    std::vector<int> slots;  // input value slots, in net input order
    std::vector<Net> nets;
  };
  // Slot layout: [0..1] ball, [2..2+n_extra) extra features, then 2 per agent (estimated positions).
  int agent_slot(int unum) const { return 2 + static_cast<int>(extra_.size()) + 2 * (unum - 1); }
  void eval_agent(int unum, double* slots) const;
  int run(const FormationFeatures& f, double* slots, int stop_after) const;

  FormationWeights weights_;
  std::string context_;
  std::vector<int> order_;
  std::vector<std::string> extra_;
  std::array<Agent, kNumAgents> agents_;
};

/// One FormationModel per context, loaded from weight files.
class FormationSet {
 public:
  /// Loads every file; error on the first that fails or on two files with the same context.
  static Result<FormationSet> load(const std::vector<std::string>& paths);
  /// The model of `context`, or nullptr.
  const FormationModel* find(const std::string& context) const;
  std::vector<std::string> contexts() const;

 private:
  std::map<std::string, std::shared_ptr<const FormationModel>> models_;
};

}  // namespace fs::learn

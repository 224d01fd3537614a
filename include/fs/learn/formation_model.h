#pragma once
/// @file
/// FormationModel: fast inference of one context's trained formation (FormationWeights) for fs_player and the
/// tools. Agents are evaluated leaders first (by depth in the scheme's DAG), so followers read the leaders'
/// *estimated* positions (paper §4.2). Weights are compiled at load time into one fused affine-tanh-affine
/// float net per agent (its ensemble members' hidden units side by side; input/output scaling, logistic units
/// and the ensemble mean folded into the weights); agents share one block stream (consecutive agents with the
/// same inputs in one group, their units packed), and the whole plan is run by a single kernel call
/// (simd_infer.h); `targets()` uses fixed-size stack
/// buffers: no allocation, thread-safe (bench/learn times it). Features: the ball, plus `extra_features()` in order.
///
/// FormationSet loads one weight file per context and picks the model by context name.

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "fs/common/result.h"
#include "fs/learn/formation_function.h"
#include "fs/learn/formation_weights.h"
#include "fs/learn/simd_infer.h"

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
  // Slot layout: [0..1] ball, [2..2+n_extra) extra features, then 2 per agent (estimated positions) in plan
  // order.
  int agent_slot(int unum) const { return 2 + static_cast<int>(extra_.size()) + 2 * plan_pos_[unum - 1]; }
  // Runs the first n_nets nets of plan_.
  void run(const FormationFeatures& f, float* slots, int n_nets) const;
  template <size_t... U>
  Targets targets_from(const float* slots, std::index_sequence<U...>) const;

  FormationWeights weights_;
  std::string context_;
  std::vector<int> order_;
  std::vector<std::string> extra_;
  // The compiled plan: one net per agent (its ensemble's units back to back), leaders first, groups of
  // consecutive nets with the same inputs; weights back to back (simd_infer.h).
  simd::InferPlan plan_;
  std::array<int, kNumAgents> steps_through_{};  // plan_ nets up to and including agent u's
  std::array<int, kNumAgents> plan_pos_{};       // agent u's position in plan_ (its slot pair)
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

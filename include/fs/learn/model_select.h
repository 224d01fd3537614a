#pragma once
/// @file
/// Model selection for fs_train's default recipe: a small grid of candidate recipes (hidden size x none /
/// weight decay / Bayesian regularisation, with and without mirror augmentation) is scored by the mean
/// position error (eq. 1, metres) on held-out rows, and the best one is trained as the final model (an
/// ensemble of 5 nets when the training part is small). Held-out rows: the validation part when it has at
/// least `min_val_rows` rows, else k-fold cross-validation over the training and validation rows together (an
/// expert file of 115 rows has a validation part of 12, too few to rank recipes). The paper's plain recipe
/// (2-36-2, trainlm, early stopping) is one of the candidates.

#include <string>
#include <vector>

#include "fs/common/result.h"
#include "fs/learn/formation_trainer.h"

namespace fs::learn {

struct Recipe {
  std::string name;      ///< e.g. "h16 bayes mirror"
  TrainOptions options;  ///< the model options (threads, seed, pairs, context, progress come from the caller)
};

/// The paper's recipe (§6.1): 36 tanh hidden units, trainlm, early stopping after 6 failed validation checks,
/// one net per agent: TrainOptions' defaults.
TrainOptions paper_recipe(const TrainOptions& base = {});
/// The candidates, each a copy of `base` with its model options set.
std::vector<Recipe> default_candidates(const TrainOptions& base);

struct SelectOptions {
  int min_val_rows = 40;      ///< below this, k-fold cross-validation over train + validation
  int folds = 3;
  int ensemble = 5;           ///< final ensemble size when the training part has < ensemble_max_rows rows
  int ensemble_max_rows = 256;
  SplitOptions split;         ///< fold grouping (twins_together) and the inner train/validation fractions
};

struct Selection {
  std::vector<Recipe> candidates;
  std::vector<double> scores;  ///< held-out mean error (m) of each candidate
  int chosen = -1;
  std::string method;          ///< "validation part (N rows)" or "K-fold cross-validation (N rows)"
  TrainOptions final_options;  ///< the chosen recipe with the final ensemble size
  /// The chosen recipe learns from the validation rows too (Bayesian without early stopping, as trainbr).
  bool use_val_for_training = false;
  double seconds = 0;
  std::string summary() const;  ///< one line: chosen recipe, score, method
  std::string to_json() const;  ///< {"recipe", "method", "score_m", "candidates": [{name, score_m}], ...}
};

/// Scores `candidates` (default_candidates(base) when empty) on `train`/`val` as described above.
Result<Selection> select_model(const Scheme& scheme, const SnapshotTable& train, const SnapshotTable& val,
                               const TrainOptions& base, const SelectOptions& options = {},
                               std::vector<Recipe> candidates = {});

/// Trains `options` on `train` with `val` for early stopping, or on train + val without early stopping when
/// the recipe is Bayesian with max_fail 0 (trainbr); the one place that rule lives.
Result<TrainResult> train_recipe(const Scheme& scheme, const SnapshotTable& train, const SnapshotTable& val,
                                 const TrainOptions& options);
bool learns_from_validation(const TrainOptions& o);

}  // namespace fs::learn

#pragma once
/// @file
/// The work behind fs_train's subcommands (the main only parses options): train (split, train, evaluate nets
/// and the Delaunay baseline side by side, write weights and report), eval, import.

#include <string>

#include "fs/common/result.h"
#include "fs/learn/formation_eval.h"
#include "fs/learn/formation_trainer.h"
#include "fs/learn/model_select.h"

namespace fs::learn {

struct TrainCommand {
  std::string data, val, test, scheme = "ball", out, report, context, pairs;
  TrainOptions options;
  SplitOptions split;
  int loo = 0;  ///< leave-one-out over the first `loo` rows (0 = off)
  bool quiet = false;
  /// "auto": choose the model options on held-out rows (model_select.h); "paper": `options` as given (their
  /// defaults are the paper's recipe).
  std::string recipe = "auto";
  SelectOptions select;  ///< its `split` is set from `split`
};

struct EvalCommand {
  std::string weights, data, report, delaunay_from;
  bool match_roles = false;  ///< pair the field players by least total distance in each row (evaluate_matched)
};

Status run_train(TrainCommand cmd);
Status run_eval(const EvalCommand& cmd);
Status run_import(const std::string& conf, const std::string& out_csv);

/// Pools stats of disjoint sample sets (as if evaluated together).
ErrorStats merge(const ErrorStats& a, const ErrorStats& b);

/// Leave-one-out over the first `n` rows of `data`: each row is predicted by nets trained on the other rows
/// (split into train/validation by `split`'s proportions) and by the Delaunay baseline of the other rows.
struct LooResult {
  ErrorStats nets, delaunay, delaunay_mirror;
};
Result<LooResult> leave_one_out(const Scheme& scheme, const SnapshotTable& data, int n, const TrainOptions& options,
                                const SplitOptions& split);

}  // namespace fs::learn

#pragma once
/// @file
/// Error figures of a FormationFunction on a snapshot table (paper §4.3): per (sample, agent) the Euclidean
/// distance between the data's target and the function's output, with leaders computed first and followers
/// fed the leaders' estimates (the function does that). Rows whose ball or required extra features are
/// missing are skipped; (sample, agent) pairs whose target is missing are skipped.

#include <array>
#include <string>

#include "fs/learn/formation_function.h"
#include "fs/learn/snapshot_table.h"

namespace fs::learn {

struct ErrorStats {
  int samples = 0;           ///< rows evaluated
  int pairs = 0;             ///< (sample, agent) distances averaged
  double mean_error_m = 0;   ///< eq. 1: mean distance over samples and agents, metres
  double std_m = 0;          ///< standard deviation of those distances, metres
  double max_error_m = 0;    ///< mean over samples of the largest agent error, metres
  double sse = 0;            ///< eq. 2: sum of squared coordinate errors, m^2
};

struct EvalResult {
  ErrorStats all;
  std::array<ErrorStats, kNumAgents> agents;  ///< per agent (max_error_m = that agent's largest error)
  int skipped_rows = 0;                       ///< rows lacking ball or extra features
};

/// Evaluates `f` on `table` (which needs ball_x, ball_y and the function's extra features; agents' target
/// columns may be partly missing). Error when a needed column is absent.
Result<EvalResult> evaluate(const FormationFunction& f, const SnapshotTable& table);

/// As `evaluate`, but in each row the field players (2..11) of `f` and of the data are paired by the
/// assignment of least total distance (the goalie with the goalie): how far two formations' shapes are apart
/// when their numbering of the roles differs (e.g. ours and helios-base's). Rows lacking a player are skipped.
Result<EvalResult> evaluate_matched(const FormationFunction& f, const SnapshotTable& table);

/// JSON object text of the stats: {"samples","mean_error_m","std_m","max_error_m","sse"}.
std::string to_json(const ErrorStats& s);

}  // namespace fs::learn

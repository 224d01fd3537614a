#pragma once
/// @file
/// The weight vector of the linear marking weight function (paper §6 "Mark") and its JSON file.
///
/// File format (UTF-8 JSON, every field required, no others allowed):
/// ```json
/// { "format": "fs-mark-weights", "version": 1,
///   "weights": { "agent_to_opponent": -1.0, "opponent_to_goal": -0.2,
///                "opponent_to_ball": -0.05, "danger": 8.0, "keep": 2.0 },
///   "comment": "optional free text" }
/// ```

#include <array>
#include <string>

#include "fs/common/result.h"

namespace fs::assign {

/// Coefficients of weight(our player i, opponent j) = sum_f coefficient_f * feature_f(i, j); see
/// `MarkFeatures`. Larger weight = better pairing. The defaults are the hand-set weights.
struct MarkWeights {
  double agent_to_opponent = -1.0;  ///< per metre from our player to the opponent's marking point
  double opponent_to_goal = -0.2;   ///< per metre from the opponent to our goal centre
  double opponent_to_ball = -0.05;  ///< per metre from the opponent to the ball
  double danger = 8.0;              ///< per unit of the opponent's danger priority (0..1)
  double keep = 2.0;                ///< bonus when the player marked this opponent last cycle (stickiness)

  static constexpr int kSize = 5;
  /// In the order above (the PSO search vector).
  std::array<double, kSize> to_array() const {
    return {agent_to_opponent, opponent_to_goal, opponent_to_ball, danger, keep};
  }
  static MarkWeights from_array(const std::array<double, kSize>& a) { return {a[0], a[1], a[2], a[3], a[4]}; }
  /// Field names in the order of `to_array`.
  static constexpr std::array<const char*, kSize> kNames = {"agent_to_opponent", "opponent_to_goal",
                                                            "opponent_to_ball", "danger", "keep"};

  /// Every coefficient must be finite; names the first that is not.
  Status validate() const;
  bool operator==(const MarkWeights&) const = default;
};

/// Parses the JSON text of a weight file; `source` (a file name) prefixes every error message.
Result<MarkWeights> parse_mark_weights(const std::string& text, const std::string& source = "mark weights");
/// The file's JSON text (with `comment` when not empty).
std::string to_json_text(const MarkWeights& w, const std::string& comment = {});
/// Loads a weight file. Errors name the file and the field (missing, wrong type, non-finite, unknown).
Result<MarkWeights> load_mark_weights(const std::string& path);
/// Writes atomically (temporary file in the same directory, then rename): the file is either the old one or
/// the complete new one.
Status save_mark_weights(const MarkWeights& w, const std::string& path, const std::string& comment = {});

/// `W1,W2,W3,W4,W5` (the order of `to_array`) with %.17g, so that parse_mark_weight_list gives back the same
/// doubles: how fs_tune hands one particle to another process.
std::string to_weight_list(const MarkWeights& w);
/// Parses to_weight_list's form; errors say what is wrong (count, a non-number, a non-finite value).
Result<MarkWeights> parse_mark_weight_list(const std::string& text);

/// Writes `text` to `path` atomically (temp + rename). Shared by the assign tools.
Status write_file_atomically(const std::string& path, const std::string& text);

}  // namespace fs::assign

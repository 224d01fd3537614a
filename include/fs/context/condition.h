#pragma once
/// @file
/// Conditions of context transitions: a small expression tree over `GameState`, written by the expert in
/// JSON (see docs/modules/context.md for the language) and parsed by `parse_condition`.

#include <bitset>
#include <string>
#include <vector>

#include "fs/common/result.h"
#include "fs/context/game_state.h"

namespace fs::context {

/// Numeric fields a condition can compare.
enum class NumberField { BallX, BallY, BallAbsY, ScoreDiff, Time };

class Condition {
 public:
  using ModeSet = std::bitset<static_cast<std::size_t>(rcss::PlayMode::MAX)>;

  /// Always true (the JSON literal `true`).
  static Condition always();
  static Condition all(std::vector<Condition> children);
  static Condition any(std::vector<Condition> children);
  static Condition negate(Condition child);
  /// True when the play mode is in `when_left` (we play on the left) or `when_right` (on the right).
  static Condition play_mode(ModeSet when_left, ModeSet when_right);
  /// True when the state's ball control is one of those with their bit set (bit = enum value).
  static Condition ball_control(unsigned mask);
  /// lo (<, or <= when lo_inclusive) field (<, or <= when hi_inclusive) hi; use +-inf for an open side.
  static Condition number(NumberField field, double lo, bool lo_inclusive, double hi, bool hi_inclusive);
  static Condition broke_through(bool value);

  bool holds(const GameState& s) const;
  /// Whether the condition looks at the play mode anywhere (set-play transitions).
  bool mentions_play_mode() const;

 private:
  enum class Kind { Always, All, Any, Not, PlayMode, BallControl, Number, BrokeThrough };
  Kind kind_ = Kind::Always;
  std::vector<Condition> children_;
  ModeSet when_left_, when_right_;
  unsigned mask_ = 0;
  NumberField field_ = NumberField::BallX;
  double lo_ = 0.0, hi_ = 0.0;
  bool lo_inclusive_ = false, hi_inclusive_ = false, flag_ = false;
};

/// The play modes a name in a condition stands for: a wire name ("kick_in_l", "play_on") means that mode
/// whatever our side; a relative name, a side-suffixed wire name with `_ours`/`_theirs` instead of `_l`/`_r`
/// ("kick_in_ours", "corner_kick_theirs", "foul_charge_theirs" = they fouled), resolves by our side.
/// Returns false for an unknown name.
bool resolve_play_mode_name(const std::string& name, Condition::ModeSet& when_left,
                            Condition::ModeSet& when_right);

/// Parses a condition from JSON text (used by the config loader and tests). `path` names the place in the
/// file for error messages, e.g. "transitions[3] (normal -> attack): when".
Result<Condition> parse_condition_text(const std::string& json_text, const std::string& path);

}  // namespace fs::context

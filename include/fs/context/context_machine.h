#pragma once
/// @file
/// The context state machine: one per player, updated once per cycle with the current `GameState`.
///
/// Each cycle, every transition that applies from the active context counts the consecutive cycles its
/// condition has held (reset to 0 when it fails). A transition is *ready* when it is immediate and holds
/// now, or when it has held for its `min_cycles` and the active context has been active for at least
/// `min_dwell_cycles`. The ready transition with the highest priority (earlier in the file on ties) is
/// taken; at most one switch per cycle; all counters restart after a switch. So a condition that flickers
/// every cycle never switches (for min_cycles >= 2), while set-play transitions switch at once.

#include <functional>
#include <vector>

#include "fs/context/context_config.h"
#include "fs/context/game_state.h"

namespace fs::context {

class ContextMachine {
 public:
  /// Called on every switch with the old and new context and the transition taken.
  using ChangeCallback = std::function<void(const Context& from, const Context& to, const Transition& via)>;

  /// `config` must come from `parse_context_config` / `load_context_config` (validated).
  explicit ContextMachine(ContextConfig config);

  /// Advances one cycle and returns the active context (after a possible switch).
  const Context& update(const GameState& state);
  /// The active context.
  const Context& current() const { return config_.contexts[current_]; }
  int current_index() const { return current_; }
  /// Whether the last `update` switched context.
  bool changed() const { return changed_; }
  /// Cycles the active context has been active (0 on the cycle it was entered).
  int cycles_in_context() const { return cycles_in_context_; }
  /// Back to the initial context with all counters cleared.
  void reset();
  void set_change_callback(ChangeCallback cb) { on_change_ = std::move(cb); }
  const ContextConfig& config() const { return config_; }

 private:
  ContextConfig config_;
  int current_ = 0;
  int cycles_in_context_ = 0;
  bool changed_ = false;
  std::vector<int> held_;  // consecutive cycles each transition's condition has held
  ChangeCallback on_change_;
};

}  // namespace fs::context

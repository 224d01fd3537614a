#pragma once
/// @file
/// The active context each cycle. With a contexts file (fs_context's JSON model, e.g. formations/contexts.json)
/// the expert state machine decides from a `GameState` summary of the world model (play mode, ball position in
/// our frame, ball control by intercept times, score, time, break-through); without one a built-in mapping from
/// the play mode is used (`Formation::context_of`).

#include <memory>
#include <optional>
#include <string>

#include "fs/common/result.h"
#include "fs/context/context_machine.h"
#include "fs/context/game_state.h"
#include "fs/world/world_model.h"

namespace fs::agent {

class ContextSource {
 public:
  /// Built-in mapping only.
  ContextSource() = default;
  /// Loads `path` (fs_context JSON); errors name the file and the problem.
  static Result<ContextSource> load(const std::string& path);

  /// Advances one cycle and returns the active context's name.
  const std::string& update(const world::WorldModel& wm);
  const std::string& current() const { return current_; }
  bool uses_machine() const { return machine_ != nullptr; }

  /// The GameState the machine sees (public for tests and the trace).
  static context::GameState game_state(const world::WorldModel& wm);

 private:
  std::shared_ptr<context::ContextMachine> machine_;  // shared: ContextSource is copied into the Decision
  std::string current_ = "before_kick_off";
};

}  // namespace fs::agent

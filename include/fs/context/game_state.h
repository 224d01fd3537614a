#pragma once
/// @file
/// The game state that context transitions are decided on (paper §3): a small summary the player derives
/// from its world model every cycle.

#include "fs/common/vector2d.h"
#include "fs/rcss/play_mode.h"

namespace fs::context {

/// Who will get the ball first, by intercept time.
enum class BallControl { Ours, Theirs, Contested };

/// `Ours` when our fastest intercept is at least `margin` cycles earlier than theirs, `Theirs` when theirs
/// is, `Contested` otherwise. Negative times mean "cannot reach" (treated as never).
BallControl ball_control_from_intercept(int our_cycles, int their_cycles, int margin = 2);

/// What the context machine sees each cycle.
struct GameState {
  rcss::PlayMode play_mode = rcss::PlayMode::BeforeKickOff;  ///< as sent by the server (side-suffixed)
  rcss::Side our_side = rcss::Side::Left;                    ///< resolves `_ours`/`_theirs` play-mode names
  BallControl ball_control = BallControl::Contested;
  /// Ball position in our team's frame (m): we always attack toward +x, our goal is at (-52.5, 0); a
  /// player on the right side mirrors the global frame first (as librcsc's world model does).
  Vector2D ball;
  int score_diff = 0;  ///< our goals minus theirs
  int time = 0;        ///< game cycle
  /// An opponent with the ball is past our last defender line (toward our goal): the "run away" trigger.
  bool opponent_broke_through = false;
};

}  // namespace fs::context

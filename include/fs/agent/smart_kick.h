#pragma once
/// @file
/// Kicks of up to three touches (the idea of librcsc's KickTable / Body_SmartKick, own design): when one kick
/// cannot give the ball the wanted velocity from where it lies, the first touches move it to a better spot of
/// the kickable area (in front of the body, close: a higher kick rate, and with a velocity already along the
/// wanted direction); spots an opponent could reach next cycle and releases that would hit our own body or land
/// in an opponent's reach are avoided. Also: hold the ball away from the nearest opponent, and turn with it.
/// Kick model: world/kick_model.h (rcssserver player.cpp), noise-free. Frame: any, as long as it is one.

#include <span>

#include "fs/agent/body_command.h"
#include "fs/world/world_model.h"

namespace fs::agent {

/// Our state and the ball's at the time of the kick.
struct KickState {
  Vector2D self_pos;
  Vector2D self_vel;
  double body = 0.0;  ///< deg
  Vector2D ball_pos;
  Vector2D ball_vel;
};

struct SmartKickOptions {
  int max_kicks = 3;              ///< 1..3 touches
  double opp_reach = 1.085 + 0.8; ///< a spot closer than this to an opponent is in his reach next cycle (m):
                                  ///< his kickable area plus one dash
  double opp_tackle_reach = 2.0;  ///< ... or in his tackle area (tackle_dist) in front of him (m)
  double kickable_buffer = 0.15;  ///< intermediate spots stay this far inside the kickable area (m)
  double body_buffer = 0.1;       ///< ... and this far outside the body (player_size + ball_size) (m)
};

/// A planned sequence: `first` is the kick to send now; after it the planner is called again.
struct KickSequence {
  bool found = false;     ///< false: no kick at all is possible (ball not kickable)
  int kicks = 0;          ///< touches until the release (1 = `first` releases the ball)
  double speed = 0.0;     ///< release speed reached (m/cycle)
  Vector2D release_vel;   ///< ball velocity right after the releasing kick
  bool safe = true;       ///< no spot and no release point within an opponent's reach
  BodyCommand first;      ///< the kick now
  Vector2D next_ball_vel; ///< ball velocity right after `first` (for the world model's prediction)
};

/// Fastest release speed from ball (relative position `ball_rel`, velocity `ball_vel`) in direction `dir`
/// (deg), by one kick: far intersection of the reachable-velocity circle with the ray, clipped to
/// ball_speed_max; 0 when the ray misses the circle.
double max_kick_speed(const rcss::ServerParam& sp, const world::PlayerTypeParams& t, Vector2D ball_rel,
                      Vector2D ball_vel, double body, double dir);

/// The kick command that changes the ball's velocity from `ball_vel` to `want` (clipped to what one kick can
/// do, keeping the direction of the wanted change).
BodyCommand kick_for_velocity(const rcss::ServerParam& sp, const world::PlayerTypeParams& t, Vector2D ball_rel,
                              Vector2D ball_vel, double body, Vector2D want);

/// Up to `options.max_kicks` touches releasing the ball in direction `dir` (deg) at `speed`, accepting
/// `min_speed`. `opponents`: their positions now. Fewer kicks win among sequences reaching min_speed; unsafe
/// ones only when no safe one reaches it.
KickSequence plan_smart_kick(const rcss::ServerParam& sp, const world::PlayerTypeParams& t, const KickState& s,
                             double dir, double speed, double min_speed, std::span<const Vector2D> opponents,
                             const SmartKickOptions& options = {});

/// plan_smart_kick on the world model (opponents seen within 5 cycles).
KickSequence smart_kick(const world::WorldModel& wm, Vector2D target, double speed, double min_speed,
                        const SmartKickOptions& options = {});

/// Keep the ball: one kick that leaves it, next cycle, at the spot of the kickable area farthest from the
/// opponents (and still kickable the cycle after); none when the ball is not kickable.
BodyCommand hold_ball(const world::WorldModel& wm);

/// Turn toward `dir` (deg) with the ball: a turn when the ball stays kickable next cycle without a kick,
/// otherwise hold_ball.
BodyCommand turn_with_ball(const world::WorldModel& wm, double dir);

/// Opponent positions now (seen within `max_age` cycles, numbered or not) into `out`; returns how many.
int collect_opponents(const world::WorldModel& wm, std::span<Vector2D> out, int max_age = 5);

}  // namespace fs::agent

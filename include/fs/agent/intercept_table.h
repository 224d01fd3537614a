#pragma once
/// @file
/// One interception table per cycle (librcsc InterceptTable in spirit, own design): the ball's future path
/// (noise-free, rcssserver object.cpp: pos += vel, vel *= ball_decay), the first cycle at which we ourselves can
/// control the ball, simulated with the real dash and turn model (speed-dependent turn, effort, player_decay,
/// omni-directional dash for short distances, stamina-safe power), and a cheap estimate for every known
/// teammate and opponent (full-power run from rest, one turn when needed, a bonus for the position's age).
/// The minima decide who chases (`should_chase`, the helios-base rule) and where to go (`self().point`).
/// Nothing here allocates: the ball path lives in a fixed array.

#include <algorithm>
#include <array>

#include "fs/agent/body_command.h"
#include "fs/world/world_model.h"

namespace fs::agent {

/// The ball's predicted path: pos[i], vel[i] after i steps (i = 0 is now).
struct BallPath {
  static constexpr int kMaxSteps = 60;
  std::array<Vector2D, kMaxSteps> pos{};
  std::array<Vector2D, kMaxSteps> vel{};
  int size = 0;  ///< valid entries (the path stops when the ball leaves the pitch + 5 m)

  /// Fills the path from (p, v); stops after `max_steps` or when the ball is more than 5 m outside the pitch.
  /// A resting ball keeps its full length: a far player still gets a reach step for it.
  void build(Vector2D p, Vector2D v, double decay, int max_steps = kMaxSteps);
  /// Position after `step` steps (the last one beyond the end).
  Vector2D at(int step) const { return pos[static_cast<std::size_t>(std::clamp(step, 0, size - 1))]; }
};

/// Cumulative distance a player of type `t` covers in n full-power dashes from rest (index n), used by the
/// cheap model for others: cycles_for(dist) = first n with dist(n) >= dist.
struct DashDistanceTable {
  static constexpr int kMax = 60;
  std::array<double, kMax> dist{};
  void build(const world::PlayerTypeParams& t, double effort = 1.0);
  int cycles_for(double distance) const;
};

struct InterceptOptionsV2 {
  int max_steps = 50;               ///< ball steps searched
  double control_buffer = 0.15;     ///< kickable area minus this counts as control for ourselves (m)
  double mate_control_buffer = 0.2; ///< teammates: pessimistic for us (librcsc 0.2) (m)
  double turn_tolerance = 12.5;     ///< body within this of the target direction needs no turn (deg)
  double omni_max_dist = 3.0;       ///< closer than this the dash goes in the target direction without a turn (m)
  int mate_max_age = 10;            ///< teammates seen longer ago are ignored (cycles)
  int opp_max_age = 15;             ///< opponents seen longer ago are ignored (cycles)
  int age_bonus_max = 3;            ///< others get min(age, this) cycles credited (they may have moved) (cycles)
  double stamina_reserve = 1.0;     ///< dashes keep stamina above recover_dec_thr * stamina_max + this
};

/// Our own earliest interception with the plan's first command.
struct SelfReach {
  int step = 1000;        ///< cycles until the ball is kickable (1000 = not within the searched path)
  int turns = 0;
  int dashes = 0;
  bool omni = false;      ///< dashes in the target direction instead of turning
  Vector2D point;         ///< ball position at `step` (own frame)
  BodyCommand first;      ///< the command to send now to follow the plan (none: wait for the ball)
};

/// The earliest interception by a team (teammates without ourselves, or opponents).
struct PlayerReach {
  int step = 1000;
  int unum = 0;           ///< 0 = an unnumbered player or nobody
  Vector2D point;
};

class InterceptTable {
 public:
  explicit InterceptTable(InterceptOptionsV2 options = {}) : options_(options) {}

  /// Recomputes everything from the world model (call once per cycle). With an opponent that can kick the
  /// ball now, the path assumes the ball stops (librcsc does the same for self).
  void update(const world::WorldModel& wm);

  const BallPath& ball_path() const { return path_; }
  const SelfReach& self() const { return self_; }
  const PlayerReach& mate() const { return mate_; }
  const PlayerReach& opp() const { return opp_; }
  int self_step() const { return self_.step; }
  int mate_step() const { return mate_.step; }
  int opp_step() const { return opp_.step; }

  /// Our earliest reach on a given path with the real dash model (public for tests and for the planners).
  static SelfReach simulate_self(const world::WorldModel& wm, const BallPath& path, const InterceptOptionsV2& opt);
  /// Cheap reach estimate of another player for the ball at `target` in `step` cycles: true when it gets
  /// there in time (turn + full-power dashes from rest - age bonus <= step).
  static int player_cycles_to(const world::PlayerObject& p, Vector2D target, double control,
                              const DashDistanceTable& dashes, const InterceptOptionsV2& opt);

 private:
  InterceptOptionsV2 options_;
  BallPath path_;
  DashDistanceTable dashes_;
  bool dashes_built_ = false;
  SelfReach self_;
  PlayerReach mate_;
  PlayerReach opp_;
};

/// The helios-base chase rule (bhv_basic_move.cpp): chase when self <= 3, or when self <= fastest mate and
/// self < fastest opponent + 3. `opponent_clause` false drops the last condition: the fastest teammate always
/// goes (helios-base can leave a ball the opponent wins anyway because its block/mark behaviours engage the
/// holder; a team without them has to press with the chaser).
bool should_chase(const InterceptTable& t, bool opponent_clause = true);

}  // namespace fs::agent

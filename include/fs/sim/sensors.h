#pragma once
/// @file
/// fs::sim::Sensors: what rcssserver 19 would send to one player or coach, as the typed rcss messages (so the
/// wire format has one definition, in fs_rcss). Visual model of src/visualsenderplayer.cpp (v7+ names, v8 point
/// direction, v13 `t`/`k` flags): log-quantised distances, rounded directions, dist/dir change, unum/team and
/// change-info dropping with distance, upper-case close objects within visible_distance, at most one line
/// (two outside the pitch). sense_body of src/bodysender.cpp (v19), fullstate v8+ (global, not mirrored),
/// see_global for the online coach, hear for referee/player messages.
///
/// Right-side players need no mirroring here: see and sense_body are relative to the observer; flag names are
/// absolute (as rcssserver sends them); fullstate is global; only `move` is mirrored (in the engine).
///
/// A separate RNG (seeded by the constructor) draws the sensor randomness, so generating or skipping vision does
/// not change the physics of a seeded match.

#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "fs/rcss/fullstate.h"
#include "fs/rcss/hear.h"
#include "fs/rcss/see.h"
#include "fs/rcss/sense_body.h"
#include "fs/sim/engine.h"

namespace fs::sim {

class Sensors {
 public:
  explicit Sensors(std::uint64_t seed = 1);

  /// rcssserver's distance quantisation: rint(exp(rint(ln(d + 1e-10) / step) * step) / 0.1) * 0.1.
  static double quantize_dist(double dist, double step);

  /// synch_see timing (v18+): true when this player's see is due in the current cycle (narrow every cycle,
  /// normal every 2nd, wide every 3rd). Call once per player per cycle; counts per player.
  bool see_due(const PlayerState& p);
  /// Non-synch timing: interval between sees in ms (narrow 75, normal 150, wide 300; halved for low quality).
  static int see_interval_ms(const PlayerState& p, const rcss::ServerParam& sp);

  /// The `(see T ...)` for that player (objects cleared and refilled; capacity is reused).
  void see(const Engine& e, Side side, int unum, rcss::See& out);
  /// The v19 `(sense_body T ...)`.
  rcss::SenseBody sense_body(const Engine& e, Side side, int unum) const;
  /// The v8+ `(fullstate T ...)` for that player's team (score as own/their).
  rcss::FullState fullstate(const Engine& e, Side side, int unum) const;
  /// `(see_global T ...)` for an online coach with eye on.
  rcss::SeeGlobal see_global(const Engine& e) const;
  /// `(hear T referee MSG)`.
  static rcss::Hear referee_hear(const RefereeMessage& m);
  /// `(hear T self "MSG")` / `(hear T DIR our UNUM "MSG")` / `(hear T DIR opp "MSG")`.
  static rcss::Hear player_hear(const HeardMessage& m);
  /// What an online coach hears of a player's say: `(hear T (p "TEAM" N [goalie]) "MSG")` (same cycle).
  /// `m` from Engine::says_for_delivery() (previous cycle) or as recorded when said.
  static rcss::Hear coach_hear(const Engine& e, const SayMessage& m);

 private:
  bool decide(double prob);
  double drand01();

  std::mt19937_64 rng_;
  std::array<int, 2 * kMaxPlayers> see_count_{};
};

}  // namespace fs::sim

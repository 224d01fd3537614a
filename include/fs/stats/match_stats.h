#pragma once
/// @file
/// What happened in a match, read from its game log alone (`.rcg`, rcssserver's or fs_server's), so the same
/// figures come out of any rcssserver-compatible server: the score, ball touches, passes, shots, possession and
/// the referee's offence calls, per side.
///
/// A touch is an effective kick (rcssserver counts a kick only when the ball was kickable), a goalie catch, or a
/// tackle after which the ball moved other than by decay, read from the `(c ...)` counters of consecutive shows.
/// A pass is a kick whose next touch, before the play mode changes, is by another player: completed when that
/// player is a teammate. A shot is a kick after which the ball, rolling on with ball_decay, would cross the
/// opponents' goal line within `shot_margin` of the goal mouth (on target: between the posts).
///
/// Goal origins: for each goal, where the scoring side's last possession began: its first touch after the
/// other side's last touch. A possession that began with a set-play kick (kick-off, kick-in, free kick, corner,
/// goal kick, ...) counts as a set play; otherwise by the ball's x at that touch, in thirds of the pitch length
/// seen from the scorer (own third, middle, attacking third = the conceding side's own third). A goal with no
/// touch of the scorer in it (an own goal) counts in none.

#include <string>

#include "fs/common/result.h"
#include "fs/rcss/rcg_reader.h"

namespace fs::stats {

struct SideStats {
  std::string team;
  int players = 0;          ///< most players of this side on the field in one show
  int goals = 0;
  int kicks = 0;            ///< effective kicks
  int passes = 0;           ///< kicks whose next touch (same play mode) is by another player
  int passes_completed = 0; ///< ... by a teammate
  int shots = 0;
  int shots_on_target = 0;
  int catches = 0;          ///< goalie catches
  int tackles = 0;          ///< tackles that moved the ball
  double possession = 0.0;  ///< share of play_on cycles in which this side's player is nearest the ball
  int fouls = 0;            ///< foul_charge / foul_push called against this side
  int back_passes = 0;      ///< back_pass_X called against this side
  int free_kick_faults = 0; ///< free_kick_fault_X
  int catch_faults = 0;     ///< catch_fault_X
  int offsides = 0;         ///< offside_X
  /// This side's goals by where its possession began (see the file comment).
  int goals_after_set_play = 0;
  int goals_won_own_third = 0;
  int goals_won_middle_third = 0;
  int goals_won_attacking_third = 0;
};

struct MatchStats {
  SideStats left, right;
  int cycles = 0;           ///< last show time
  int play_on_cycles = 0;
  /// `TEAM_L G - G TEAM_R`, the result line of fs_server and tools/match.sh.
  std::string result_line() const;
  /// One JSON object (`{"left": {...}, "right": {...}, "cycles": N, "play_on_cycles": N}`).
  std::string to_json() const;
};

struct StatsOptions {
  double shot_margin = 1.5;  ///< metres beyond each post still counted as a shot (not on target)
  double goal_half_width = 7.01;
  double ball_decay = 0.94;
};

MatchStats compute_stats(const rcss::RcgLog& log, const StatsOptions& options = {});
/// Reads `path` (.rcg or .rcg.gz) and computes its stats; errors name the path.
Result<MatchStats> stats_from_file(const std::string& path, const StatsOptions& options = {});

}  // namespace fs::stats

#pragma once
/// @file
/// Closed-loop matches on the in-process engine with 22 fs_agent players that each perceive only through their
/// own see/sense_body/referee messages (seeing_player.h), measuring how often the teammates' independently
/// computed plans agree (paper §5: dynamic position assignment without communication) and what the match trace
/// shows (contexts, marks). Both teams are configured like fs_player (formation kind, formations directory with
/// contexts.json and mark_weights.json).

#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "fs/agent/team_assignment.h"
#include "fs/assign/mark_weights.h"
#include "fs/common/result.h"

namespace fs::scenario {

struct SeeingTeamConfig {
  std::string formation = "static";    ///< fs_player --formation
  std::string formations_dir;          ///< fs_player --formations (contexts.json, mark_weights.json inside)
  std::string contexts_file;           ///< fs_player --contexts; empty = DIR/contexts.json when present
  std::optional<assign::MarkWeights> mark_weights;  ///< overrides DIR/mark_weights.json
  agent::TeamAssignmentOptions team;   ///< fs_player --assignment, --role-memory, --keep-bonus
};

struct SeeingMatchOptions {
  std::uint64_t seed = 1;
  int half_time_s = 60;                ///< per half (2 halves), simulator seconds
  SeeingTeamConfig left, right;
  /// The right team is fs_scenario's ScriptedAttack (10 field players always attacking the left goal, from the
  /// engine's truth; idle outside play on) instead of seeing players: puts the left team under pressure, so its
  /// defense and mark contexts are exercised.
  bool right_scripted_attack = false;
};

/// Agreement counters of one context (cycles in play on with every field player localised).
struct AgreementCounts {
  long cycles = 0;
  long roles_identical = 0;   ///< all players' whole role plans identical
  long roles_distinct = 0;    ///< the roles the players actually take are pairwise distinct (players at the
                              ///< ball, intercepting or kicking, and those their own plan excludes take none)
  long mark_cycles = 0;       ///< cycles in which some player marks
  long marks_identical = 0;   ///< ... all players' whole marking plans identical
  long marks_distinct = 0;    ///< ... no two players mark the same opponent
  AgreementCounts& operator+=(const AgreementCounts& o);
};

struct SeeingMatchResult {
  int goals_l = 0, goals_r = 0;
  bool time_over = false;
  long cycles = 0;
  std::map<std::string, AgreementCounts> agreement_l;  ///< by the context most left field players are in
  std::map<std::string, long> context_cycles_l;        ///< player-cycles per context (left team)
  long mark_rows_l = 0;                                ///< player-cycles with a mark in the left team's traces
};

/// Plays one match (2 halves) to time_over. Errors: a formations directory or contexts file that cannot be
/// loaded (named), engine set-up errors.
Result<SeeingMatchResult> play_seeing_match(const SeeingMatchOptions& options);

}  // namespace fs::scenario

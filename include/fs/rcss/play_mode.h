#pragma once
/// @file
/// rcssserver 19's play modes (src/types.h) and their names as sent on the wire.

#include <array>
#include <optional>
#include <string_view>

namespace fs::rcss {

enum class PlayMode {
  Null, BeforeKickOff, TimeOver, PlayOn, KickOff_Left, KickOff_Right, KickIn_Left, KickIn_Right,
  FreeKick_Left, FreeKick_Right, CornerKick_Left, CornerKick_Right, GoalKick_Left, GoalKick_Right,
  AfterGoal_Left, AfterGoal_Right, Drop_Ball, OffSide_Left, OffSide_Right, PK_Left, PK_Right,
  FirstHalfOver, Pause, Human, Foul_Charge_Left, Foul_Charge_Right, Foul_Push_Left, Foul_Push_Right,
  Foul_MultipleAttacker_Left, Foul_MultipleAttacker_Right, Foul_BallOut_Left, Foul_BallOut_Right,
  Back_Pass_Left, Back_Pass_Right, Free_Kick_Fault_Left, Free_Kick_Fault_Right, CatchFault_Left,
  CatchFault_Right, IndFreeKick_Left, IndFreeKick_Right, PenaltySetup_Left, PenaltySetup_Right,
  PenaltyReady_Left, PenaltyReady_Right, PenaltyTaken_Left, PenaltyTaken_Right, PenaltyMiss_Left,
  PenaltyMiss_Right, PenaltyScore_Left, PenaltyScore_Right, Illegal_Defense_Left, Illegal_Defense_Right,
  MAX
};

/// Wire names in enum order (rcssserver's PLAYMODE_STRINGS); Null is "".
inline constexpr std::array<std::string_view, static_cast<int>(PlayMode::MAX)> kPlayModeNames = {
    "", "before_kick_off", "time_over", "play_on", "kick_off_l", "kick_off_r", "kick_in_l", "kick_in_r",
    "free_kick_l", "free_kick_r", "corner_kick_l", "corner_kick_r", "goal_kick_l", "goal_kick_r",
    "goal_l", "goal_r", "drop_ball", "offside_l", "offside_r", "penalty_kick_l", "penalty_kick_r",
    "first_half_over", "pause", "human_judge", "foul_charge_l", "foul_charge_r", "foul_push_l",
    "foul_push_r", "foul_multiple_attack_l", "foul_multiple_attack_r", "foul_ballout_l", "foul_ballout_r",
    "back_pass_l", "back_pass_r", "free_kick_fault_l", "free_kick_fault_r", "catch_fault_l",
    "catch_fault_r", "indirect_free_kick_l", "indirect_free_kick_r", "penalty_setup_l", "penalty_setup_r",
    "penalty_ready_l", "penalty_ready_r", "penalty_taken_l", "penalty_taken_r", "penalty_miss_l",
    "penalty_miss_r", "penalty_score_l", "penalty_score_r", "illegal_defense_l", "illegal_defense_r"};

inline constexpr std::string_view to_string(PlayMode m) { return kPlayModeNames[static_cast<int>(m)]; }

/// The play mode named `name`, or nullopt for an unknown name (and for "").
inline std::optional<PlayMode> play_mode_from_string(std::string_view name) {
  for (int i = 1; i < static_cast<int>(PlayMode::MAX); ++i)
    if (kPlayModeNames[i] == name) return static_cast<PlayMode>(i);
  return std::nullopt;
}

/// Which team a side-suffixed mode refers to.
enum class Side { Neutral = 0, Left = 1, Right = -1 };

}  // namespace fs::rcss

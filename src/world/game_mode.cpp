#include "fs/world/game_mode.h"

namespace fs::world {

using rcss::PlayMode;

GameMode GameMode::from(PlayMode pm) {
  GameMode g;
  g.play_mode = pm;
  const int i = static_cast<int>(pm);
  // Side-specific modes come in (Left, Right) pairs from KickOff_Left on, except the neutral ones in between.
  auto pair = [&](PlayMode left, GameType t) {
    const int l = static_cast<int>(left);
    if (i == l || i == l + 1) {
      g.type = t;
      g.side = (i == l) ? SideId::Left : SideId::Right;
      return true;
    }
    return false;
  };
  switch (pm) {
    case PlayMode::Null: g.type = GameType::Other; return g;
    case PlayMode::BeforeKickOff: g.type = GameType::BeforeKickOff; return g;
    case PlayMode::TimeOver: g.type = GameType::TimeOver; return g;
    case PlayMode::PlayOn: g.type = GameType::PlayOn; return g;
    case PlayMode::Drop_Ball: g.type = GameType::DropBall; return g;
    case PlayMode::FirstHalfOver: g.type = GameType::FirstHalfOver; return g;
    case PlayMode::Pause: g.type = GameType::Pause; return g;
    case PlayMode::Human: g.type = GameType::Human; return g;
    default: break;
  }
  if (pair(PlayMode::KickOff_Left, GameType::KickOff) || pair(PlayMode::KickIn_Left, GameType::KickIn) ||
      pair(PlayMode::FreeKick_Left, GameType::FreeKick) || pair(PlayMode::CornerKick_Left, GameType::CornerKick) ||
      pair(PlayMode::GoalKick_Left, GameType::GoalKick) || pair(PlayMode::AfterGoal_Left, GameType::AfterGoal) ||
      pair(PlayMode::OffSide_Left, GameType::Offside) || pair(PlayMode::PK_Left, GameType::PenaltyKick) ||
      pair(PlayMode::Foul_Charge_Left, GameType::FoulCharge) || pair(PlayMode::Foul_Push_Left, GameType::FoulPush) ||
      pair(PlayMode::Foul_MultipleAttacker_Left, GameType::FoulMultipleAttacker) ||
      pair(PlayMode::Foul_BallOut_Left, GameType::FoulBallOut) || pair(PlayMode::Back_Pass_Left, GameType::BackPass) ||
      pair(PlayMode::Free_Kick_Fault_Left, GameType::FreeKickFault) ||
      pair(PlayMode::CatchFault_Left, GameType::CatchFault) ||
      pair(PlayMode::IndFreeKick_Left, GameType::IndirectFreeKick) ||
      pair(PlayMode::PenaltySetup_Left, GameType::PenaltySetup) ||
      pair(PlayMode::PenaltyReady_Left, GameType::PenaltyReady) ||
      pair(PlayMode::PenaltyTaken_Left, GameType::PenaltyTaken) ||
      pair(PlayMode::PenaltyMiss_Left, GameType::PenaltyMiss) ||
      pair(PlayMode::PenaltyScore_Left, GameType::PenaltyScore) ||
      pair(PlayMode::Illegal_Defense_Left, GameType::IllegalDefense))
    return g;
  g.type = GameType::Other;
  return g;
}

std::optional<SideId> GameMode::restart_side() const {
  if (!side) return std::nullopt;
  const SideId other = *side == SideId::Left ? SideId::Right : SideId::Left;
  switch (type) {
    case GameType::KickOff: case GameType::KickIn: case GameType::FreeKick: case GameType::CornerKick:
    case GameType::GoalKick: case GameType::IndirectFreeKick: case GameType::PenaltyKick:
      return side;
    // Offender modes: the other team gets the free kick (rcssserver referee.cpp).
    case GameType::Offside: case GameType::FoulCharge: case GameType::FoulPush:
    case GameType::FoulMultipleAttacker: case GameType::FoulBallOut: case GameType::BackPass:
    case GameType::FreeKickFault: case GameType::CatchFault: case GameType::IllegalDefense:
      return other;
    // After a goal the team that conceded kicks off.
    case GameType::AfterGoal:
      return other;
    default:
      return std::nullopt;
  }
}

}  // namespace fs::world

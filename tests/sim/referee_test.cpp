// Referee rules (rcssserver src/referee.cpp) on small scenarios.
#include <gtest/gtest.h>

#include <algorithm>

#include "fs/sim/engine.h"
#include "quiet_params.h"

namespace fs::sim {
namespace {

using testing::quiet_params;

struct Match2 {
  explicit Match2(rcss::ServerParam sp = quiet_params()) : e(sp) {
    EXPECT_TRUE(e.add_player(Side::Left).ok());
    EXPECT_TRUE(e.add_player(Side::Right).ok());
    e.set_referee_listener([this](const RefereeMessage& m) { said.push_back(m.text); });
  }
  bool heard(const std::string& s) const { return std::find(said.begin(), said.end(), s) != said.end(); }
  /// Puts the game into play_on with both players far from everything.
  void play_on() {
    e.kick_off();
    e.change_play_mode(PlayMode::PlayOn);
    ASSERT_TRUE(e.place_player(Side::Left, 1, {-30, 30}, 0.0).ok());
    ASSERT_TRUE(e.place_player(Side::Right, 1, {30, 30}, 180.0).ok());
  }
  Engine e;
  std::vector<std::string> said;
};

TEST(SimReferee, KickOffPlacesBallAndClearsTheCircle) {
  Match2 m;
  ASSERT_EQ(m.e.queue(Side::Right, 1, cmd::Move{-1, 0}), CommandResult::Executed);  // right player at (1,0)
  m.e.kick_off();
  EXPECT_EQ(m.e.play_mode(), PlayMode::KickOff_Left);
  EXPECT_TRUE(m.heard("kick_off_l"));
  EXPECT_GE(m.e.find_player(Side::Right, 1)->pos.length(), 9.15);
}

TEST(SimReferee, TimeDoesNotAdvanceBeforeKickOff) {
  Match2 m;
  for (int i = 0; i < 5; ++i) m.e.step();
  EXPECT_EQ(m.e.time(), 0);
  EXPECT_EQ(m.e.stoppage_time(), 5);
  m.e.kick_off();
  m.e.step();
  EXPECT_EQ(m.e.time(), 1);
}

TEST(SimReferee, PlayersArePushedBackIntoTheirHalfBeforeKickOff) {
  Match2 m;
  ASSERT_EQ(m.e.queue(Side::Left, 1, cmd::Move{10, 3}), CommandResult::Executed);  // into the opponent half
  m.e.step();
  EXPECT_LT(m.e.find_player(Side::Left, 1)->pos.x, 0.0);
}

TEST(SimReferee, SetPlayTurnsIntoPlayOnWhenTheBallMoves) {
  Match2 m;
  ASSERT_EQ(m.e.queue(Side::Left, 1, cmd::Move{-0.5, 0}), CommandResult::Executed);
  m.e.kick_off();
  m.e.step();
  ASSERT_EQ(m.e.queue(Side::Left, 1, cmd::Kick{50, 0}), CommandResult::Executed);
  EXPECT_EQ(m.e.play_mode(), PlayMode::PlayOn);  // FreeKickRef::kickTaken
  EXPECT_TRUE(m.heard("play_on"));
}

TEST(SimReferee, KickInForTheOtherTeamWhereTheBallLeft) {
  Match2 m;
  m.play_on();
  ASSERT_TRUE(m.e.place_player(Side::Left, 1, {10, 33}, 90.0).ok());
  m.e.place_ball({10, 33.4});
  ASSERT_EQ(m.e.queue(Side::Left, 1, cmd::Kick{30, 0}), CommandResult::Executed);
  m.e.step();
  m.e.step();
  EXPECT_EQ(m.e.play_mode(), PlayMode::KickIn_Right);
  EXPECT_NEAR(m.e.ball().pos.y, 34.0, 1e-9);
  EXPECT_GT(m.e.ball().pos.x, 9.9);
  EXPECT_LT(m.e.ball().pos.x, 10.3);
}

TEST(SimReferee, CornerKickWhenTheDefenderTouchedLast) {
  Match2 m;
  m.play_on();
  ASSERT_TRUE(m.e.place_player(Side::Right, 1, {51.5, 20}, 0.0).ok());
  m.e.place_ball({52.0, 20});
  ASSERT_EQ(m.e.queue(Side::Right, 1, cmd::Kick{50, 0}), CommandResult::Executed);
  m.e.step();
  EXPECT_EQ(m.e.play_mode(), PlayMode::CornerKick_Left);
  EXPECT_NEAR(m.e.ball().pos.x, 51.5, 1e-9);
  EXPECT_NEAR(m.e.ball().pos.y, 33.0, 1e-9);
}

TEST(SimReferee, GoalKickWhenTheAttackerTouchedLast) {
  Match2 m;
  m.play_on();
  ASSERT_TRUE(m.e.place_player(Side::Left, 1, {51.5, -20}, 0.0).ok());
  m.e.place_ball({52.0, -20});
  ASSERT_EQ(m.e.queue(Side::Left, 1, cmd::Kick{50, 0}), CommandResult::Executed);
  m.e.step();
  EXPECT_EQ(m.e.play_mode(), PlayMode::GoalKick_Right);
  EXPECT_NEAR(m.e.ball().pos.x, 47.0, 1e-9);
  EXPECT_NEAR(m.e.ball().pos.y, -9.16, 1e-9);
  // the goal kick becomes play_on once the ball leaves the penalty area
  ASSERT_TRUE(m.e.place_player(Side::Right, 1, {47.5, -9.16}, 180.0).ok());
  ASSERT_EQ(m.e.queue(Side::Right, 1, cmd::Kick{100, 0}), CommandResult::Executed);
  EXPECT_EQ(m.e.play_mode(), PlayMode::GoalKick_Right);
  for (int i = 0; i < 8 && m.e.play_mode() == PlayMode::GoalKick_Right; ++i) m.e.step();
  EXPECT_EQ(m.e.play_mode(), PlayMode::PlayOn);
}

TEST(SimReferee, GoalScoresAndKickOffGoesToTheConcedingTeamAfter50Cycles) {
  Match2 m;
  m.play_on();
  ASSERT_TRUE(m.e.place_player(Side::Left, 1, {50, 0}, 0.0).ok());
  m.e.place_ball({50.4, 0});
  ASSERT_EQ(m.e.queue(Side::Left, 1, cmd::Kick{100, 0}), CommandResult::Executed);
  m.e.step();
  EXPECT_EQ(m.e.play_mode(), PlayMode::AfterGoal_Left);
  EXPECT_EQ(m.e.score(Side::Left), 1);
  EXPECT_TRUE(m.heard("goal_l_1"));
  const int t = m.e.time();
  for (int i = 0; i < 50; ++i) m.e.step();
  EXPECT_EQ(m.e.play_mode(), PlayMode::AfterGoal_Left);
  EXPECT_EQ(m.e.time(), t);  // stoppage: time stands still
  m.e.step();
  EXPECT_EQ(m.e.play_mode(), PlayMode::KickOff_Right);
  EXPECT_EQ(m.e.time(), t + 1);
  EXPECT_EQ(m.e.ball().pos, (Vector2D{0, 0}));
  EXPECT_LT(m.e.find_player(Side::Left, 1)->pos.x, 0.0);  // back in its half
}

TEST(SimReferee, BallPastThePostIsNoGoal) {
  Match2 m;
  m.play_on();
  ASSERT_TRUE(m.e.place_player(Side::Left, 1, {50, 8}, 0.0).ok());
  m.e.place_ball({50.4, 8});
  m.e.queue(Side::Left, 1, cmd::Kick{100, 0});
  for (int i = 0; i < 3; ++i) m.e.step();
  EXPECT_EQ(m.e.score(Side::Left), 0);
  EXPECT_EQ(m.e.play_mode(), PlayMode::GoalKick_Right);
}

TEST(SimReferee, OffsideWhenTheCandidateTouchesTheBall) {
  rcss::ServerParam sp = quiet_params();
  Engine e(sp);
  ASSERT_TRUE(e.add_player(Side::Left).ok());   // passer
  ASSERT_TRUE(e.add_player(Side::Left).ok());   // striker beyond the defenders
  ASSERT_TRUE(e.add_player(Side::Right).ok());  // goalie-ish last defender
  ASSERT_TRUE(e.add_player(Side::Right).ok());  // second-last defender
  e.kick_off();
  e.change_play_mode(PlayMode::PlayOn);
  ASSERT_TRUE(e.place_player(Side::Left, 1, {10, 0}, 0.0).ok());
  ASSERT_TRUE(e.place_player(Side::Left, 2, {35, 0.0}, 180.0).ok());
  ASSERT_TRUE(e.place_player(Side::Right, 1, {50, 10}, 180.0).ok());
  ASSERT_TRUE(e.place_player(Side::Right, 2, {30, 10}, 180.0).ok());
  e.place_ball({10.4, 0});
  ASSERT_EQ(e.queue(Side::Left, 1, cmd::Kick{100, 0}), CommandResult::Executed);
  for (int i = 0; i < 20 && e.play_mode() == PlayMode::PlayOn; ++i) e.step();
  EXPECT_EQ(e.play_mode(), PlayMode::OffSide_Left);
  EXPECT_NEAR(e.ball().pos.x, 30.0, 1e-9);  // free kick at the offside line
  for (int i = 0; i < 31; ++i) e.step();
  EXPECT_EQ(e.play_mode(), PlayMode::FreeKick_Right);
}

TEST(SimReferee, NoOffsideBehindTheBall) {
  rcss::ServerParam sp = quiet_params();
  Engine e(sp);
  ASSERT_TRUE(e.add_player(Side::Left).ok());
  ASSERT_TRUE(e.add_player(Side::Left).ok());
  ASSERT_TRUE(e.add_player(Side::Right).ok());
  e.kick_off();
  e.change_play_mode(PlayMode::PlayOn);
  ASSERT_TRUE(e.place_player(Side::Left, 1, {40, 0}, 180.0).ok());
  ASSERT_TRUE(e.place_player(Side::Left, 2, {35, 0.0}, 0.0).ok());  // behind the ball: onside
  ASSERT_TRUE(e.place_player(Side::Right, 1, {50, 10}, 180.0).ok());
  e.place_ball({39.6, 0});
  ASSERT_EQ(e.queue(Side::Left, 1, cmd::Kick{60, 0}), CommandResult::Executed);
  for (int i = 0; i < 15; ++i) e.step();
  EXPECT_EQ(e.play_mode(), PlayMode::PlayOn);
}

TEST(SimReferee, StuckBallIsDroppedAfterDropBallTime) {
  Match2 m;
  m.play_on();
  m.e.place_ball({5, 5});
  m.e.step();  // BallStuckRef starts counting from the ball's new spot
  for (int i = 0; i < 99; ++i) m.e.step();
  EXPECT_FALSE(m.heard("drop_ball"));
  m.e.step();
  EXPECT_TRUE(m.heard("drop_ball"));
  EXPECT_EQ(m.e.play_mode(), PlayMode::PlayOn);
}

TEST(SimReferee, SetPlayNotTakenIsDropped) {
  Match2 m;
  m.e.kick_off();
  for (int i = 0; i < 100; ++i) m.e.step();
  EXPECT_TRUE(m.heard("drop_ball"));
  EXPECT_EQ(m.e.play_mode(), PlayMode::PlayOn);
}

TEST(SimReferee, FreeKickFaultWhenTheKickerDribblesOn) {
  Match2 m;
  ASSERT_EQ(m.e.queue(Side::Left, 1, cmd::Move{-0.4, 0}), CommandResult::Executed);
  m.e.kick_off();
  m.e.step();
  ASSERT_EQ(m.e.queue(Side::Left, 1, cmd::Kick{10, 0}), CommandResult::Executed);
  m.e.step();
  ASSERT_EQ(m.e.queue(Side::Left, 1, cmd::Dash{100, 0}), CommandResult::Executed);
  m.e.step();
  // the dash runs the kicker into the ball (a touch after dashing) or it kicks again: both are faults
  if (m.e.play_mode() == PlayMode::PlayOn) m.e.queue(Side::Left, 1, cmd::Kick{10, 0});
  EXPECT_EQ(m.e.play_mode(), PlayMode::Free_Kick_Fault_Left);
  for (int i = 0; i < 31; ++i) m.e.step();
  EXPECT_EQ(m.e.play_mode(), PlayMode::FreeKick_Right);
}

TEST(SimReferee, GoalieCatchGivesFreeKickAndAllowsTwoMoves) {
  rcss::ServerParam sp = quiet_params();
  Engine e(sp);
  ASSERT_TRUE(e.add_player(Side::Left, true).ok());
  ASSERT_TRUE(e.add_player(Side::Right).ok());
  e.kick_off();
  e.change_play_mode(PlayMode::PlayOn);
  ASSERT_TRUE(e.place_player(Side::Left, 1, {-45, 0}, 0.0).ok());
  ASSERT_TRUE(e.place_player(Side::Right, 1, {-30, 20}, 0.0).ok());
  e.place_ball({-44.2, 0});
  ASSERT_EQ(e.queue(Side::Left, 1, cmd::Catch{0}), CommandResult::Executed);
  EXPECT_EQ(e.play_mode(), PlayMode::FreeKick_Left);
  ASSERT_NE(e.ball_catcher(), nullptr);
  e.step();
  EXPECT_EQ(e.queue(Side::Left, 1, cmd::Move{-40, 5}), CommandResult::Executed);
  e.step();
  EXPECT_EQ(e.queue(Side::Left, 1, cmd::Move{-41, 5}), CommandResult::Executed);
  e.step();
  EXPECT_EQ(e.queue(Side::Left, 1, cmd::Move{-42, 5}), CommandResult::NotAllowed);
  EXPECT_NEAR(e.ball().pos.dist(e.find_player(Side::Left, 1)->pos), 0.385, 1e-9);
}

TEST(SimReferee, CatchOutsideThePenaltyAreaIsAFault) {
  rcss::ServerParam sp = quiet_params();
  Engine e(sp);
  ASSERT_TRUE(e.add_player(Side::Left, true).ok());
  ASSERT_TRUE(e.add_player(Side::Right).ok());
  e.kick_off();
  e.change_play_mode(PlayMode::PlayOn);
  ASSERT_TRUE(e.place_player(Side::Left, 1, {-20, 0}, 0.0).ok());
  e.place_ball({-19.2, 0});
  e.queue(Side::Left, 1, cmd::Catch{0});
  EXPECT_EQ(e.play_mode(), PlayMode::CatchFault_Left);
}

TEST(SimReferee, HalfTimeAndTimeOverAtTheRightCycles) {
  rcss::ServerParam sp = quiet_params();
  sp.half_time = 5;  // 50 cycles
  sp.nr_normal_halfs = 2;
  sp.nr_extra_halfs = 0;
  EngineOptions opt;
  opt.auto_kick_off_wait = 0;  // kick off by itself, like rcssserver's auto_mode
  Engine e(sp, opt);
  ASSERT_TRUE(e.add_player(Side::Left).ok());
  ASSERT_TRUE(e.add_player(Side::Right).ok());
  std::vector<RefereeMessage> msgs;
  std::vector<std::pair<int, std::string>> log;
  e.set_referee_listener([&](const RefereeMessage& m) { log.emplace_back(m.time, m.text); });
  for (int i = 0; i < 200 && e.play_mode() != PlayMode::TimeOver; ++i) e.step();
  EXPECT_EQ(e.play_mode(), PlayMode::TimeOver);
  EXPECT_EQ(e.time(), 100);
  auto at = [&](const std::string& s) {
    for (auto& [t, m] : log) if (m == s) return t;
    return -1;
  };
  EXPECT_EQ(at("half_time"), 50);
  EXPECT_EQ(at("kick_off_r"), 50);  // second half kicked off by the right team
  EXPECT_EQ(at("time_up"), 100);
}

}  // namespace
}  // namespace fs::sim

namespace fs::sim {
namespace {

/// Left 1 tackles the ball held by a dashing right 1 from behind; returns false if the tackle itself failed.
bool foul_scene(Engine& e, bool intentional) {
  e.kick_off();
  e.change_play_mode(PlayMode::PlayOn);
  EXPECT_TRUE(e.place_player(Side::Left, 1, {0, 0}, 0.0).ok());
  EXPECT_TRUE(e.place_player(Side::Right, 1, {0.9, 0.3}, 0.0).ok());
  e.place_ball({1.2, 0});
  EXPECT_EQ(e.queue(Side::Right, 1, cmd::Dash{10, 0}), CommandResult::Executed);
  return e.queue(Side::Left, 1, cmd::Tackle{0, intentional}) == CommandResult::Executed;
}

TEST(SimReferee, TackleChargingADribblerIsAFoulAndGivesAFreeKick) {
  rcss::ServerParam sp = quiet_params();
  sp.foul_detect_probability = 1.0;
  for (std::uint64_t seed = 1; seed < 20; ++seed) {
    EngineOptions o;
    o.seed = seed;
    Engine e(sp, o);
    ASSERT_TRUE(e.add_player(Side::Left).ok());
    ASSERT_TRUE(e.add_player(Side::Right).ok());
    if (!foul_scene(e, false)) continue;
    EXPECT_EQ(e.play_mode(), PlayMode::Foul_Charge_Left);
    EXPECT_EQ(e.find_player(Side::Left, 1)->fouls, 1);
    for (int i = 0; i < 31; ++i) e.step();
    EXPECT_EQ(e.play_mode(), PlayMode::FreeKick_Right);
    return;
  }
  FAIL() << "no successful tackle in 19 seeds";
}

TEST(SimReferee, IntentionalFoulsFreezeTheVictimAndEarnCards) {
  rcss::ServerParam sp = quiet_params();
  sp.foul_detect_probability = 1.0;
  int done = 0;
  for (std::uint64_t seed = 1; seed < 40 && done < 1; ++seed) {
    EngineOptions o;
    o.seed = seed;
    Engine e(sp, o);
    std::vector<std::string> said;
    e.set_referee_listener([&](const RefereeMessage& m) { said.push_back(m.text); });
    ASSERT_TRUE(e.add_player(Side::Left).ok());
    ASSERT_TRUE(e.add_player(Side::Right).ok());
    if (!foul_scene(e, true)) continue;
    EXPECT_EQ(e.find_player(Side::Right, 1)->foul_cycles, 5);
    EXPECT_EQ(e.find_player(Side::Left, 1)->card, 1);
    EXPECT_NE(std::find(said.begin(), said.end(), "yellow_card_l_1"), said.end());
    for (int i = 0; i < 31; ++i) e.step();
    if (!foul_scene(e, true)) continue;
    EXPECT_NE(std::find(said.begin(), said.end(), "red_card_l_1"), said.end());
    EXPECT_EQ(e.find_player(Side::Left, 1), nullptr);  // sent off
    ++done;
  }
  EXPECT_EQ(done, 1);
}

}  // namespace
}  // namespace fs::sim

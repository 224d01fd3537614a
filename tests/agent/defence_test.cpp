#include <gtest/gtest.h>

#include <cmath>

#include "fs/agent/decision.h"
#include "fs/agent/defence.h"
#include "fs/agent/stamina_policy.h"
#include "fs/agent/tackle.h"
#include "../support/fullstate_world.h"

namespace fs::agent {
namespace {

world::FullstatePlayer dplayer(world::SideId side, int unum, Vector2D pos, double body = 0.0) {
  return testing::fullstate_player(side, unum, pos, body);
}

world::WorldModel dworld(int unum, Vector2D ball, Vector2D ball_vel, std::vector<world::FullstatePlayer> players,
                         double stamina = 8000.0) {
  world::WorldModel wm;
  wm.on_init(world::SideId::Left, unum, rcss::PlayMode::PlayOn, "T", false);
  world::BodyPercept b;
  b.stamina = stamina;
  for (auto& p : players)
    if (p.side == world::SideId::Left && p.unum == unum) p.stamina = stamina;
  testing::next_fullstate_cycle(wm, rcss::PlayMode::PlayOn, ball, ball_vel, std::move(players), b);
  return wm;
}

TEST(TackleProbability, FollowsTheServerFormula) {
  rcss::ServerParam sp;
  // fail = (x/2)^6 + (|y|/1.25)^6
  EXPECT_NEAR(tackle_probability({1.5, 0.0}, sp), 1.0 - std::pow(0.75, 6), 1e-12);  // 0.822
  EXPECT_NEAR(tackle_probability({1.0, 0.5}, sp), 1.0 - std::pow(0.5, 6) - std::pow(0.4, 6), 1e-12);
  EXPECT_EQ(tackle_probability({-0.5, 0.0}, sp), 0.0);  // behind: tackle_back_dist 0
  EXPECT_EQ(tackle_probability({2.1, 0.0}, sp), 0.0);
  EXPECT_GT(tackle_probability({1.5, 0.0}, sp, true), tackle_probability({1.5, 0.0}, sp));  // foul exponent 10
}

TEST(TackleBallVelocity, PowerFallsWithTheDirectionAndTheBallAngle) {
  rcss::ServerParam sp;
  const Vector2D fwd = tackle_ball_velocity({1.0, 0.0}, {}, 0.0, 0.0, sp);
  EXPECT_NEAR(fwd.x, 2.7, 1e-9);  // 100 x 0.027
  const Vector2D side = tackle_ball_velocity({1.0, 0.0}, {}, 0.0, 90.0, sp);
  EXPECT_NEAR(side.length(), 1.35, 1e-9);  // (1 - 90/180)
  EXPECT_NEAR(side.dir_deg(), 90.0, 1e-9);
  EXPECT_NEAR(tackle_ball_velocity({1.0, 0.0}, {}, 0.0, 180.0, sp).length(), 0.0, 1e-9);  // max_back 0
}

TEST(Tackle, TacklesAnOpponentsBallAwayFromOurGoal) {
  // We (4) at (-30, 0) facing +x; the opponent dribbles at (-28.2, 0.6) with the ball at (-28.6, 0.3), 1.4 m in
  // front of us: p = 1 - 0.7^6 - 0.24^6 ~ 0.88.
  auto wm = dworld(4, {-28.6, 0.3}, {-0.3, 0.0},
                   {dplayer(world::SideId::Left, 4, {-30.0, 0.0}, 0.0),
                    dplayer(world::SideId::Right, 9, {-27.9, 0.5}, 180.0)});
  const auto t = choose_tackle(wm);
  ASSERT_TRUE(t);
  EXPECT_GE(t->probability, 0.8);
  EXPECT_GT(t->ball_vel.x, 0.5);  // away from our goal
  Decision d(std::make_unique<StaticFormation>());
  EXPECT_EQ(d.decide(wm).body.kind, BodyCommand::Kind::Tackle);
  EXPECT_EQ(d.intent(), Intent::Tackle);
}

TEST(Tackle, NoTackleWhenUnlikelyLooseOrAFoulFromBehind) {
  // Too far (1.9 m): p = 1 - 0.95^6 = 0.26.
  EXPECT_FALSE(choose_tackle(dworld(4, {-28.1, 0.0}, {}, {dplayer(world::SideId::Left, 4, {-30.0, 0.0}, 0.0),
                                                          dplayer(world::SideId::Right, 9, {-27.5, 0.0}, 180.0)})));
  // A loose ball rolling away from our goal, nobody at it: chase, don't tackle.
  EXPECT_FALSE(choose_tackle(dworld(4, {-28.6, 0.0}, {0.5, 0.0}, {dplayer(world::SideId::Left, 4, {-30.0, 0.0}, 0.0),
                                                                  dplayer(world::SideId::Right, 9, {-20.0, 0.0})})));
  // The opponent stands between us and the ball facing away from us: a tackle from behind (foul risk).
  EXPECT_FALSE(choose_tackle(dworld(4, {-28.6, 0.0}, {}, {dplayer(world::SideId::Left, 4, {-30.0, 0.0}, 0.0),
                                                          dplayer(world::SideId::Right, 9, {-29.2, 0.0}, 0.0)})));
  // A loose ball heading into our goal: block it.
  EXPECT_TRUE(choose_tackle(dworld(4, {-48.6, 0.0}, {-1.0, 0.0}, {dplayer(world::SideId::Left, 4, {-50.0, 0.0}, 0.0),
                                                                  dplayer(world::SideId::Right, 9, {-30.0, 0.0})})));
}

TEST(TackleDirectionScore, IntoOurGoalIsTheWorst) {
  auto wm = dworld(4, {-45.0, 0.0}, {}, {dplayer(world::SideId::Left, 4, {-46.0, 0.0})});
  const double into = tackle_direction_score(wm, {-45.0, 0.0}, {-2.0, 0.0});
  const double wing = tackle_direction_score(wm, {-45.0, 0.0}, {0.5, 2.0});
  const double up = tackle_direction_score(wm, {-45.0, 0.0}, {2.0, 0.0});
  EXPECT_LT(into, wing);
  EXPECT_LT(wing, up);
}

TEST(StaminaPolicy, NeverTakesStaminaBelowTheRecoveryThresholdUnlessDecisive) {
  rcss::ServerParam sp;
  world::PlayerTypeParams t;
  StaminaPolicy p;
  p.update(2500.0, sp, true);
  const double floor = sp.recover_dec_thr * sp.stamina_max;  // 2400
  for (DashNeed n : {DashNeed::Recover, DashNeed::Cruise, DashNeed::Hurry, DashNeed::Full}) {
    const double power = p.dash_power(n, 2500.0, sp, t);
    EXPECT_GT(2500.0 - power + 45.0, floor) << static_cast<int>(n);
  }
  EXPECT_EQ(p.dash_power(DashNeed::Decisive, 2500.0, sp, t), 100.0);
}

TEST(StaminaPolicy, CruisesAtAbout1Point7IncAndRecoversWithHysteresis) {
  rcss::ServerParam sp;
  world::PlayerTypeParams t;
  StaminaPolicy p;
  p.update(8000.0, sp, true);
  EXPECT_NEAR(p.dash_power(DashNeed::Cruise, 8000.0, sp, t), 1.7 * 45.0, 1e-9);  // 76.5
  EXPECT_EQ(p.dash_power(DashNeed::Full, 8000.0, sp, t), 100.0);
  p.update(3900.0, sp, false);  // below 50 %: recover mode
  EXPECT_TRUE(p.recovering());
  EXPECT_NEAR(p.dash_power(DashNeed::Cruise, 3900.0, sp, t), 45.0 - 25.0, 1e-9);
  p.update(5000.0, sp, false);  // 62 %: still recovering (off above 70 %)
  EXPECT_TRUE(p.recovering());
  p.update(5700.0, sp, false);
  EXPECT_FALSE(p.recovering());
  // Recovery lost below the threshold, permanently until the next half.
  p.update(2300.0, sp, false);
  EXPECT_NEAR(p.recovery(), 1.0 - sp.recover_dec, 1e-12);
  p.update(6000.0, sp, false);
  EXPECT_NEAR(p.recovery(), 1.0 - sp.recover_dec, 1e-12);
  p.update(6000.0, sp, true);
  EXPECT_EQ(p.recovery(), 1.0);
}

TEST(PositioningNeed, HurriesBackWhenTheBallIsBehindInOurHalf) {
  // Ball at (-30, 0) behind defender 4 at (-20, 0) whose target is at (-38, 0): hurry.
  auto wm = dworld(4, {-30.0, 0.0}, {}, {dplayer(world::SideId::Left, 4, {-20.0, 0.0})});
  EXPECT_EQ(positioning_need(wm, {-38.0, 0.0}), DashNeed::Hurry);
  // Ball far in their half, target 2 m away: no need to run.
  auto far = dworld(4, {30.0, 0.0}, {}, {dplayer(world::SideId::Left, 4, {-20.0, 0.0})});
  EXPECT_EQ(positioning_need(far, {-22.0, 0.0}), DashNeed::Recover);
  EXPECT_EQ(positioning_need(far, {-10.0, 0.0}), DashNeed::Cruise);
}

TEST(BlockPoint, LiesOnTheDribblersPathTowardOurGoal) {
  auto wm = dworld(4, {-20.0, 10.0}, {}, {dplayer(world::SideId::Left, 4, {-35.0, 0.0}),
                                          dplayer(world::SideId::Right, 9, {-19.5, 10.0})});
  const auto holder = ball_holder_opponent(wm);
  ASSERT_TRUE(holder);
  EXPECT_EQ(*holder, 9);
  const auto p = block_point(wm, {-20.0, 10.0}, {-35.0, 0.0}, {}, 0.0);
  ASSERT_TRUE(p);
  // On the line from the dribbler to (-52.5, 0), between them.
  const Vector2D d = (Vector2D{-52.5, 0.0} - Vector2D{-20.0, 10.0}).with_length(1.0);
  const Vector2D r = *p - Vector2D{-20.0, 10.0};
  EXPECT_NEAR(r.x * d.y - r.y * d.x, 0.0, 1e-6);
  EXPECT_LT(p->x, -20.0);
  EXPECT_GT(p->x, -52.5);
}

}  // namespace
}  // namespace fs::agent

namespace fs::agent {
namespace {

TEST(StaminaPolicy, TracksCapacityAndSavesItWhenTheBudgetRunsShort) {
  rcss::ServerParam sp;
  world::PlayerTypeParams t;
  StaminaPolicy p;
  p.update(8000.0, sp, true, 0.0, 6000);
  // A dash of 100 then the regeneration of 45 (the server's capture: 8000 -> 7945, capacity -45).
  p.update(7945.0, sp, false, 100.0, 5999);
  EXPECT_NEAR(p.capacity(), sp.stamina_capacity - 45.0, 1e-9);
  EXPECT_NEAR(p.dash_power(DashNeed::Cruise, 7945.0, sp, t), 76.5, 1e-9);  // 130555 / 5999 > 20 per cycle
  // Drain the estimate: 2800 cycles of 45 regenerated each (stamina stays put under a dash of 45).
  for (int i = 0; i < 2800; ++i) p.update(7945.0, sp, false, 45.0, 5998 - i);
  EXPECT_NEAR(p.capacity(), sp.stamina_capacity - 45.0 * 2801, 1e-6);
  // 4555 left for 3198 cycles: 1.4 per cycle of the 20 budgeted -> cruise at the floor; a chase stays full.
  EXPECT_NEAR(p.dash_power(DashNeed::Cruise, 7945.0, sp, t), 30.0, 1e-9);
  EXPECT_EQ(p.dash_power(DashNeed::Full, 7945.0, sp, t), 100.0);
}

}  // namespace
}  // namespace fs::agent

namespace fs::agent {
namespace {

TEST(BlockTarget, TheNearestNonChaserBlocksAndOnlyHe) {
  // Opponent 9 dribbles at (-20, 10); our 6 at (-19, 11) presses (chaser); 4 at (-35, 2) and 3 at (-30, -15).
  const std::vector<world::FullstatePlayer> ps = {
      dplayer(world::SideId::Left, 6, {-19.0, 11.0}), dplayer(world::SideId::Left, 4, {-35.0, 2.0}),
      dplayer(world::SideId::Left, 3, {-30.0, -15.0}), dplayer(world::SideId::Right, 9, {-19.6, 10.0})};
  auto wm4 = dworld(4, {-20.0, 10.0}, {}, ps);
  const auto b4 = my_block_target(wm4, 6);
  ASSERT_TRUE(b4);
  EXPECT_LT(b4->x, -20.0);
  EXPECT_FALSE(my_block_target(dworld(3, {-20.0, 10.0}, {}, ps), 6));
  EXPECT_FALSE(my_block_target(dworld(6, {-20.0, 10.0}, {}, ps), 6));  // the chaser presses instead
  // Ball in their half: nobody blocks.
  auto far = ps;
  far[3].pos = {19.6, 10.0};
  EXPECT_FALSE(my_block_target(dworld(4, {20.0, 10.0}, {}, far), 6));
}

}  // namespace
}  // namespace fs::agent

namespace fs::agent {
namespace {

TEST(Tackle, NearOurGoalALessLikelyTackleIsTaken) {
  // Ball 1.75 m ahead: p = 1 - 0.875^6 = 0.55 -> no; 1.65 m: p = 1 - 0.825^6 = 0.68: only near our goal.
  auto at = [](Vector2D self, double ahead) {
    return dworld(4, self + Vector2D{ahead, 0.0}, {}, {dplayer(world::SideId::Left, 4, self, 0.0),
                                                       dplayer(world::SideId::Right, 9, self + Vector2D{ahead + 0.6, 0.0}, 180.0)});
  };
  EXPECT_FALSE(choose_tackle(at({-10.0, 0.0}, 1.65)));
  EXPECT_TRUE(choose_tackle(at({-45.0, 0.0}, 1.65)));
  EXPECT_FALSE(choose_tackle(at({-45.0, 0.0}, 1.75)));
}

}  // namespace
}  // namespace fs::agent

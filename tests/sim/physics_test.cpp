// Physics rules against rcssserver 19's numbers (captured-messages.txt and src/player.cpp / src/object.cpp).
#include <gtest/gtest.h>

#include <cmath>

#include "fs/sim/engine.h"

namespace fs::sim {
namespace {

rcss::ServerParam noiseless() {
  rcss::ServerParam sp;
  sp.player_rand = 0.0;
  sp.ball_rand = 0.0;
  sp.kick_rand = 0.0;
  return sp;
}

EngineOptions seeded(std::uint64_t seed);

/// An engine in play_on with one left player at `pos` facing `body`.
struct Fixture {
  explicit Fixture(const rcss::ServerParam& sp, std::uint64_t seed = 1) : e(sp, seeded(seed)) {
    EXPECT_TRUE(e.add_player(Side::Left).ok());
    e.change_play_mode(PlayMode::PlayOn);
  }
  const PlayerState& p() const { return *e.find_player(Side::Left, 1); }
  Engine e;
};

EngineOptions seeded(std::uint64_t seed) {
  EngineOptions o;
  o.seed = seed;
  return o;
}

double round_to(double v, double q) { return std::rint(v / q) * q; }

TEST(SimPhysics, Dash100FromRestGivesRcssserverSpeeds) {
  Fixture f(noiseless());
  ASSERT_TRUE(f.e.place_player(Side::Left, 1, {-10, 10}, 0.0).ok());
  f.e.place_ball({30, 30});
  // accel 100*0.006 = 0.6; v' = (v + 0.6) * 0.4 -> 0.24, 0.336, 0.3744, 0.38976, 0.3959 (sense_body rounds to 0.01)
  const double expected[] = {0.24, 0.336, 0.3744, 0.38976, 0.395904};
  for (double want : expected) {
    ASSERT_EQ(f.e.queue(Side::Left, 1, cmd::Dash{100, 0}), CommandResult::Executed);
    f.e.step();
    EXPECT_NEAR(f.p().vel.length(), want, 1e-9);
  }
  EXPECT_NEAR(round_to(f.p().vel.length(), 0.01), 0.40, 1e-9);
  EXPECT_NEAR(f.p().pos.x, -10 + 0.6 + 0.84 + 0.936 + 0.9744 + 0.98976, 1e-9);
}

TEST(SimPhysics, DashWithNoiseStaysNearNoiselessSpeed) {
  rcss::ServerParam sp;  // player_rand 0.1
  double sum = 0.0;
  const int n = 400;
  for (int seed = 1; seed <= n; ++seed) {
    Fixture f(sp, seed);
    ASSERT_TRUE(f.e.place_player(Side::Left, 1, {-10, 10}, 0.0).ok());
    f.e.queue(Side::Left, 1, cmd::Dash{100, 0});
    f.e.step();
    const double v = f.p().vel.length();
    // |noise| <= player_rand * |v before noise| = 0.06, scaled by the decay 0.4
    EXPECT_LE(std::fabs(v - 0.24), 0.1 * 0.6 * 0.4 + 1e-12);
    sum += v;
  }
  EXPECT_NEAR(sum / n, 0.24, 0.005);
}

TEST(SimPhysics, SideAndBackDashUseDirectionRates) {
  Fixture f(noiseless());
  ASSERT_TRUE(f.e.place_player(Side::Left, 1, {0, 10}, 0.0).ok());
  f.e.queue(Side::Left, 1, cmd::Dash{100, 90});
  f.e.step();
  EXPECT_NEAR(f.p().vel.y, 0.6 * 0.4 * 0.4, 1e-9);  // side_dash_rate 0.4
  EXPECT_NEAR(f.p().vel.x, 0.0, 1e-9);
  ASSERT_TRUE(f.e.place_player(Side::Left, 1, {0, 10}, 0.0).ok());
  f.e.queue(Side::Left, 1, cmd::Dash{100, 180});
  f.e.step();
  EXPECT_NEAR(f.p().vel.x, -0.6 * 0.7 * 0.4, 1e-9);  // back_dash_rate 0.7
  ASSERT_TRUE(f.e.place_player(Side::Left, 1, {0, 10}, 0.0).ok());
  f.e.queue(Side::Left, 1, cmd::Dash{-50, 0});  // min_dash_power 0: negative power is clamped
  f.e.step();
  EXPECT_NEAR(f.p().vel.length(), 0.0, 1e-12);
}

TEST(SimPhysics, DashDirectionIsRoundedToDashAngleStep) {
  Fixture f(noiseless());
  ASSERT_TRUE(f.e.place_player(Side::Left, 1, {0, 10}, 0.0).ok());
  f.e.queue(Side::Left, 1, cmd::Dash{100, 44.6});
  f.e.step();
  EXPECT_NEAR(f.p().vel.dir_deg(), 45.0, 1e-9);
}

TEST(SimPhysics, StaminaAfterOneDashIsCaptured7945) {
  Fixture f(noiseless());
  f.e.queue(Side::Left, 1, cmd::Dash{100, 0});
  f.e.step();
  EXPECT_DOUBLE_EQ(f.p().stamina, 7945.0);   // captured: (stamina 7945 1 130555)
  EXPECT_DOUBLE_EQ(f.p().capacity, 130555.0);
  EXPECT_DOUBLE_EQ(f.p().effort, 1.0);
}

TEST(SimPhysics, TiredPlayerLosesEffortAndRecovery) {
  Fixture f(noiseless());
  ASSERT_TRUE(f.e.set_stamina(Side::Left, 1, 1000, 1.0, 1.0, 130600).ok());
  f.e.step();
  EXPECT_NEAR(f.p().effort, 1.0 - 0.005, 1e-12);
  EXPECT_NEAR(f.p().recovery, 1.0 - 0.002, 1e-12);
  EXPECT_NEAR(f.p().stamina, 1000 + 0.998 * 45, 1e-9);
  // a dash can use at most stamina + extra_stamina
  ASSERT_TRUE(f.e.set_stamina(Side::Left, 1, 20, 1.0, 1.0, 130600).ok());
  ASSERT_TRUE(f.e.place_player(Side::Left, 1, {0, 10}, 0.0).ok());
  f.e.queue(Side::Left, 1, cmd::Dash{100, 0});
  f.e.step();
  EXPECT_NEAR(f.p().vel.length(), 70 * 0.006 * 0.4, 1e-9);
}

TEST(SimPhysics, CapacityLimitsRecovery) {
  Fixture f(noiseless());
  ASSERT_TRUE(f.e.set_stamina(Side::Left, 1, 7000, 1.0, 1.0, 10.0).ok());
  f.e.step();
  EXPECT_DOUBLE_EQ(f.p().stamina, 7010.0);
  EXPECT_DOUBLE_EQ(f.p().capacity, 0.0);
  f.e.step();
  EXPECT_DOUBLE_EQ(f.p().stamina, 7010.0);
}

TEST(SimPhysics, Turn30AtRestIsWithinPlayerRand) {
  rcss::ServerParam sp;
  double lo = 1e9, hi = -1e9;
  for (int seed = 1; seed <= 300; ++seed) {
    Fixture f(sp, seed);
    f.e.queue(Side::Left, 1, cmd::Turn{30});
    const double b = f.p().body;  // turns apply at once
    EXPECT_GE(b, 30 * 0.9 - 1e-9);
    EXPECT_LE(b, 30 * 1.1 + 1e-9);
    lo = std::min(lo, b);
    hi = std::max(hi, b);
  }
  EXPECT_LT(lo, 28.0);  // the noise really spreads over the +-10 % band (captured: 32.27)
  EXPECT_GT(hi, 32.0);
}

TEST(SimPhysics, TurnIsDampedBySpeed) {
  Fixture f(noiseless());
  ASSERT_TRUE(f.e.place_player(Side::Left, 1, {0, 10}, 0.0, Vector2D{0.38, 0}).ok());
  f.e.queue(Side::Left, 1, cmd::Turn{30});
  EXPECT_NEAR(f.p().body, 30.0 / (1 + 5 * 0.38), 1e-9);  // ~10.3 deg (captured ~10.6 with noise)
}

TEST(SimPhysics, OneBodyCommandPerCycleFirstWins) {
  Fixture f(noiseless());
  EXPECT_EQ(f.e.queue(Side::Left, 1, cmd::Turn{10}), CommandResult::Executed);
  EXPECT_EQ(f.e.queue(Side::Left, 1, cmd::Dash{100, 0}), CommandResult::SlotTaken);
  EXPECT_EQ(f.e.queue(Side::Left, 1, cmd::TurnNeck{30}), CommandResult::Executed);
  EXPECT_EQ(f.e.queue(Side::Left, 1, cmd::TurnNeck{30}), CommandResult::SlotTaken);
  EXPECT_EQ(f.e.queue(Side::Left, 1, cmd::Say{"hi"}), CommandResult::Executed);
  EXPECT_EQ(f.e.queue(Side::Left, 1, cmd::ChangeView{ViewWidth::Narrow, ViewQuality::High}), CommandResult::Executed);
  EXPECT_EQ(f.p().count.turn, 1);
  EXPECT_EQ(f.p().count.dash, 0);
  EXPECT_EQ(f.p().count.turn_neck, 1);
  EXPECT_EQ(f.p().count.say, 1);
  EXPECT_EQ(f.p().count.change_view, 1);
  EXPECT_NEAR(f.p().neck, 30.0, 1e-12);
  f.e.step();
  EXPECT_EQ(f.e.queue(Side::Left, 1, cmd::Dash{100, 0}), CommandResult::Executed);
  EXPECT_EQ(f.e.queue(Side::Left, 1, cmd::Dash{100, 0}), CommandResult::SlotTaken);
  EXPECT_EQ(f.p().count.dash, 1);
}

TEST(SimPhysics, NeckIsClampedToMaxNeckAngle) {
  Fixture f(noiseless());
  f.e.queue(Side::Left, 1, cmd::TurnNeck{80});
  f.e.step();
  f.e.queue(Side::Left, 1, cmd::TurnNeck{80});
  EXPECT_DOUBLE_EQ(f.p().neck, 90.0);
}

TEST(SimPhysics, KickAtMaxPowerGivesAtMostBallAccelMax) {
  rcss::ServerParam sp;  // with kick noise
  for (int seed = 1; seed <= 100; ++seed) {
    Fixture f(sp, seed);
    ASSERT_TRUE(f.e.place_player(Side::Left, 1, {0, 0}, 0.0).ok());
    f.e.place_ball({0.3 + 0.085 + 0.01, 0});  // touching, straight ahead
    ASSERT_EQ(f.e.queue(Side::Left, 1, cmd::Kick{100, 0}), CommandResult::Executed);
    f.e.step();
    // after one step the ball moved accel (<= 2.7, clipped) and decayed by 0.94
    EXPECT_LE(f.e.ball().vel.length(), 2.7 * 0.94 * (1 + 0.05) + 1e-9);
  }
  Fixture f(noiseless());
  ASSERT_TRUE(f.e.place_player(Side::Left, 1, {0, 0}, 0.0).ok());
  f.e.place_ball({0.385, 0});  // distance term 0: full power 100*0.027 = 2.7
  f.e.queue(Side::Left, 1, cmd::Kick{100, 0});
  f.e.step();
  EXPECT_NEAR(f.e.ball().pos.x, 0.385 + 2.7, 1e-9);
  EXPECT_NEAR(f.e.ball().vel.x, 2.7 * 0.94, 1e-9);
}

TEST(SimPhysics, KickPowerFallsWithAngleAndDistance) {
  Fixture f(noiseless());
  ASSERT_TRUE(f.e.place_player(Side::Left, 1, {0, 0}, 0.0).ok());
  f.e.place_ball({0.0, 0.385 + 0.35});  // 90 deg off the body, half the kickable margin away
  f.e.queue(Side::Left, 1, cmd::Kick{100, 0});
  f.e.step();
  const double eff = 2.7 * (1 - 0.25 * 0.5 - 0.25 * 0.5);
  EXPECT_NEAR(f.e.ball().vel.x, eff * 0.94, 1e-9);
}

TEST(SimPhysics, KickOutOfReachFailsAndCountsNothing) {
  Fixture f(noiseless());
  ASSERT_TRUE(f.e.place_player(Side::Left, 1, {0, 0}, 0.0).ok());
  f.e.place_ball({1.2, 0});  // > 1.085
  EXPECT_EQ(f.e.queue(Side::Left, 1, cmd::Kick{100, 0}), CommandResult::Failed);
  EXPECT_EQ(f.p().count.kick, 0);
  f.e.step();
  EXPECT_NEAR(f.e.ball().pos.x, 1.2, 1e-12);
}

TEST(SimPhysics, BallDecaysBy094PerCycle) {
  Fixture f(noiseless());
  f.e.place_ball({0, 20}, {2.0, 0});
  double x = 0, v = 2.0;
  for (int i = 0; i < 20; ++i) {
    f.e.step();
    x += v;
    v *= 0.94;
    EXPECT_NEAR(f.e.ball().pos.x, x, 1e-9);
    EXPECT_NEAR(f.e.ball().vel.x, v, 1e-9);
  }
}

TEST(SimPhysics, BallSpeedIsClippedToSpeedMax) {
  Fixture f(noiseless());
  f.e.place_ball({0, 20}, {2.9, 0});
  ASSERT_TRUE(f.e.place_player(Side::Left, 1, {-0.4, 20}, 0.0).ok());
  f.e.queue(Side::Left, 1, cmd::Kick{100, 0});
  f.e.step();
  EXPECT_NEAR(f.e.ball().vel.x, 3.0 * 0.94, 1e-9);
}

TEST(SimPhysics, PlayersCollideAndBounceBack) {
  Fixture f(noiseless());
  ASSERT_TRUE(f.e.add_player(Side::Right).ok());
  ASSERT_TRUE(f.e.place_player(Side::Left, 1, {0, 10}, 0.0, {0.5, 0}).ok());
  ASSERT_TRUE(f.e.place_player(Side::Right, 1, {0.8, 10}, 180.0, {-0.5, 0}).ok());
  f.e.step();
  const PlayerState& a = f.p();
  const PlayerState& b = *f.e.find_player(Side::Right, 1);
  EXPECT_TRUE(a.collided_player);
  EXPECT_TRUE(b.collided_player);
  EXPECT_GE(a.pos.dist(b.pos), 0.6 - 1e-9);  // separated to touching
  EXPECT_LT(a.vel.x, 0.0);                   // velocity *= -0.1
  EXPECT_NEAR(a.vel.x, -0.1 * 0.5 * 0.4, 1e-9);
}

TEST(SimPhysics, BallHittingPlayerInPlayOnBouncesOff) {
  Fixture f(noiseless());
  ASSERT_TRUE(f.e.place_player(Side::Left, 1, {0, 10}, 0.0).ok());
  f.e.place_ball({-1.0, 10}, {1.0, 0});
  f.e.step();
  EXPECT_TRUE(f.p().collided_ball);
  EXPECT_GE(f.e.ball().pos.dist(f.p().pos), 0.385 - 1e-9);
  EXPECT_LT(f.e.ball().vel.x, 0.0);
}

TEST(SimPhysics, BallBouncesOffGoalPost) {
  Fixture f(noiseless());
  // aim straight at the post centre (52.44, 7.07) from the field
  f.e.place_ball({50.0, 7.07}, {2.0, 0.0});
  f.e.step();
  f.e.step();
  EXPECT_LT(f.e.ball().vel.x, 0.0);
  EXPECT_LT(f.e.ball().pos.x, 52.5);
}

TEST(SimPhysics, MoveOnlyBeforeKickOffAndMirroredForTheRightSide) {
  rcss::ServerParam sp = noiseless();
  Engine e(sp);
  ASSERT_TRUE(e.add_player(Side::Left).ok());
  ASSERT_TRUE(e.add_player(Side::Right).ok());
  EXPECT_EQ(e.queue(Side::Left, 1, cmd::Move{-10, 5}), CommandResult::Executed);
  EXPECT_EQ(e.queue(Side::Right, 1, cmd::Move{-10, 5}), CommandResult::Executed);
  EXPECT_EQ(e.find_player(Side::Left, 1)->pos, (Vector2D{-10, 5}));
  EXPECT_EQ(e.find_player(Side::Right, 1)->pos, (Vector2D{10, -5}));
  e.kick_off();
  e.step();
  EXPECT_EQ(e.queue(Side::Left, 1, cmd::Move{-20, 5}), CommandResult::NotAllowed);
}

TEST(SimPhysics, NewPlayersStandAtRcssserverStartSpots) {
  Engine e(rcss::ServerParam{});
  ASSERT_TRUE(e.add_player(Side::Left).ok());
  ASSERT_TRUE(e.add_player(Side::Left).ok());
  ASSERT_TRUE(e.add_player(Side::Right).ok());
  EXPECT_EQ(e.find_player(Side::Left, 2)->pos, (Vector2D{-6, -37}));
  EXPECT_EQ(e.find_player(Side::Right, 1)->pos, (Vector2D{3, -37}));
  EXPECT_FALSE(e.add_player(Side::Left, false, 2).ok());
  ASSERT_TRUE(e.add_player(Side::Left, true).ok());
  EXPECT_FALSE(e.add_player(Side::Left, true).ok());  // second goalie
}

TEST(SimPhysics, TackleFreezesThePlayerForTackleCycles) {
  Fixture f(noiseless());
  ASSERT_TRUE(f.e.place_player(Side::Left, 1, {0, 0}, 0.0).ok());
  f.e.place_ball({1.0, 0});
  EXPECT_EQ(f.e.queue(Side::Left, 1, cmd::Tackle{0}), CommandResult::Executed);  // prob (1/2)^6: ~98 %
  f.e.step();
  EXPECT_GT(f.e.ball().vel.x, 0.0);
  for (int i = 0; i < 9; ++i) {
    EXPECT_EQ(f.e.queue(Side::Left, 1, cmd::Dash{100, 0}), CommandResult::SlotTaken) << i;
    f.e.step();
  }
  EXPECT_EQ(f.e.queue(Side::Left, 1, cmd::Dash{100, 0}), CommandResult::Executed);
  EXPECT_EQ(f.p().count.tackle, 1);
}

TEST(SimPhysics, TackleBehindThePlayerAlwaysFails) {
  Fixture f(noiseless());
  ASSERT_TRUE(f.e.place_player(Side::Left, 1, {0, 0}, 0.0).ok());
  f.e.place_ball({-0.5, 0});  // tackle_back_dist 0
  EXPECT_EQ(f.e.queue(Side::Left, 1, cmd::Tackle{0}), CommandResult::Failed);
  EXPECT_EQ(f.p().tackle_cycles, 10);
}

TEST(SimPhysics, HeterogeneousTypeChangesKickableAreaAndTopSpeed) {
  rcss::ServerParam sp = noiseless();
  EngineOptions o;
  o.player_types = make_player_types(sp, rcss::PlayerParam{}, 42);
  ASSERT_EQ(o.player_types.size(), 18u);
  int wide = -1;
  for (const PlayerType& t : o.player_types)
    if (t.kickable_margin > 0.75) { wide = t.id; break; }
  ASSERT_GE(wide, 1);
  Engine e(sp, o);
  ASSERT_TRUE(e.add_player(Side::Left).ok());
  ASSERT_TRUE(e.add_player(Side::Left).ok());
  ASSERT_TRUE(e.change_player_type(Side::Left, 2, wide).ok());
  EXPECT_FALSE(e.change_player_type(Side::Left, 2, 18).ok());
  EXPECT_DOUBLE_EQ(e.find_player(Side::Left, 2)->effort, o.player_types[wide].effort_max);
  e.change_play_mode(PlayMode::PlayOn);
  const double d = 0.3 + 0.085 + 0.72;  // beyond type 0's 1.085
  ASSERT_TRUE(e.place_player(Side::Left, 1, {0, 0}, 0.0).ok());
  ASSERT_TRUE(e.place_player(Side::Left, 2, {0, 20}, 0.0).ok());
  e.place_ball({d, 0});
  EXPECT_EQ(e.queue(Side::Left, 1, cmd::Kick{50, 0}), CommandResult::Failed);
  e.place_ball({d, 20});
  EXPECT_EQ(e.queue(Side::Left, 2, cmd::Kick{50, 0}), CommandResult::Executed);
}

TEST(SimPhysics, TrainerDropBallAndFreeKick) {
  Fixture f(noiseless());
  f.e.drop_ball({-50, 0});  // inside the left penalty area: moved out of it
  EXPECT_EQ(f.e.play_mode(), PlayMode::PlayOn);
  EXPECT_GT(f.e.ball().pos.x, -36.5);
  f.e.award_free_kick(Side::Left, {10, 10});
  EXPECT_EQ(f.e.play_mode(), PlayMode::FreeKick_Left);
  EXPECT_EQ(f.e.ball().pos, (Vector2D{10, 10}));
}

TEST(SimPhysics, Determinism) {
  auto run = [](std::uint64_t seed) {
    Engine e(rcss::ServerParam{}, seeded(seed));
    for (int i = 0; i < 3; ++i) {
      EXPECT_TRUE(e.add_player(Side::Left).ok());
      EXPECT_TRUE(e.add_player(Side::Right).ok());
    }
    e.kick_off();
    std::vector<double> trace;
    for (int t = 0; t < 200; ++t) {
      for (const PlayerState& p : e.players()) {
        if (!p.enabled) continue;
        const Vector2D to = e.ball().pos - p.pos;
        if (to.length() < 1.0) e.queue(p.side, p.unum, cmd::Kick{80, -p.body + (p.side == Side::Left ? 0 : 180)});
        else if (std::fabs(normalize_deg(to.dir_deg() - p.body)) > 10) e.queue(p.side, p.unum, cmd::Turn{normalize_deg(to.dir_deg() - p.body)});
        else e.queue(p.side, p.unum, cmd::Dash{100, 0});
      }
      e.step();
      trace.push_back(e.ball().pos.x);
      trace.push_back(e.ball().pos.y);
    }
    return trace;
  };
  EXPECT_EQ(run(7), run(7));
  EXPECT_NE(run(7), run(8));
}

}  // namespace
}  // namespace fs::sim

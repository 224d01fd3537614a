// The goalie's reach model (agent/keeper_reach.h) against the engine's dash (rcssserver 19 physics) and on
// shots where the answer is known.
#include <gtest/gtest.h>

#include <cmath>

#include "fs/agent/keeper_reach.h"
#include "fs/sim/engine.h"

namespace fs::agent {
namespace {

rcss::ServerParam noiseless() {
  rcss::ServerParam sp;
  sp.player_rand = 0.0;
  return sp;
}

// Cycles the noiseless engine's goalie, at rest at `from` facing `body`, needs to get `target` within `reach`
// dashing every cycle at full power in direction `dir` (relative to the body).
int engine_cycles(Vector2D from, double body, double dir, Vector2D target, double reach) {
  sim::Engine e(noiseless(), sim::EngineOptions{});
  EXPECT_TRUE(e.add_player(sim::Side::Left, true, 1).ok());
  e.change_play_mode(rcss::PlayMode::PlayOn);
  EXPECT_TRUE(e.place_player(sim::Side::Left, 1, from, body).ok());
  e.place_ball({30.0, 30.0});
  for (int n = 1; n <= 30; ++n) {
    e.queue(sim::Side::Left, 1, sim::cmd::Dash{100.0, dir});
    e.step();
    if (e.find_player(sim::Side::Left, 1)->pos.dist(target) <= reach) return n;
  }
  return 1000;
}

TEST(KeeperReach, DashRatesAreRcssserver19s) {
  const rcss::ServerParam sp;
  EXPECT_DOUBLE_EQ(dash_dir_rate(sp, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(dash_dir_rate(sp, 90.0), sp.side_dash_rate);
  EXPECT_DOUBLE_EQ(dash_dir_rate(sp, -180.0), sp.back_dash_rate);
  EXPECT_NEAR(dash_dir_rate(sp, 45.0), 0.7, 1e-12);
  double dir = 99.0;
  EXPECT_NEAR(best_dash_efficiency(sp, 180.0, &dir), sp.back_dash_rate, 1e-12);
  EXPECT_DOUBLE_EQ(std::abs(dir), 180.0);
}

TEST(KeeperReach, ForwardBackAndSideDashesTakeTheEnginesCycles) {
  const rcss::ServerParam sp;
  const world::PlayerTypeParams type;
  const KeeperBody k{{-50.0, 0.0}, {}, 90.0, 1.0};  // facing +y
  for (double d : {1.5, 3.0, 4.5, 6.0}) {
    const Vector2D ahead{-50.0, d}, behind{-50.0, -d}, side{-50.0 + d, 0.0};
    EXPECT_EQ(keeper_reach_cycles(k, ahead, 1.1, sp, type), engine_cycles(k.pos, 90.0, 0.0, ahead, 1.1)) << d;
    // Backward: dashing at 180 deg, unless turning first and running forward is sooner.
    const int back = keeper_reach_cycles(k, behind, 1.1, sp, type);
    EXPECT_LE(back, engine_cycles(k.pos, 90.0, 180.0, behind, 1.1)) << d;
    EXPECT_GE(back, keeper_reach_cycles(k, ahead, 1.1, sp, type)) << d;
    EXPECT_LE(keeper_reach_cycles(k, side, 1.1, sp, type), engine_cycles(k.pos, 90.0, -90.0, side, 1.1)) << d;
  }
  // 3 m ahead with a 1.1 m reach: 0.6 + 0.84 + 0.936 = 2.376 >= 1.9 after three dashes.
  EXPECT_EQ(keeper_reach_cycles(k, {-50.0, 3.0}, 1.1, sp, type), 3);
  EXPECT_EQ(keeper_reach_cycles(k, {-50.0, 1.0}, 1.1, sp, type), 0);
}

TEST(KeeperReach, TheWorstShotGoesBehindTheGoaliesBack) {
  const rcss::ServerParam sp;
  const world::PlayerTypeParams type;
  // Centred on the line, facing +y: shots to its -y side need back dashes.
  const KeeperBody facing_up{{-50.0, 0.0}, {}, 90.0, 1.0};
  const WorstShot w = worst_shot(facing_up, {-40.0, 0.0}, 2.8, 1, 1.1, sp, type);
  EXPECT_LT(w.aim.y, 0.0);
  EXPECT_DOUBLE_EQ(w.aim.x, -52.5);
  const KeeperBody facing_down{{-50.0, 0.0}, {}, -90.0, 1.0};
  EXPECT_GT(worst_shot(facing_down, {-40.0, 0.0}, 2.8, 1, 1.1, sp, type).aim.y, 0.0);
  // A shot straight at the goalie is caught in time; the worst one from 10 m is not.
  EXPECT_GE(shot_reach(facing_up, {-40.0, 0.0}, {-52.5, 0.0}, 2.8, 1, 1.1, sp, type).margin, 0);
  EXPECT_LT(w.reach.margin, 0);
  // From farther out the goalie has more time: the worst shot is less late.
  EXPECT_GT(worst_shot(facing_up, {-30.0, 0.0}, 2.8, 1, 1.1, sp, type).reach.margin, w.reach.margin);
}

}  // namespace
}  // namespace fs::agent

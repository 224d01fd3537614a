#include <gtest/gtest.h>

#include "fs/agent/decision.h"
#include "fs/agent/intercept_table.h"
#include "../support/fullstate_world.h"

namespace fs::agent {
namespace {

world::WorldModel focus_world(rcss::PlayMode mode, Vector2D ball, Vector2D ball_vel,
                              std::vector<world::FullstatePlayer> players) {
  world::WorldModel wm;
  wm.on_init(world::SideId::Left, 4, mode, "T", false);
  world::BodyPercept b;
  b.stamina = 8000.0;
  testing::next_fullstate_cycle(wm, mode, ball, ball_vel, std::move(players), b);
  return wm;
}

// A pass from (-10, 0) rolling toward our goal; opponent 9 stands on its path at (-25, 0), we are far away.
std::vector<world::FullstatePlayer> pass_players() {
  return {testing::fullstate_player(world::SideId::Left, 4, {-40.0, 20.0}),
          testing::fullstate_player(world::SideId::Right, 9, {-25.0, 0.0})};
}

TEST(FormationFocus, IsWhereTheFirstPlayerReachesTheBall) {
  const auto wm = focus_world(rcss::PlayMode::PlayOn, {-10.0, 0.0}, {-2.0, 0.0}, pass_players());
  InterceptTable table;
  table.update(wm);
  ASSERT_LT(table.opp_step(), table.self_step());
  const Vector2D focus = formation_focus(wm, table, true);
  // The ball where opponent 9 takes it: down the path toward him, not where it is now.
  EXPECT_EQ(focus.x, table.ball_path().at(table.opp_step()).x);
  // He runs to meet it: between the ball and him, well down the path.
  EXPECT_LT(focus.x, -18.0);
  EXPECT_GT(focus.x, -25.5);
  EXPECT_NEAR(focus.y, 0.0, 1e-9);
}

TEST(FormationFocus, IsTheBallAsSeenWhenOffOrOutsidePlayOn) {
  const auto wm = focus_world(rcss::PlayMode::PlayOn, {-10.0, 0.0}, {-2.0, 0.0}, pass_players());
  InterceptTable table;
  table.update(wm);
  const Vector2D seen = formation_focus(wm, table, false);
  EXPECT_NEAR(seen.x, -10.0, 1e-9);
  const auto kick_in = focus_world(rcss::PlayMode::KickIn_Right, {-10.0, 34.0}, {}, pass_players());
  InterceptTable t2;
  t2.update(kick_in);
  EXPECT_NEAR(formation_focus(kick_in, t2, true).y, 34.0, 1e-9);
}

}  // namespace
}  // namespace fs::agent

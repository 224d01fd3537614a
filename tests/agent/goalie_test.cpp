#include <gtest/gtest.h>

#include <cmath>

#include "fs/agent/decision.h"
#include "fs/agent/goalie.h"
#include "../support/fullstate_world.h"

namespace fs::agent {
namespace {

world::FullstatePlayer gplayer(world::SideId side, int unum, Vector2D pos, double body = 0.0) {
  return testing::fullstate_player(side, unum, pos, body, unum == 1);
}

// Advances `wm` by one cycle with the given truth (fullstate, global frame = left side's own frame).
void gstep(world::WorldModel& wm, rcss::PlayMode mode, Vector2D ball, Vector2D ball_vel,
           const std::vector<world::FullstatePlayer>& players) {
  testing::next_fullstate_cycle(wm, mode, ball, ball_vel, players);
}

world::WorldModel goalie_world() {
  world::WorldModel wm;
  wm.on_init(world::SideId::Left, 1, rcss::PlayMode::PlayOn, "T", true);
  return wm;
}

TEST(GoaliePosition, StandsOnTheBallGoalLineInsideThePosts) {
  // Ball straight in front: centre of the goal.
  EXPECT_NEAR(goalie_position({-30.0, 0.0}).y, 0.0, 1e-9);
  EXPECT_NEAR(goalie_position({-30.0, 0.0}).x, -49.5, 1e-9);
  // Ball to one side: same side, on the line toward the goal centre: y = 10 * (3 / 22.5).
  const Vector2D p = goalie_position({-30.0, 10.0});
  EXPECT_NEAR(p.y, 10.0 * 3.0 / 22.5, 1e-6);
  // With helios' aim 7 m behind the goal and its line the goalie stands further toward the ball's side.
  GoaliePositionOptions helios;
  helios.line_x = -49.8;
  helios.aim = {-59.5, 0.0};
  EXPECT_NEAR(goalie_position({-30.0, 10.0}, helios).y, 10.0 * 9.7 / 29.5, 1e-6);
  // Ball wide near the goal line: near post, inside it.
  const Vector2D q = goalie_position({-50.0, -20.0});
  EXPECT_LT(q.y, -6.0);
  EXPECT_GE(q.y, -6.51 - 1e-9);
  EXPECT_LT(q.x, -49.8);
}

TEST(CatchDirection, UsesTheServersRectangle) {
  rcss::ServerParam sp;
  world::PlayerTypeParams t;
  // Straight ahead within 1.2 m: catch toward the ball.
  auto d = catch_direction({1.0, 0.0}, 0.0, sp, t);
  ASSERT_TRUE(d);
  EXPECT_NEAR(*d, 0.0, 1e-9);
  // 1.22 m away: beyond the length (1.2 - 0.05 margin) along the ball line, but the rectangle's corner reaches it.
  d = catch_direction(Vector2D::polar(1.22, 30.0), 0.0, sp, t);
  ASSERT_TRUE(d);
  const Vector2D r = Vector2D::polar(1.22, 30.0).rotated(-*d);
  EXPECT_LE(r.x, 1.2);
  EXPECT_LE(std::abs(r.y), 0.5);
  // 1.4 m: out of reach; behind the body (135 deg): the catch angle is limited to +-90.
  EXPECT_FALSE(catch_direction({1.4, 0.0}, 0.0, sp, t));
  EXPECT_FALSE(catch_direction(Vector2D::polar(1.0, 135.0), 0.0, sp, t));
}

TEST(BallTouchTracker, NearestSideIsTheLastToucherAndModeChangesReset) {
  auto wm = goalie_world();
  BallTouchTracker tr;
  const std::vector<world::FullstatePlayer> mate_at_ball = {gplayer(world::SideId::Left, 1, {-50.0, 0.0}),
                                                            gplayer(world::SideId::Left, 4, {-40.0, 5.0}),
                                                            gplayer(world::SideId::Right, 9, {-30.0, 0.0})};
  gstep(wm, rcss::PlayMode::PlayOn, {-40.5, 5.0}, {}, mate_at_ball);
  tr.update(wm);
  EXPECT_EQ(tr.last(), Toucher::Teammate);
  EXPECT_FALSE(tr.catch_allowed());
  // The ball rolls free: still the teammate's.
  gstep(wm, rcss::PlayMode::PlayOn, {-44.0, 3.0}, {-1.0, -0.5}, mate_at_ball);
  tr.update(wm);
  EXPECT_EQ(tr.last(), Toucher::Teammate);
  // An opponent at the ball: his.
  const std::vector<world::FullstatePlayer> opp_at_ball = {gplayer(world::SideId::Left, 1, {-50.0, 0.0}),
                                                           gplayer(world::SideId::Left, 4, {-40.0, 5.0}),
                                                           gplayer(world::SideId::Right, 9, {-30.0, 0.0})};
  gstep(wm, rcss::PlayMode::PlayOn, {-30.6, 0.2}, {}, opp_at_ball);
  tr.update(wm);
  EXPECT_EQ(tr.last(), Toucher::Opponent);
  EXPECT_TRUE(tr.catch_allowed());
  // Both at the ball, ball going toward our goal: the opponent's shot.
  const std::vector<world::FullstatePlayer> both = {gplayer(world::SideId::Left, 1, {-50.0, 0.0}),
                                                    gplayer(world::SideId::Left, 4, {-31.0, 0.8}),
                                                    gplayer(world::SideId::Right, 9, {-30.0, 0.0})};
  gstep(wm, rcss::PlayMode::PlayOn, {-30.6, 0.2}, {-2.0, 0.0}, both);
  tr.update(wm);
  EXPECT_EQ(tr.last(), Toucher::Opponent);
  // Our own kick, then (no opponent since): a catch would be a back pass unless an opponent played it before.
  tr.note_own_touch();
  EXPECT_EQ(tr.last(), Toucher::Self);
  EXPECT_EQ(tr.before_last(), Toucher::Opponent);
  // The server would exempt the goalie's own kick after an opponent's, unless both teams touched the ball in
  // one cycle before (then it is a back pass): the goalie never catches after its own kick.
  EXPECT_FALSE(tr.catch_allowed());
  gstep(wm, rcss::PlayMode::KickIn_Left, {-30.0, 34.0}, {}, opp_at_ball);
  tr.update(wm);
  EXPECT_EQ(tr.last(), Toucher::Nobody);
  tr.note_own_touch();
  EXPECT_FALSE(tr.catch_allowed());  // own restart kick: catching it again is a back pass
}

TEST(Goalie, CatchesAnOpponentsShotButClearsATeammatesPass) {
  // The ball 1 m in front of the goalie inside the area.
  const Vector2D ball{-48.9, 0.0};
  {
    // An opponent kicked it (seen at the ball last cycle).
    Decision d(std::make_unique<StaticFormation>());
    auto wm = goalie_world();
    gstep(wm, rcss::PlayMode::PlayOn, {-40.0, 0.0}, {},
          {gplayer(world::SideId::Left, 1, {-49.9, 0.0}), gplayer(world::SideId::Right, 9, {-40.5, 0.0})});
    d.decide(wm);
    gstep(wm, rcss::PlayMode::PlayOn, ball, {-1.5, 0.0},
          {gplayer(world::SideId::Left, 1, {-49.9, 0.0}), gplayer(world::SideId::Right, 9, {-40.5, 0.0})});
    const CycleCommands c = d.decide(wm);
    EXPECT_EQ(c.body.kind, BodyCommand::Kind::Catch);
    EXPECT_EQ(d.intent(), Intent::Catch);
  }
  {
    // Our defender 4 passed it back: no catch (back pass); the ball is kicked instead.
    Decision d(std::make_unique<StaticFormation>());
    auto wm = goalie_world();
    gstep(wm, rcss::PlayMode::PlayOn, {-40.0, 0.0}, {},
          {gplayer(world::SideId::Left, 1, {-49.9, 0.0}), gplayer(world::SideId::Left, 4, {-40.5, 0.0}),
           gplayer(world::SideId::Right, 9, {-20.0, 0.0})});
    d.decide(wm);
    gstep(wm, rcss::PlayMode::PlayOn, ball, {-0.3, 0.0},
          {gplayer(world::SideId::Left, 1, {-49.9, 0.0}), gplayer(world::SideId::Left, 4, {-40.5, 0.0}),
           gplayer(world::SideId::Right, 9, {-20.0, 0.0})});
    const CycleCommands c = d.decide(wm);
    EXPECT_NE(c.body.kind, BodyCommand::Kind::Catch);
    EXPECT_EQ(c.body.kind, BodyCommand::Kind::Kick);
    EXPECT_EQ(d.goalie().touches().last(), Toucher::Self);  // its own clearance is noted
  }
}

TEST(Goalie, LegacyGoalieCatchesTheTeammatesPass) {
  // The previous rule: close, in the area, vel.x <= 0.05 -> catch, whoever kicked it (the back-pass bug).
  DecisionOptions o;
  o.goalie.legacy = true;
  Decision d(std::make_unique<StaticFormation>(), o);
  auto wm = goalie_world();
  gstep(wm, rcss::PlayMode::PlayOn, {-48.9, 0.0}, {-0.3, 0.0},
        {gplayer(world::SideId::Left, 1, {-49.9, 0.0}), gplayer(world::SideId::Left, 4, {-40.5, 0.0})});
  EXPECT_EQ(d.decide(wm).body.kind, BodyCommand::Kind::Catch);
}

TEST(Goalie, DashesToTheCrossingPointOfAShot) {
  // A shot from (-35, -5) at the far post (y = +5): the goalie at (-49.8, 0) facing across its line moves toward
  // positive y (toward the crossing), not to its positioning spot.
  Decision d(std::make_unique<StaticFormation>());
  auto wm = goalie_world();
  const Vector2D from{-35.0, -5.0}, to{-52.5, 5.0};
  const Vector2D vel = (to - from).with_length(2.6);
  const std::vector<world::FullstatePlayer> ps = {gplayer(world::SideId::Left, 1, {-49.8, 0.0}, 90.0),
                                                  gplayer(world::SideId::Right, 9, {-34.0, -5.5})};
  gstep(wm, rcss::PlayMode::PlayOn, from + vel, vel * 0.94, ps);
  const CycleCommands c = d.decide(wm);
  EXPECT_EQ(d.goalie().action(), GoalieAction::Intercept);
  ASSERT_EQ(c.body.kind, BodyCommand::Kind::Dash);
  EXPECT_GT(c.body.a, 90.0);  // decisive: full power
  // Body faces +y (90 deg); the dash must push toward +y: forward (dir near 0).
  EXPECT_LT(std::abs(c.body.b), 60.0);
  EXPECT_GT(d.goalie().target().y, 0.0);
}

TEST(Goalie, AfterACatchMovesInsideTheAreaThenKicksOnceBeforeTheDropBallTime) {
  DecisionOptions o;
  Decision d(std::make_unique<StaticFormation>(), o);
  auto wm = goalie_world();
  std::vector<world::FullstatePlayer> ps = {gplayer(world::SideId::Left, 1, {-49.9, 0.0}),
                                            gplayer(world::SideId::Left, 7, {-20.0, 25.0}),
                                            gplayer(world::SideId::Right, 9, {-40.5, 0.0})};
  gstep(wm, rcss::PlayMode::PlayOn, {-40.0, 0.0}, {}, ps);
  d.decide(wm);
  gstep(wm, rcss::PlayMode::PlayOn, {-48.9, 0.0}, {-1.5, 0.0}, ps);
  ASSERT_EQ(d.decide(wm).body.kind, BodyCommand::Kind::Catch);
  // The server awards our free kick: ball at the goalie.
  int moves = 0, kicks = 0, first_kick = -1;
  Vector2D goalie{-49.0, 0.0};
  ps[2].pos = {-30.0, 5.0};
  for (int t = 0; t < 95; ++t) {
    ps[0].pos = goalie;
    gstep(wm, rcss::PlayMode::FreeKick_Left, goalie + Vector2D{0.4, 0.0}, {}, ps);
    const CycleCommands c = d.decide(wm);
    if (c.body.kind == BodyCommand::Kind::Move) {
      ++moves;
      goalie = {c.body.a, c.body.b};
      EXPECT_TRUE(in_our_penalty_area(goalie, 1.0));
    }
    if (c.body.kind == BodyCommand::Kind::Kick) {
      if (kicks == 0) first_kick = t;
      ++kicks;
      break;
    }
  }
  EXPECT_EQ(moves, 1);
  EXPECT_EQ(kicks, 1);
  EXPECT_GE(first_kick, 20);
  EXPECT_LT(first_kick, 90);
}

}  // namespace
}  // namespace fs::agent

namespace fs::agent {
namespace {

TEST(Goalie, ComesOutTowardAnOpponentOnTheBallCloseInFront) {
  // Opponent 9 holds the ball 10 m in front of goal: the goalie heads 3 m in front of the ball on its line to the
  // goal centre, not to its line at x = -49.5. With the ball 20 m out it stays on its line.
  for (const double bx : {-42.5, -32.5}) {
    Decision d(std::make_unique<StaticFormation>());
    auto wm = goalie_world();
    gstep(wm, rcss::PlayMode::PlayOn, {bx, 2.0}, {},
          {gplayer(world::SideId::Left, 1, {-49.5, 0.0}, 90.0), gplayer(world::SideId::Right, 9, {bx + 0.6, 2.0})});
    d.decide(wm);
    EXPECT_EQ(d.goalie().action() == GoalieAction::Position || d.goalie().action() == GoalieAction::Wait, true);
    if (bx > -40.0) {
      EXPECT_NEAR(d.goalie().target().x, -49.5, 1e-9);
    } else {
      EXPECT_NEAR(d.goalie().target().x, bx - 3.0 * 10.0 / std::hypot(10.0, 2.0), 1e-6);
    }
  }
}

}  // namespace
}  // namespace fs::agent

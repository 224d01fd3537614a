// Skills against a minimal copy of rcssserver's physics (object.cpp: vel += accel; pos += vel; vel *= decay;
// player.cpp kick/dash), without noise.
#include <gtest/gtest.h>

#include "fs/agent/body_skills.h"
#include "fs/agent/intercept.h"
#include "fs/agent/kick_planner.h"
#include "fs/rcss/player_command.h"

namespace fs::agent {
namespace {

const rcss::ServerParam kSp{};
const world::PlayerTypeParams kType{};

// Applies a kick command to the ball the way rcssserver does, then one step.
void apply_kick(const BodyCommand& k, Vector2D self, double body, Vector2D& ball, Vector2D& vel) {
  ASSERT_EQ(k.kind, BodyCommand::Kind::Kick);
  const double rate = kick_rate(kSp, kType, ball - self, body);
  Vector2D accel = Vector2D::polar(std::clamp(k.a, 0.0, 100.0) * rate, body + k.b);
  if (accel.length() > kSp.ball_accel_max) accel = accel.with_length(kSp.ball_accel_max);
  vel += accel;
  if (vel.length() > kSp.ball_speed_max) vel = vel.with_length(kSp.ball_speed_max);
  ball += vel;
  vel *= kSp.ball_decay;
}

TEST(KickPlanner, PowerFollowsTheKickModel) {
  // Ball straight ahead touching the body: full rate 0.027; 1.35 m/cycle from rest needs power 50.
  const Vector2D rel{kType.player_size + kSp.ball_size, 0.0};
  EXPECT_NEAR(kick_rate(kSp, kType, rel, 0.0), 0.027, 1e-12);
  auto plan = plan_kick(kSp, kType, rel, {}, {}, 0.0, {1.35, 0.0});
  EXPECT_TRUE(plan.one_step);
  EXPECT_NEAR(plan.command.a, 50.0, 1e-9);
  EXPECT_NEAR(plan.command.b, 0.0, 1e-9);
  // Ball behind at the edge of the kickable area: rate drops by 25% + 25%.
  const Vector2D back{-(kType.player_size + kSp.ball_size + kType.kickable_margin), 0.0};
  EXPECT_NEAR(kick_rate(kSp, kType, back, 0.0), 0.027 * 0.5, 1e-12);
}

TEST(KickPlanner, BallArrivesAtTheTargetWithTheWantedSpeed) {
  const Vector2D self{10.0, -4.0};
  const double body = 30.0;
  Vector2D ball = self + Vector2D::polar(0.6, body + 20.0), vel{};
  const Vector2D target{28.0, 3.0};
  const double end_speed = 0.8;
  const double dist = target.dist(ball);
  const double v0 = first_speed_for(kSp, dist, end_speed);
  auto plan = plan_kick(kSp, kType, ball - self, vel, {}, body, (target - ball).with_length(v0));
  ASSERT_TRUE(plan.one_step);
  apply_kick(plan.command, self, body, ball, vel);
  // Roll until the ball is as slow as wanted; it must then be next to the target.
  for (int i = 0; i < 200 && vel.length() > end_speed; ++i) {
    ball += vel;
    vel *= kSp.ball_decay;
  }
  EXPECT_LT(ball.dist(target), 1.0) << ball.x << "," << ball.y;
}

TEST(KickPlanner, FastCrossingBallNeedsTwoSteps) {
  const Vector2D self{0.0, 0.0};
  Vector2D ball{0.5, 0.3}, vel{0.0, 1.8};  // ball flying across the body
  auto first = plan_kick(kSp, kType, ball - self, vel, {}, 0.0, {0.0, -2.8});
  EXPECT_FALSE(first.one_step);
  apply_kick(first.command, self, 0.0, ball, vel);
  EXPECT_LT(ball.dist(self), kType.player_size + kSp.ball_size + kType.kickable_margin);
  auto second = plan_kick(kSp, kType, ball - self, vel, {}, 0.0, {0.0, -2.8});
  EXPECT_TRUE(second.one_step);
  apply_kick(second.command, self, 0.0, ball, vel);
  EXPECT_LT(vel.y, -2.3);  // after one step of decay
}

TEST(Intercept, RunCyclesMatchTheDashModel) {
  // From rest facing the target: accel 0.6 per dash, decay 0.4 -> 0.6, 0.84, 0.936, ... m per cycle.
  RunnerState r;
  r.pos = {0.0, 0.0};
  r.body = 0.0;
  double covered = 0.0, v = 0.0;
  int k = 0;
  while (covered < 10.0) {
    v += 0.6;
    covered += v;
    v *= 0.4;
    ++k;
  }
  EXPECT_EQ(cycles_to_reach(r, {10.0, 0.0}, 0.0, kType), k);
  // Facing away: turns first (at rest one turn covers 180 deg).
  r.body = 180.0;
  EXPECT_EQ(cycles_to_reach(r, {10.0, 0.0}, 0.0, kType), k + 1);
}

TEST(Intercept, EarliestReachableCycleAgainstARollingBall) {
  RunnerState r;
  r.pos = {0.0, 5.0};
  r.body = 0.0;
  const Vector2D ball{-5.0, 0.0}, vel{2.0, 0.0};
  const auto res = intercept(r, ball, vel, kSp, kType);
  ASSERT_TRUE(res.reachable);
  EXPECT_GT(res.cycle, 0);
  const double kickable = kType.player_size + kSp.ball_size + kType.kickable_margin - 0.15;
  const Vector2D at = predict_ball(ball, vel, kSp.ball_decay, res.cycle);
  EXPECT_LT(at.dist(res.point), 1e-9);
  EXPECT_LE(cycles_to_reach(r, at, kickable, kType), res.cycle);
  const Vector2D before = predict_ball(ball, vel, kSp.ball_decay, res.cycle - 1);
  EXPECT_GT(cycles_to_reach(r, before, kickable, kType), res.cycle - 1);
}

TEST(Intercept, BallPredictionFollowsTheDecay) {
  const Vector2D p = predict_ball({1.0, 2.0}, {1.0, 0.0}, 0.94, 3);
  EXPECT_NEAR(p.x, 1.0 + 1.0 + 0.94 + 0.94 * 0.94, 1e-12);
  EXPECT_NEAR(p.y, 2.0, 1e-12);
}

world::WorldModel world_at(Vector2D pos, double body, Vector2D vel = {}) {
  world::WorldModel wm;
  wm.on_init(world::SideId::Left, 7, rcss::PlayMode::PlayOn, "T", false);
  world::FullstatePercept fs;
  fs.play_mode = rcss::PlayMode::PlayOn;
  world::FullstatePlayer me;
  me.unum = 7;
  me.pos = pos;
  me.vel = vel;
  me.body = body;
  fs.players.push_back(me);
  fs.ball_pos = {40.0, 30.0};
  world::BodyPercept b;
  wm.update_body(b);
  wm.update_fullstate(fs);
  return wm;
}

TEST(GoToPoint, TurnsTowardAFarTargetThenDashes) {
  auto wm = world_at({0.0, 0.0}, 90.0);
  BodyCommand c = go_to_point(wm, {20.0, 0.0});
  ASSERT_EQ(c.kind, BodyCommand::Kind::Turn);
  EXPECT_NEAR(c.a, -90.0, 1e-9);
  auto facing = world_at({0.0, 0.0}, 0.0);
  c = go_to_point(facing, {20.0, 0.0});
  ASSERT_EQ(c.kind, BodyCommand::Kind::Dash);
  EXPECT_NEAR(c.a, 100.0, 1e-9);
}

TEST(GoToPoint, SmallSideStepUsesDashDirection) {
  auto wm = world_at({0.0, 0.0}, 0.0);
  BodyCommand c = go_to_point(wm, {0.0, 1.5});
  ASSERT_EQ(c.kind, BodyCommand::Kind::Dash);
  EXPECT_NEAR(c.b, 90.0, 1e-9);
  EXPECT_TRUE(go_to_point(wm, {0.2, 0.1}).is_none());
}

TEST(BodyCommand, FormatsAndClampsLikeTheServerExpects) {
  EXPECT_EQ(BodyCommand::dash(150.0, 270.0).to_string(), "(dash 100 -90)");
  EXPECT_EQ(BodyCommand::turn(-300.0).to_string(), "(turn -180)");
  EXPECT_EQ(BodyCommand::move({-10.5, 3.25}).to_string(), "(move -10.5 3.25)");
  CycleCommands cc;
  cc.body = BodyCommand::kick(55.5, 10.0);
  cc.turn_neck = 20.0;
  cc.done = true;
  EXPECT_EQ(cc.to_string(), "(kick 55.5 10)(turn_neck 20)(done)");
}

// The agent has no formatter of its own: every datagram it sends is fs_rcss's formatting of the typed commands,
// byte for byte, and reads back as the same commands.
TEST(BodyCommand, DatagramIsTheRcssFormattingOfTheTypedCommands) {
  EXPECT_EQ(BodyCommand::catch_ball(-120.0).to_string(), rcss::to_string(rcss::CatchCommand{-90.0}));
  EXPECT_EQ(BodyCommand::tackle(200.0).to_string(), rcss::to_string(rcss::TackleCommand{-160.0, std::nullopt}));
  EXPECT_EQ(BodyCommand::dash(80.0).to_string(), "(dash 80 0)");
  EXPECT_TRUE(BodyCommand::none().to_string().empty());
  CycleCommands cc;
  cc.body = BodyCommand::dash(80.0, -45.0);
  cc.turn_neck = -30.0;
  cc.change_view = "wide";
  cc.say = "abc";
  cc.done = true;
  const std::vector<rcss::PlayerCommand> typed{rcss::DashCommand{80.0, -45.0}, rcss::TurnNeckCommand{-30.0},
                                               rcss::ChangeViewCommand{rcss::ViewWidth::Wide, std::nullopt},
                                               rcss::SayCommand{"abc", true}, rcss::DoneCommand{}};
  EXPECT_EQ(cc.to_string(), rcss::to_string(typed));
  EXPECT_EQ(cc.to_string(), "(dash 80 -45)(turn_neck -30)(change_view wide)(say \"abc\")(done)");
  const auto back = rcss::parse_commands(cc.to_string());
  ASSERT_EQ(back.size(), typed.size());
  for (size_t i = 0; i < typed.size(); ++i) {
    ASSERT_TRUE(back[i].command.ok()) << back[i].text;
    EXPECT_EQ(*back[i].command, typed[i]) << back[i].text;
  }
}

// The name the player's trace writes (tools/timing.py matches it with the server's text log) is rcss's.
TEST(BodyCommand, NameIsTheServersCommandName) {
  EXPECT_EQ(BodyCommand::dash(80.0).name(), "dash");
  EXPECT_EQ(BodyCommand::turn(10.0).name(), "turn");
  EXPECT_EQ(BodyCommand::kick(50.0, 0.0).name(), "kick");
  EXPECT_EQ(BodyCommand::move({-10.0, 0.0}).name(), "move");
  EXPECT_EQ(BodyCommand::catch_ball(0.0).name(), "catch");
  EXPECT_EQ(BodyCommand::tackle(0.0).name(), "tackle");
  EXPECT_EQ(BodyCommand::tackle(0.0).name(), rcss::command_name(rcss::TackleCommand{0.0, std::nullopt}));
  EXPECT_TRUE(BodyCommand::none().name().empty());
}

}  // namespace
}  // namespace fs::agent

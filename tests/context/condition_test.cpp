#include "fs/context/condition.h"

#include <gtest/gtest.h>

namespace fs::context {
namespace {

using rcss::PlayMode;
using rcss::Side;

Condition parse(const std::string& text) {
  auto c = parse_condition_text(text, "when");
  EXPECT_TRUE(c.ok()) << c.error().message;
  return c.ok() ? *c : Condition::negate(Condition::always());
}

std::string condition_error(const std::string& text) {
  auto c = parse_condition_text(text, "when");
  return c.ok() ? "ok" : c.error().message;
}

GameState state(PlayMode m, Side side = Side::Left) {
  GameState s;
  s.play_mode = m;
  s.our_side = side;
  return s;
}

TEST(Condition, OursAndTheirsResolveByOurSide) {
  const Condition c = parse(R"({"playmode": ["kick_in_ours"]})");
  EXPECT_TRUE(c.holds(state(PlayMode::KickIn_Left, Side::Left)));
  EXPECT_FALSE(c.holds(state(PlayMode::KickIn_Right, Side::Left)));
  EXPECT_TRUE(c.holds(state(PlayMode::KickIn_Right, Side::Right)));
  EXPECT_FALSE(c.holds(state(PlayMode::KickIn_Left, Side::Right)));
  const Condition t = parse(R"({"playmode": ["corner_kick_theirs", "play_on"]})");
  EXPECT_TRUE(t.holds(state(PlayMode::CornerKick_Right, Side::Left)));
  EXPECT_TRUE(t.holds(state(PlayMode::CornerKick_Left, Side::Right)));
  EXPECT_TRUE(t.holds(state(PlayMode::PlayOn, Side::Right)));
  EXPECT_FALSE(t.holds(state(PlayMode::CornerKick_Left, Side::Left)));
  const Condition w = parse(R"({"playmode": ["goal_kick_l"]})");  // wire name: whatever our side
  EXPECT_TRUE(w.holds(state(PlayMode::GoalKick_Left, Side::Right)));
  EXPECT_TRUE(w.mentions_play_mode());
}

TEST(Condition, NumbersBooleansAndBallControl) {
  const Condition c =
      parse(R"({"all": [{"ball_x": {"gt": 10, "le": 30}}, {"ball_control": ["ours", "contested"]},
                                        {"not": {"broke_through": true}}]})");
  GameState s;
  s.ball = {20, 0};
  s.ball_control = BallControl::Ours;
  EXPECT_TRUE(c.holds(s));
  s.ball.x = 10;  // gt is strict
  EXPECT_FALSE(c.holds(s));
  s.ball.x = 30;  // le is inclusive
  EXPECT_TRUE(c.holds(s));
  s.ball_control = BallControl::Theirs;
  EXPECT_FALSE(c.holds(s));
  s.ball_control = BallControl::Contested;
  s.opponent_broke_through = true;
  EXPECT_FALSE(c.holds(s));
  EXPECT_FALSE(c.mentions_play_mode());

  const Condition any =
      parse(R"({"any": [{"score_diff": {"lt": 0}}, {"time": {"ge": 5000}}, {"ball_abs_y": {"gt": 20}}]})");
  GameState g;
  EXPECT_FALSE(any.holds(g));
  g.ball.y = -25;
  EXPECT_TRUE(any.holds(g));
  g.ball.y = 0;
  g.time = 5000;
  EXPECT_TRUE(any.holds(g));
  g.time = 0;
  g.score_diff = -1;
  EXPECT_TRUE(any.holds(g));
  EXPECT_TRUE(parse("true").holds(g));
  EXPECT_FALSE(parse("false").holds(g));
}

TEST(Condition, BallControlFromInterceptTimes) {
  EXPECT_EQ(ball_control_from_intercept(3, 8), BallControl::Ours);
  EXPECT_EQ(ball_control_from_intercept(8, 3), BallControl::Theirs);
  EXPECT_EQ(ball_control_from_intercept(4, 5), BallControl::Contested);
  EXPECT_EQ(ball_control_from_intercept(-1, 20), BallControl::Theirs);
  EXPECT_EQ(ball_control_from_intercept(-1, -1), BallControl::Contested);
}

TEST(Condition, ErrorsNameThePlace) {
  EXPECT_EQ(
      condition_error(R"({"playmode": ["kick_in_ourz"]})"),
      "when.playmode[0]: unknown play mode 'kick_in_ourz' (an rcssserver name such as play_on or kick_in_l, "
      "or one with _ours/_theirs for _l/_r)");
  EXPECT_EQ(condition_error(R"({"all": [{"ball_x": {"gt": 1}}, {"ball_x": {"gte": 1}}]})"),
            "when.all[1].ball_x: unknown comparison 'gte' (expected gt, ge, lt, le)");
  EXPECT_EQ(condition_error(R"({"ball_z": {"gt": 1}})"),
            "when: unknown condition 'ball_z' (expected one of all, any, not, playmode, ball_control, "
            "ball_x, ball_y, "
            "ball_abs_y, score_diff, time, broke_through)");
  EXPECT_EQ(
      condition_error(R"({"ball_x": {"gt": 1}, "ball_y": {"gt": 1}})"),
      "when: a condition must be true, false or an object with exactly one key (all, any, not, playmode, "
      "ball_control, ball_x, ball_y, ball_abs_y, score_diff, time, broke_through)");
  EXPECT_EQ(condition_error(R"({"any": []})"), "when.any: must be a non-empty array of conditions");
  EXPECT_EQ(condition_error(R"({"ball_control": ["mine"]})"),
            "when.ball_control[0]: unknown ball control \"mine\" (expected ours, theirs, contested)");
  EXPECT_EQ(condition_error(R"({"ball_x": {"gt": 5, "lt": 1}})"),
            "when.ball_x: empty range (lower bound above upper bound)");
  EXPECT_EQ(condition_error(R"({"ball_x": {"gt": "5"}})"), "when.ball_x.gt: must be a number");
  EXPECT_EQ(condition_error(R"({"broke_through": 1})"), "when.broke_through: must be true or false");
  EXPECT_EQ(condition_error(R"({"not": {"playmode": "play_on"}})"),
            "when.not.playmode: must be a non-empty array of play-mode names");
}

}  // namespace
}  // namespace fs::context

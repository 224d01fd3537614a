#include "fs/agent/team_voice.h"

#include <gtest/gtest.h>

#include <random>

namespace {

using fs::Vector2D;
using fs::agent::BallMessage;
using fs::agent::decode;
using fs::agent::encode;

TEST(TeamVoice, RoundTripWithinTheQuantisation) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> x(-55, 55), y(-37, 37), v(-2.9, 2.9);
  for (int i = 0; i < 1000; ++i) {
    const BallMessage m{{x(rng), y(rng)}, {v(rng), v(rng)}, {x(rng), y(rng)}};
    const std::string s = encode(m);
    ASSERT_EQ(s.size(), 10u);
    for (char c : s) ASSERT_TRUE(std::string_view("()\" ").find(c) == std::string_view::npos) << s;
    const auto d = decode(s);
    ASSERT_TRUE(d) << s;
    EXPECT_LE(std::abs(d->ball_pos.x - m.ball_pos.x), 0.05 + 1e-9);
    EXPECT_LE(std::abs(d->ball_pos.y - m.ball_pos.y), 0.05 + 1e-9);
    EXPECT_LE(std::abs(d->ball_vel.x - m.ball_vel.x), 0.025 + 1e-9);
    EXPECT_LE(std::abs(d->ball_vel.y - m.ball_vel.y), 0.025 + 1e-9);
    EXPECT_LE(std::abs(d->sender_pos.x - m.sender_pos.x), 0.25 + 1e-9);
    EXPECT_LE(std::abs(d->sender_pos.y - m.sender_pos.y), 0.25 + 1e-9);
  }
}

TEST(TeamVoice, ClampsValuesOffThePitch) {
  const auto d = decode(encode({{90.0, -60.0}, {5.0, -4.0}, {-80.0, 50.0}}));
  ASSERT_TRUE(d);
  EXPECT_DOUBLE_EQ(d->ball_pos.x, 57.5);
  EXPECT_DOUBLE_EQ(d->ball_pos.y, -39.0);
  EXPECT_NEAR(d->ball_vel.x, 3.0, 1e-9);
  EXPECT_NEAR(d->ball_vel.y, -3.0, 1e-9);
}

TEST(TeamVoice, RejectsWhatIsNotOurs) {
  EXPECT_FALSE(decode(""));
  EXPECT_FALSE(decode("hello"));
  EXPECT_FALSE(decode("x123456789"));        // wrong head
  EXPECT_FALSE(decode("b12345 789"));        // a space is not in the alphabet
  EXPECT_FALSE(decode("b__________"));       // 11 characters
  EXPECT_FALSE(decode("b______aaa"));        // ball value beyond its range
}

// A heard ball refreshes an old estimate (one step on, age 1) and leaves a fresh one alone.
TEST(TeamVoice, HeardBallReplacesOnlyOlderEstimates) {
  fs::world::WorldModel wm;
  wm.on_init(fs::world::SideId::Left, 5, fs::rcss::PlayMode::PlayOn, "T", false);
  fs::agent::apply(wm, 7, {{10.0, 5.0}, {1.0, 0.0}, {8.0, 4.0}});
  ASSERT_TRUE(wm.ball().pos);
  EXPECT_NEAR(wm.ball().pos->x, 11.0, 1e-9);
  EXPECT_EQ(wm.ball().pos_count, 1);
  EXPECT_NEAR(wm.ball().vel.x, 0.94, 1e-9);
  ASSERT_TRUE(wm.teammates()[7].pos);
  EXPECT_NEAR(wm.teammates()[7].pos->x, 8.0, 1e-9);
  // Our own estimate is now as fresh as anything heard: a second message is ignored.
  fs::agent::apply(wm, 8, {{-20.0, 0.0}, {0.0, 0.0}, {-21.0, 0.0}});
  EXPECT_NEAR(wm.ball().pos->x, 11.0, 1e-9);
  // A message about ourselves does not move us.
  fs::agent::apply(wm, 5, {{-20.0, 0.0}, {0.0, 0.0}, {-21.0, 0.0}});
  EXPECT_FALSE(wm.teammates()[5].pos && wm.teammates()[5].pos->x == -21.0);
}

TEST(TeamVoice, NobodySpeaksWithoutSeeingTheBall) {
  fs::world::WorldModel wm;
  wm.on_init(fs::world::SideId::Left, 5, fs::rcss::PlayMode::PlayOn, "T", false);
  EXPECT_FALSE(fs::agent::compose(wm));
}

}  // namespace

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

#include "fs/scenario/goalie_shots.h"

namespace fs::scenario {
namespace {

int shots_from_env() {
  const char* s = std::getenv("FS_GOALIE_SHOTS");
  return s ? std::max(1, std::atoi(s)) : 150;
}

// The figure of docs/modules/agent.md: share of random shots saved, new goalie vs the previous one, same shots.
// FS_GOALIE_SHOTS=N build/bin/scenario_goalie_test prints it for N shots.
TEST(GoalieShots, TheGoalieSavesMoreShotsThanThePreviousOneWithoutBackPasses) {
  GoalieShotOptions o;
  o.shots = shots_from_env();
  o.seed = 11;
  auto now = run_goalie_shots(o);
  ASSERT_TRUE(now.ok()) << now.error().message;
  o.goalie.legacy = true;
  auto before = run_goalie_shots(o);
  ASSERT_TRUE(before.ok()) << before.error().message;
  std::printf("goalie shots (%d, seed 11): saved %.1f %% (caught %d, goals %d) vs previous goalie %.1f %% "
              "(caught %d, goals %d)\n",
              now->shots, 100.0 * now->saved_share(), now->caught, now->goals, 100.0 * before->saved_share(),
              before->caught, before->goals);
  EXPECT_EQ(now->back_passes, 0);
  EXPECT_GT(now->saved_share(), before->saved_share());
  EXPECT_GE(now->saved_share(), 0.5);
}

// The shots seen against helios-base: close, one cycle after a pass, where the goalie is latest. The goalie
// saves far fewer of them than of the settled shots (same goalie, same count), and gives away no back pass.
TEST(GoalieShots, AfterAPassWhereTheGoalieIsLatestIsHarderThanASettledShot) {
  GoalieShotOptions o;
  o.shots = shots_from_env();
  o.seed = 13;
  auto settled = run_goalie_shots(o);
  ASSERT_TRUE(settled.ok()) << settled.error().message;
  o.after_pass = true;
  auto now = run_goalie_shots(o);
  ASSERT_TRUE(now.ok()) << now.error().message;
  std::printf("goalie shots after a pass (%d, seed 13): saved %.1f %% (caught %d, goals %d); settled shots "
              "%.1f %%\n", now->shots, 100.0 * now->saved_share(), now->caught, now->goals,
              100.0 * settled->saved_share());
  EXPECT_EQ(now->back_passes, 0);
  EXPECT_LT(now->saved_share(), settled->saved_share() - 0.2);
  EXPECT_GE(now->saved_share(), 0.2);
}

// A teammate's back pass: the previous goalie catches it (back_pass_l on the engine's referee, rcssserver's
// CatchRef rule), the new one clears it and never gives one away.
TEST(GoalieShots, TheGoalieDoesNotCatchATeammatesBackPass) {
  GoalieShotOptions o;
  o.shots = 40;
  o.seed = 5;
  auto now = run_back_passes(o);
  ASSERT_TRUE(now.ok()) << now.error().message;
  o.goalie.legacy = true;
  auto before = run_back_passes(o);
  ASSERT_TRUE(before.ok()) << before.error().message;
  std::printf("back passes (40 passes from a teammate, seed 5): %d back_pass calls (own goals %d) vs previous "
              "goalie %d (own goals %d)\n", now->back_passes, now->goals, before->back_passes, before->goals);
  EXPECT_EQ(now->back_passes, 0);
  EXPECT_GT(before->back_passes, 10);
}

}  // namespace
}  // namespace fs::scenario

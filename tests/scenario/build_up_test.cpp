#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

#include "fs/scenario/build_up.h"

namespace fs::scenario {
namespace {

int trials_from_env() {
  const char* s = std::getenv("FS_BUILD_UP_TRIALS");
  return s ? std::max(1, std::atoi(s)) : 60;
}

// The figure of docs/modules/scenario.md: FS_BUILD_UP_TRIALS=N build/bin/scenario_build_up_test prints it.
// Every trial ends in exactly one outcome, and the pressure is real: some build-ups escape, some are lost.
TEST(BuildUp, EveryTrialHasOneOutcomeAndBothHappen) {
  BuildUpOptions o;
  o.trials = trials_from_env();
  o.seed = 3;
  auto r = run_build_up(o);
  ASSERT_TRUE(r.ok()) << r.error().message;
  std::printf("%s\n", r->summary().c_str());
  EXPECT_EQ(r->trials, o.trials);
  EXPECT_EQ(r->escaped + r->lost + r->out + r->undecided, r->trials);
  EXPECT_GT(r->escaped, 0);
  EXPECT_GT(r->lost, 0);
  EXPECT_LE(r->goals_after_loss, r->lost);
  EXPECT_LE(r->lost_at_feet, r->lost);
}

TEST(BuildUp, BadOpponentCountIsAnError) {
  BuildUpOptions o;
  o.opponents = 0;
  auto r = run_build_up(o);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("opponents"), std::string::npos);
}

}  // namespace
}  // namespace fs::scenario

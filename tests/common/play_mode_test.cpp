#include "fs/rcss/play_mode.h"

#include <gtest/gtest.h>

namespace fs::rcss {
namespace {

TEST(PlayMode, EveryNameRoundTrips) {
  for (int i = 1; i < static_cast<int>(PlayMode::MAX); ++i) {
    const auto mode = static_cast<PlayMode>(i);
    ASSERT_EQ(play_mode_from_string(to_string(mode)), mode) << to_string(mode);
  }
}

TEST(PlayMode, UnknownNameIsRejected) {
  EXPECT_FALSE(play_mode_from_string("kick_off_x").has_value());
  EXPECT_FALSE(play_mode_from_string("").has_value());
  EXPECT_EQ(to_string(PlayMode::Illegal_Defense_Right), "illegal_defense_r");
}

}  // namespace
}  // namespace fs::rcss

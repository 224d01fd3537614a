#include "fs/agent/attack_line.h"

#include <gtest/gtest.h>

namespace fs::agent {
namespace {

// A 4-4-2 with the ball at (5, 0): forwards (10, 11) at x 12, midfielder 8 at 10, the rest behind.
Targets shape() {
  Targets t{};
  t[0] = {-50, 0};
  for (int r = 2; r <= 5; ++r) t[static_cast<std::size_t>(r - 1)] = {-10.0, -15.0 + 10.0 * (r - 2)};
  for (int r = 6; r <= 9; ++r) t[static_cast<std::size_t>(r - 1)] = {2.0 + r - 6, -15.0 + 10.0 * (r - 6)};
  t[9] = {12, -5};
  t[10] = {12, 5};
  t[7] = {10, 5};
  return t;
}

TEST(AttackLine, TheMostAdvancedRolesGoUpToTheOffsideLine) {
  const Targets t = shape();
  const Vector2D ball{5, 0};
  EXPECT_DOUBLE_EQ(attack_line_target(t, 10, 20.0, ball).x, 19.0);
  EXPECT_DOUBLE_EQ(attack_line_target(t, 11, 20.0, ball).x, 19.0);
  EXPECT_DOUBLE_EQ(attack_line_target(t, 8, 20.0, ball).x, 19.0);
  EXPECT_DOUBLE_EQ(attack_line_target(t, 10, 20.0, ball).y, -5.0);  // only x moves
}

TEST(AttackLine, OtherRolesAndTheGoalieKeepTheirTargets) {
  const Targets t = shape();
  const Vector2D ball{5, 0};
  for (int r : {1, 2, 5, 6, 7, 9}) {
    EXPECT_EQ(attack_line_target(t, r, 20.0, ball).x, t[static_cast<std::size_t>(r - 1)].x) << "role " << r;
  }
  AttackLineOptions two;
  two.forwards = 2;
  EXPECT_EQ(attack_line_target(t, 8, 20.0, ball, two).x, 10.0);
}

TEST(AttackLine, NeverBackNorFarAheadOfTheBall) {
  const Targets t = shape();
  // A line behind the forwards' targets leaves them where they are.
  EXPECT_EQ(attack_line_target(t, 10, 8.0, {0, 0}).x, 12.0);
  // A line far ahead of a ball in our half: at most max_ahead_of_ball in front of the ball.
  EXPECT_DOUBLE_EQ(attack_line_target(t, 10, 40.0, {-20, 0}).x, 12.0);
  EXPECT_DOUBLE_EQ(attack_line_target(t, 10, 40.0, {-5, 0}).x, 25.0);
}

}  // namespace
}  // namespace fs::agent

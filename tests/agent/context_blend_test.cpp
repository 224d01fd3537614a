#include "fs/agent/context_blend.h"

#include <gtest/gtest.h>

namespace fs::agent {
namespace {

Targets all_at(Vector2D p) {
  Targets t;
  t.fill(p);
  return t;
}

TEST(ContextBlend, SwitchStartsAtLastTargetsAndReachesTheNewOnesInTheGivenCycles) {
  ContextBlend blend(4);
  const Targets normal = all_at({-10.0, 0.0}), attack = all_at({10.0, 4.0});
  EXPECT_EQ(blend.apply(100, true, "normal", normal)[3], normal[3]);
  EXPECT_EQ(blend.apply(101, true, "normal", normal)[3], normal[3]);
  // The switch cycle keeps last cycle's targets; then equal steps of 1/4 of the difference.
  EXPECT_EQ(blend.apply(102, true, "attack", attack)[3], normal[3]);
  const Vector2D step = (attack[3] - normal[3]) * 0.25;
  for (int k = 1; k < 4; ++k) {
    const Vector2D got = blend.apply(102 + k, true, "attack", attack)[3];
    EXPECT_NEAR(got.dist(normal[3] + step * k), 0.0, 1e-12) << "cycle +" << k;
  }
  EXPECT_EQ(blend.apply(106, true, "attack", attack)[3], attack[3]);
  EXPECT_EQ(blend.apply(107, true, "attack", attack)[3], attack[3]);
}

TEST(ContextBlend, TargetsStayContinuousThroughASwitchBack) {
  ContextBlend blend(10);
  const Targets a = all_at({0.0, 0.0}), b = all_at({20.0, 0.0});
  blend.apply(1, true, "a", a);
  Vector2D last = a[0];
  // a -> b, after 3 cycles back to a, after 2 more to b again: no step longer than 1/10 of the distance.
  const char* ctx[] = {"b", "b", "b", "a", "a", "b", "b", "b", "b", "b", "b", "b", "b", "b", "b", "b", "b", "b"};
  int cycle = 2;
  for (const char* c : ctx) {
    const Vector2D p = blend.apply(cycle++, true, c, std::string(c) == "a" ? a : b)[0];
    EXPECT_LE(p.dist(last), 2.0 + 1e-9) << "cycle " << cycle;
    last = p;
  }
  EXPECT_LT(last.dist(b[0]), 1e-9);
}

TEST(ContextBlend, OutsidePlayOnAndWhenOffTargetsPassUnchanged) {
  const Targets set_play = all_at({-30.0, 20.0}), normal = all_at({0.0, 0.0});
  ContextBlend blend(10);
  EXPECT_EQ(blend.apply(1, false, "kick_in_theirs", set_play)[0], set_play[0]);
  // First play-on cycle after a set play: the new context's own targets (the set play's are not carried over).
  EXPECT_EQ(blend.apply(2, true, "normal", normal)[0], normal[0]);
  ContextBlend off(0);
  off.apply(1, true, "normal", normal);
  EXPECT_EQ(off.apply(2, true, "attack", set_play)[0], set_play[0]);
}

}  // namespace
}  // namespace fs::agent

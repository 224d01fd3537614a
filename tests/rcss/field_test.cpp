#include "fs/rcss/field.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace fs::rcss {
namespace {

TEST(Field, LandmarksAreUniqueAndMirrorSymmetric) {
  std::set<std::string_view> names;
  for (const Landmark& l : kLandmarks) names.insert(l.name);
  EXPECT_EQ(names.size(), 55u);
  // Every landmark's mirror image across the x axis (t <-> b) and the y axis (l <-> r) is a landmark too.
  auto swap = [](std::string s, char a, char b) {
    for (std::size_t i = 2; i < s.size(); ++i) {
      if (s[i] == a && (i + 1 == s.size() || s[i + 1] == ' ') && s[i - 1] == ' ') s[i] = b;
      else if (s[i] == b && (i + 1 == s.size() || s[i + 1] == ' ') && s[i - 1] == ' ') s[i] = a;
    }
    return s;
  };
  for (const Landmark& l : kLandmarks) {
    const std::string n(l.name);
    auto tb = landmark_index(swap(n, 't', 'b'));
    ASSERT_TRUE(tb.has_value()) << n;
    EXPECT_EQ(kLandmarks[*tb].pos, Vector2D(l.pos.x, -l.pos.y)) << n;
    auto lr = landmark_index(swap(n, 'l', 'r'));
    ASSERT_TRUE(lr.has_value()) << n;
    EXPECT_EQ(kLandmarks[*lr].pos, Vector2D(-l.pos.x, l.pos.y)) << n;
  }
}

TEST(Field, KnownPositions) {
  auto pos = [](std::string_view n) { return kLandmarks[landmark_index(n).value()].pos; };
  EXPECT_EQ(pos("f c"), Vector2D(0, 0));
  EXPECT_EQ(pos("g l"), Vector2D(-52.5, 0));
  EXPECT_EQ(pos("f g r b"), Vector2D(52.5, 7.01));
  EXPECT_EQ(pos("f p l t"), Vector2D(-36, -20.16));
  EXPECT_EQ(pos("f t l 30"), Vector2D(-30, -39));
  EXPECT_EQ(pos("f r b 20"), Vector2D(57.5, 20));
  EXPECT_EQ(pos("f b 0"), Vector2D(0, 39));
  EXPECT_FALSE(landmark_index("f x").has_value());
  EXPECT_FALSE(landmark_index("f  c").has_value());
  EXPECT_EQ(line_from_string("t"), LineId::Top);
  EXPECT_EQ(line_name(LineId::Bottom), "b");
}

TEST(Field, AreaPredicates) {
  EXPECT_TRUE(in_pitch({52.5, -34}));
  EXPECT_FALSE(in_pitch({52.6, 0}));
  EXPECT_TRUE(in_penalty_area({-40, 10}, true));
  EXPECT_FALSE(in_penalty_area({-40, 10}, false));
  EXPECT_TRUE(in_penalty_area({36, -20.16}, false));
  EXPECT_FALSE(in_penalty_area({35.9, 0}, false));
  EXPECT_DOUBLE_EQ(kPenaltyAreaWidth / 2, 20.16);
  EXPECT_DOUBLE_EQ(kGoalWidth / 2, 7.01);
}

}  // namespace
}  // namespace fs::rcss

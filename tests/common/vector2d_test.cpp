#include "fs/common/vector2d.h"

#include <gtest/gtest.h>

namespace fs {
namespace {

TEST(Vector2D, PolarRoundTripsThroughLengthAndDirection) {
  const Vector2D v = Vector2D::polar(3.5, -120.0);
  EXPECT_NEAR(v.length(), 3.5, 1e-12);
  EXPECT_NEAR(v.dir_deg(), -120.0, 1e-12);
}

TEST(Vector2D, RotatedByNinetyDegreesTurnsXIntoY) {
  const Vector2D v = Vector2D{2.0, 0.0}.rotated(90.0);
  EXPECT_NEAR(v.x, 0.0, 1e-12);
  EXPECT_NEAR(v.y, 2.0, 1e-12);
}

TEST(Vector2D, WithLengthKeepsZeroVectorZero) {
  EXPECT_EQ(Vector2D{}.with_length(5.0), Vector2D{});
  EXPECT_NEAR(Vector2D(3.0, 4.0).with_length(10.0).x, 6.0, 1e-12);
}

TEST(NormalizeDeg, MapsIntoHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(normalize_deg(190.0), -170.0);
  EXPECT_DOUBLE_EQ(normalize_deg(-180.0), 180.0);
  EXPECT_DOUBLE_EQ(normalize_deg(540.0), 180.0);
  EXPECT_DOUBLE_EQ(normalize_deg(-725.0), -5.0);
}

}  // namespace
}  // namespace fs

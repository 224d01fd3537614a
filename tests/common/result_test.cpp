#include "fs/common/result.h"

#include <gtest/gtest.h>

namespace fs {
namespace {

Result<int> parse_digit(char c) {
  if (c < '0' || c > '9') return Error{"not a digit", 0};
  return c - '0';
}

TEST(Result, HoldsValueOrError) {
  auto good = parse_digit('7');
  ASSERT_TRUE(good.ok());
  EXPECT_EQ(*good, 7);
  auto bad = parse_digit('x');
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().to_string(), "not a digit (at byte 0)");
}

TEST(ResultDeathTest, ValueOfErrorAborts) {
  auto bad = parse_digit('x');
  EXPECT_DEATH((void)bad.value(), "FS_DEMAND failed");
}

}  // namespace
}  // namespace fs

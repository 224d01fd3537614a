#include "fs/server/log_names.h"

#include <gtest/gtest.h>

namespace fs::server {
namespace {

std::tm when() {
  std::tm t{};
  t.tm_year = 2026 - 1900;
  t.tm_mon = 11;
  t.tm_mday = 14;
  t.tm_hour = 4;
  t.tm_min = 30;
  t.tm_sec = 5;
  return t;
}

TEST(LogNames, DatedNameLikeRcssserver) {
  EXPECT_EQ(final_log_name(false, "rcssserver", true, "%Y%m%d%H%M%S-", when(), "BenchL", 1, "BenchR", 0, ".rcg"),
            "20261214043005-BenchL_1-vs-BenchR_0.rcg");
}

TEST(LogNames, UndatedAndMissingTeam) {
  EXPECT_EQ(final_log_name(false, "x", false, "%Y", when(), "Solo", 2, "", 0, ".rcl"), "Solo_2-vs-null_0.rcl");
}

TEST(LogNames, FixedNameWins) {
  EXPECT_EQ(final_log_name(true, "match", true, "%Y", when(), "A", 0, "B", 0, ".rcg"), "match.rcg");
}

TEST(LogNames, JoinPath) {
  EXPECT_EQ(join_path("", "a.rcg"), "a.rcg");
  EXPECT_EQ(join_path("./", "a.rcg"), "./a.rcg");
  EXPECT_EQ(join_path("/tmp/logs", "a.rcg"), "/tmp/logs/a.rcg");
}

}  // namespace
}  // namespace fs::server

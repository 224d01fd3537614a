// A regression match with contexts and marking on: the shipped learned formations, formations/contexts.json and
// formations/mark_weights.json (fs_player's defaults for --formations formations) against fs_scenario's scripted
// attack (which keeps the ball in our half, so the defense and mark contexts come up), every one of our players
// perceiving only through the engine's see/sense_body messages. Asserts that the mark context is entered and
// that players mark in it. (Against SBSP the mark context is entered for a few cycles per full match at most.)
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "fs/scenario/seeing_match.h"

namespace fs::scenario {
namespace {

std::string formations_dir() {
  const char* data = std::getenv("FS_TEST_DATA");  // <source>/tests/data
  return data ? (std::filesystem::path(data) / ".." / ".." / "formations").lexically_normal().string() : "";
}

TEST(SeeingMatch, LearnedTeamWithContextsMarksInTheMarkContext) {
  const std::string dir = formations_dir();
  if (dir.empty() || !std::filesystem::exists(std::filesystem::path(dir) / "contexts.json"))
    GTEST_SKIP() << "formations/contexts.json not found (FS_TEST_DATA unset)";
  SeeingMatchOptions o;
  o.seed = 2;
  o.half_time_s = 30;
  o.left.formation = "learned";
  o.left.formations_dir = dir;
  o.right_scripted_attack = true;
  auto r = play_seeing_match(o);
  ASSERT_TRUE(r.ok()) << r.error().message;
  std::printf("learned+contexts+marking vs scripted attack (seed 2, 2 x 300 cycles, see-based): %d - %d; player-cycles per "
              "context:", r->goals_l, r->goals_r);
  for (const auto& [k, v] : r->context_cycles_l) std::printf(" %s %ld", k.c_str(), v);
  std::printf("; player-cycles with a mark %ld\n", r->mark_rows_l);
  EXPECT_TRUE(r->time_over);
  EXPECT_GT(r->context_cycles_l.size(), 2u) << "the context machine should visit several contexts";
  ASSERT_TRUE(r->context_cycles_l.count("mark")) << "the mark context was never entered";
  EXPECT_GT(r->mark_rows_l, 0) << "nobody marked in the mark context";
  ASSERT_TRUE(r->agreement_l.count("mark"));
  EXPECT_GT(r->agreement_l.at("mark").mark_cycles, 0);
}

}  // namespace
}  // namespace fs::scenario

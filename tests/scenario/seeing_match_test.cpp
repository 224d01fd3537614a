// A regression match with contexts and marking on: the shipped learned formations and formations/mark_weights.json
// with formations/contexts-mark-wide.json (the shipped contexts with a wider mark context, see
// docs/modules/assign.md) against fs_scenario's scripted attack (which keeps the ball in our half), every one of
// our players perceiving only through the engine's see/sense_body messages. Asserts that the games reach
// time_over, that the context machine visits several contexts including mark and that players mark opponents,
// within a few seeded games. (With the shipped contexts.json the mark context is entered for a few cycles per
// full match at most, too rarely for a test: whether a 2 x 300-cycle game reaches it moved with every retraining.)
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <filesystem>

#include "fs/scenario/seeing_match.h"

namespace fs::scenario {
namespace {

std::string formations_dir() {
  const char* data = std::getenv("FS_TEST_DATA");  // <source>/tests/data
  return data ? (std::filesystem::path(data) / ".." / ".." / "formations").lexically_normal().string() : "";
}

TEST(SeeingMatch, LearnedTeamWithContextsEntersTheMarkContextAndMarks) {
  const std::string dir = formations_dir();
  const std::filesystem::path contexts = std::filesystem::path(dir) / "contexts-mark-wide.json";
  if (dir.empty() || !std::filesystem::exists(contexts))
    GTEST_SKIP() << "formations/contexts-mark-wide.json not found (FS_TEST_DATA unset)";
  // Short matches (seeds 1, 2, ...) until players have marked, at most kMaxSeeds.
  constexpr std::uint64_t kMaxSeeds = 12;
  long mark_context = 0, marking = 0, mark_cycles = 0;
  std::size_t contexts_seen = 0;
  for (std::uint64_t seed = 1; seed <= kMaxSeeds && marking == 0; ++seed) {
    SeeingMatchOptions o;
    o.seed = seed;
    o.half_time_s = 30;
    o.left.formation = "learned";
    o.left.formations_dir = dir;
    o.left.contexts_file = contexts.string();
    o.right_scripted_attack = true;
    auto r = play_seeing_match(o);
    ASSERT_TRUE(r.ok()) << r.error().message;
    std::printf("learned+contexts+marking vs scripted attack (seed %llu, 2 x 300 cycles, see-based): %d - %d; "
                "player-cycles per context:", static_cast<unsigned long long>(seed), r->goals_l, r->goals_r);
    for (const auto& [k, v] : r->context_cycles_l) std::printf(" %s %ld", k.c_str(), v);
    std::printf("; player-cycles with a mark %ld\n", r->mark_rows_l);
    EXPECT_TRUE(r->time_over);
    contexts_seen = std::max(contexts_seen, r->context_cycles_l.size());
    if (r->context_cycles_l.count("mark")) mark_context += r->context_cycles_l.at("mark");
    marking += r->mark_rows_l;
    for (const auto& [k, c] : r->agreement_l) mark_cycles += c.mark_cycles;
  }
  EXPECT_GT(contexts_seen, 2u) << "the context machine should visit several contexts";
  EXPECT_GT(mark_context, 0) << "the mark context was never entered in " << kMaxSeeds << " games";
  EXPECT_GT(marking, 0) << "nobody marked an opponent in " << kMaxSeeds << " games";
  std::printf("mark context %ld player-cycles, marking %ld player-cycles, cycles with some plan marking %ld\n",
              mark_context, marking, mark_cycles);
}

}  // namespace
}  // namespace fs::scenario

// A regression match with contexts and marking on: the shipped learned formations, formations/contexts.json and
// formations/mark_weights.json (fs_player's defaults for --formations formations) against fs_scenario's scripted
// attack (which keeps the ball in our half, so the defense and mark contexts come up), every one of our players
// perceiving only through the engine's see/sense_body messages. Asserts that both games reach time_over and that
// the context machine visits several contexts including mark (within a few seeded games). (Against SBSP the mark context is entered for a few
// cycles per full match at most.)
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

TEST(SeeingMatch, LearnedTeamWithContextsEntersTheMarkContext) {
  const std::string dir = formations_dir();
  if (dir.empty() || !std::filesystem::exists(std::filesystem::path(dir) / "contexts.json"))
    GTEST_SKIP() << "formations/contexts.json not found (FS_TEST_DATA unset)";
  // Short matches (seeds 1, 2, ...) until one reaches the mark context, at most kMaxSeeds: whether one
  // 2 x 300-cycle game does depends on the seed and on the shipped weights (retraining moves it).
  constexpr std::uint64_t kMaxSeeds = 8;
  long mark_context = 0, marking = 0, mark_cycles = 0;
  std::size_t contexts = 0;
  for (std::uint64_t seed = 1; seed <= kMaxSeeds && mark_context == 0; ++seed) {
    SeeingMatchOptions o;
    o.seed = seed;
    o.half_time_s = 30;
    o.left.formation = "learned";
    o.left.formations_dir = dir;
    o.right_scripted_attack = true;
    auto r = play_seeing_match(o);
    ASSERT_TRUE(r.ok()) << r.error().message;
    std::printf("learned+contexts+marking vs scripted attack (seed %llu, 2 x 300 cycles, see-based): %d - %d; "
                "player-cycles per context:", static_cast<unsigned long long>(seed), r->goals_l, r->goals_r);
    for (const auto& [k, v] : r->context_cycles_l) std::printf(" %s %ld", k.c_str(), v);
    std::printf("; player-cycles with a mark %ld\n", r->mark_rows_l);
    EXPECT_TRUE(r->time_over);
    contexts = std::max(contexts, r->context_cycles_l.size());
    if (r->context_cycles_l.count("mark")) mark_context += r->context_cycles_l.at("mark");
    marking += r->mark_rows_l;
    for (const auto& [k, c] : r->agreement_l) mark_cycles += c.mark_cycles;
  }
  EXPECT_GT(contexts, 2u) << "the context machine should visit several contexts";
  EXPECT_GT(mark_context, 0) << "the mark context was never entered in " << kMaxSeeds << " games";
  // Not asserted: in these games the mark context lasts ~1 cycle per player and nobody gets a mark of its own
  // (0 player-cycles); that marking happens through the player's code path is asserted on the engine marking
  // scenarios (engine_marking_test.cpp), where the mark context is forced.
  std::printf("mark context %ld player-cycles, marking %ld player-cycles, cycles with some plan marking %ld\n",
              mark_context, marking, mark_cycles);
}

}  // namespace
}  // namespace fs::scenario

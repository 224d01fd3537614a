// Whole matches in-process (short halves to stay fast).
#include <gtest/gtest.h>

#include <filesystem>

#include "fs/sim/match.h"
#include "fs/rcss/rcg_reader.h"

namespace fs::sim {
namespace {

rcss::ServerParam short_halves() {
  rcss::ServerParam sp;
  sp.half_time = 20;  // 200 cycles per half
  sp.nr_normal_halfs = 2;
  sp.nr_extra_halfs = 0;
  return sp;
}

TEST(SimMatch, ScriptedTeamsPlayTwoHalvesToTimeOver) {
  MatchOptions o;
  o.seed = 5;
  Result<MatchResult> r = run_match(short_halves(), o, make_chase_agent(), make_chase_agent());
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->final_mode, PlayMode::TimeOver);
  EXPECT_EQ(r->time, 400);
  EXPECT_GT(r->cycles, 400);  // before_kick_off and stoppage cycles come on top
}

TEST(SimMatch, SameSeedSameMatchAndVisionDoesNotChangeThePhysics) {
  auto final_state = [](std::uint64_t seed, bool sensors) {
    MatchOptions o;
    o.seed = seed;
    o.sensors = sensors;
    o.max_cycles = 300;
    auto m = Match::create(short_halves(), o, make_chase_agent(), make_chase_agent());
    EXPECT_TRUE(m.ok());
    while ((*m)->step()) {
    }
    const Engine& e = (*m)->engine();
    std::vector<double> v{e.ball().pos.x, e.ball().pos.y, double(e.score(Side::Left)), double(e.score(Side::Right))};
    for (const PlayerState& p : e.players()) v.push_back(p.pos.x + 1000 * p.pos.y);
    return v;
  };
  EXPECT_EQ(final_state(11, false), final_state(11, false));
  EXPECT_EQ(final_state(11, false), final_state(11, true));
  EXPECT_NE(final_state(11, false), final_state(12, false));
}

TEST(SimMatch, NoisyAgentsGetSenseBodyEveryCycleAndSeeEverySecond) {
  MatchOptions o;
  o.players_l = 2;
  o.players_r = 1;
  o.sensors = true;
  o.max_cycles = 40;
  int sense = 0, sees = 0, referee = 0;
  Agent probe = [&](const AgentView& v, std::vector<Command>& out) {
    if (v.side != Side::Left || v.unum != 2) return;
    ASSERT_NE(v.sense_body, nullptr);
    ++sense;
    if (v.see) ++sees;
    for (const rcss::Hear& h : v.hear)
      if (h.sender == rcss::Hear::Sender::Referee) ++referee;
    out.push_back(cmd::Turn{10});
  };
  Result<MatchResult> r = run_match(short_halves(), o, probe, make_chase_agent());
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(sense, 40);
  EXPECT_EQ(sees, 20);
  EXPECT_GE(referee, 1);  // kick_off_l at least
}

TEST(SimMatch, WritesReadableLogs) {
  const auto dir = std::filesystem::temp_directory_path() / ("fs_sim_match_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  MatchOptions o;
  o.max_cycles = 120;
  o.rcg_path = (dir / "m.rcg").string();
  o.trace_path = (dir / "m.csv").string();
  Result<MatchResult> r = run_match(short_halves(), o, make_chase_agent(), make_chase_agent());
  ASSERT_TRUE(r.ok()) << r.error().message;
  Result<rcss::RcgLog> log = rcss::read_rcg_file(o.rcg_path);
  ASSERT_TRUE(log.ok()) << log.error().message;
  EXPECT_EQ(log->player_types.size(), 1u);
  EXPECT_TRUE(rcss::ServerParam::parse(log->server_param).ok());
  EXPECT_EQ(log->team_l, "Left");
  EXPECT_FALSE(log->shows.empty());
  EXPECT_EQ(log->shows.back().players.size(), 22u);
  EXPECT_TRUE(std::filesystem::exists(o.trace_path));
  std::filesystem::remove_all(dir);
}

TEST(SimMatch, InvalidOptionsAreRejectedWithTheFieldName) {
  MatchOptions o;
  o.team_l = "bad name!";
  Result<MatchResult> r = run_match(short_halves(), o, make_chase_agent(), make_chase_agent());
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("team_l"), std::string::npos);
  o = MatchOptions{};
  o.players_r = 12;
  EXPECT_FALSE(run_match(short_halves(), o, make_chase_agent(), make_chase_agent()).ok());
}

}  // namespace
}  // namespace fs::sim

// The .rcg reader: a captured rcssserver 19 log, every player field, ULG4's in-show state, gzip, bad input.
#include "fs/rcss/rcg_reader.h"

#include <gtest/gtest.h>

#include <zlib.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs::rcss {
namespace {

std::string fixture_path(const std::string& rel) {
  const char* d = std::getenv("FS_TEST_DATA");
  return std::string(d ? d : "tests/data") + "/" + rel;
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("fs_rcg_reader_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

TEST(RcgReader, ReadsAnRcssserver19Log) {
  Result<RcgLog> log = read_rcg_file(fixture_path("sim/rcssserver19_excerpt.rcg"));
  ASSERT_TRUE(log.ok()) << log.error().message;
  EXPECT_EQ(log->version, 6);
  ASSERT_EQ(log->shows.size(), 2u);
  const RcgShow& s = log->shows[1];
  EXPECT_EQ(s.time, 9);
  EXPECT_EQ(s.play_mode, PlayMode::PlayOn);
  EXPECT_NEAR(s.ball_pos.x, 1.5171, 1e-12);
  ASSERT_EQ(s.players.size(), 22u);
  EXPECT_EQ(s.players[0].state, 0x9u);  // goalie, standing
  EXPECT_NEAR(s.players[0].neck, 30.0, 1e-12);
  EXPECT_EQ(s.players[1].state, 0x3u);  // kicking
  ASSERT_TRUE(s.players[1].stamina.has_value());
  EXPECT_NEAR(*s.players[1].stamina, 7807.44, 1e-9);
  ASSERT_TRUE(s.players[1].capacity.has_value());
  EXPECT_NEAR(*s.players[1].capacity, 130233, 1e-9);
  EXPECT_EQ(s.players[1].counts.size(), 12u);
  EXPECT_EQ(s.players[2].state, 0u);
  EXPECT_EQ(s.players[11].side, Side::Right);
  EXPECT_NEAR(s.players[11].body, 178.222, 1e-9);
  EXPECT_EQ(log->play_modes.back().second, PlayMode::TimeOver);
  EXPECT_EQ(log->team_r, "OtherTeam");
  ASSERT_EQ(log->teams.size(), 2u);  // BenchL/BenchR at 1, renamed at 200
  EXPECT_EQ(log->teams[0].left, "BenchL");
  EXPECT_EQ(log->teams[1].time, 200);
  EXPECT_EQ(log->messages.at(0).board, 1);
}

TEST(RcgReader, ReadsEveryPlayerField) {
  auto s = parse_rcg_show(
      "(show 5 ((b) 0 0 0 0) ((r 9) 3 0x1 10 -3 0.1 0 45 10 12.5 -30 (v l 60) (fp 0 0) (s 7000 0.9 0.8 100) "
      "(f l 4) (c 0 1 2 3 4 5 6 7 8 9 10 11)))");
  ASSERT_TRUE(s.ok()) << s.error().message;
  ASSERT_EQ(s->players.size(), 1u);
  const RcgPlayer& p = s->players[0];
  EXPECT_EQ(p.side, Side::Right);
  EXPECT_EQ(p.unum, 9);
  EXPECT_EQ(p.type, 3);
  EXPECT_DOUBLE_EQ(p.vel.x, 0.1);
  EXPECT_DOUBLE_EQ(p.body, 45);
  EXPECT_DOUBLE_EQ(p.neck, 10);
  ASSERT_TRUE(p.point.has_value());
  EXPECT_DOUBLE_EQ(p.point->x, 12.5);
  EXPECT_DOUBLE_EQ(p.point->y, -30);
  EXPECT_FALSE(p.high_quality);
  EXPECT_EQ(p.view_angle, std::optional<double>(60));
  EXPECT_EQ(p.stamina, std::optional<double>(7000));
  EXPECT_DOUBLE_EQ(p.effort, 0.9);
  EXPECT_DOUBLE_EQ(p.recovery, 0.8);
  EXPECT_EQ(p.capacity, std::optional<double>(100));
  ASSERT_TRUE(p.focus.has_value());
  EXPECT_EQ(p.focus->side, Side::Left);
  EXPECT_EQ(p.focus->unum, 4);
  ASSERT_EQ(p.counts.size(), 12u);
  EXPECT_EQ(p.counts[11], 11);
}

TEST(RcgReader, Ulg4ModeAndTeamsInsideTheShowApplyToIt) {
  auto log = parse_rcg(
      "ULG4\n(show 3 (pm 3) (tm A null 1 2) ((b) 1 2 0 0))\n(show 4 (pm 3) (tm A null 1 2) ((b) 1 2 0 0))\n"
      "(show 5 (pm 6) (tm A null 1 3) ((b) 1 2 0 0))\n");
  ASSERT_TRUE(log.ok()) << log.error().message;
  ASSERT_EQ(log->shows.size(), 3u);
  EXPECT_EQ(log->shows[0].play_mode, PlayMode::PlayOn);
  EXPECT_EQ(log->shows[2].play_mode, PlayMode::KickIn_Left);
  EXPECT_EQ(log->shows[2].score_r, 3);
  ASSERT_EQ(log->play_modes.size(), 2u);  // only changes are recorded
  EXPECT_EQ(log->play_modes[1], (std::pair<int, PlayMode>{5, PlayMode::KickIn_Left}));
  ASSERT_EQ(log->teams.size(), 2u);
  EXPECT_EQ(log->team_l, "A");
  EXPECT_EQ(log->team_r, "");  // null
}

TEST(RcgReader, PlayModeAndScoreCarryToTheFollowingShows) {
  auto log = parse_rcg(
      "ULG6\n(playmode 1 kick_off_l)\n(team 1 A B 0 0)\n(show 1 ((b) 0 0 0 0))\n(playmode 2 play_on)\n"
      "(team 5 A B 1 0)\n(show 5 ((b) 0 0 0 0))\n(draw 5 (circle 0 0 1))\n(msg 6 1 \"(result x)\")\n");
  ASSERT_TRUE(log.ok()) << log.error().message;
  ASSERT_EQ(log->shows.size(), 2u);
  EXPECT_EQ(log->shows[0].play_mode, PlayMode::KickOff_Left);
  EXPECT_EQ(log->shows[1].play_mode, PlayMode::PlayOn);
  EXPECT_EQ(log->shows[1].score_l, 1);
  EXPECT_EQ(log->skipped_lines, 1);
  ASSERT_EQ(log->messages.size(), 1u);
  EXPECT_EQ(log->messages[0].board, 1);
  EXPECT_EQ(log->messages[0].text, "(result x)");
}

TEST(RcgReader, BrokenLinesAreReportedWithTheirNumber) {
  EXPECT_FALSE(parse_rcg("").ok());
  EXPECT_FALSE(parse_rcg("hello\n").ok());
  const Result<RcgLog> r = parse_rcg("ULG6\n(playmode 1 kick_off_l)\n(show 1 ((b) 0 0 0))\n");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message.rfind("line 3: ", 0), 0u) << r.error().message;
  const Result<RcgLog> m = parse_rcg("ULG6\n(playmode 1 no_such_mode)\n");
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message.find("no_such_mode"), std::string::npos);
  const Result<RcgLog> s = parse_rcg("ULG6\n(show 1 ((b) 0 0 0 0) ((l 1) 0 0x1 1 2 0 0 0 0 (s 8000)))\n");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("player (l 1): expected (s STAMINA"), std::string::npos) << s.error().message;
  const Result<RcgLog> c = parse_rcg("ULG6\n(show 1 ((b) 0 0 0 0) ((l 1) 0 0x1 1 2 0 0 0 0 (c 0 x)))\n");
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.error().message.find("counter"), std::string::npos) << c.error().message;
  EXPECT_NE(read_rcg_file("/nonexistent.rcg").error().message.find("/nonexistent.rcg"), std::string::npos);
}

TEST(RcgReader, GzipLogReadsLikeThePlainOneAndTruncatedGzipIsAnError) {
  const std::string plain = fixture_path("sim/rcssserver19_excerpt.rcg"), gz = temp_path("x.rcg.gz");
  std::ifstream in(plain);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  gzFile f = gzopen(gz.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  gzwrite(f, text.data(), static_cast<unsigned>(text.size()));
  gzclose(f);
  auto a = read_rcg_file(plain), b = read_rcg_file(gz);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->shows.size(), b->shows.size());
  EXPECT_EQ(a->server_param, b->server_param);
  EXPECT_EQ(read_maybe_gzipped(gz).value(), text);
  {
    std::ifstream gi(gz, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(gi)), std::istreambuf_iterator<char>());
    std::ofstream(gz, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  }
  const auto cut = read_maybe_gzipped(gz);
  ASSERT_FALSE(cut.ok());  // an error, not a short text
  EXPECT_NE(cut.error().message.find(gz), std::string::npos) << cut.error().message;
  EXPECT_FALSE(read_rcg_file(gz).ok());
  std::remove(gz.c_str());
}

}  // namespace
}  // namespace fs::rcss

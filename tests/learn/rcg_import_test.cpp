// fs_train import-rcg's library part: snapshots from game logs (an in-process sim match's log, the rcssserver 19
// excerpt), side choice by l/r/name, the 180-degree rotation, play-mode filter and thinning.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "fs/learn/rcg_import.h"
#include "fs/sim/match.h"
#include "test_util.h"

namespace fs::learn {
namespace {

std::string data_file(const std::string& rel) {
  const char* d = std::getenv("FS_TEST_DATA");
  return std::string(d ? d : "tests/data") + "/" + rel;
}

rcss::RcgLog sim_log(const std::string& path) {
  rcss::ServerParam sp;
  sp.half_time = 20;
  sp.nr_normal_halfs = 1;
  sp.nr_extra_halfs = 0;
  sim::MatchOptions o;
  o.seed = 3;
  o.max_cycles = 150;
  o.rcg_path = path;
  auto r = sim::run_match(sp, o, sim::make_chase_agent(), sim::make_chase_agent());
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
  auto log = rcss::read_rcg_file(path);
  EXPECT_TRUE(log.ok()) << (log.ok() ? "" : log.error().message);
  return *log;
}

TEST(RcgImport, SimMatchLogBothSidesAndTheRotation) {
  const std::string path = test::tmp_path("m.rcg");
  const rcss::RcgLog log = sim_log(path);
  int play_on = 0;
  for (const auto& s : log.shows) play_on += s.play_mode == rcss::PlayMode::PlayOn;
  ASSERT_GT(play_on, 10);
  RcgImportSummary sl, sr;
  RcgImportOptions o;
  auto left = import_rcg(log, o, &sl);
  ASSERT_TRUE(left.ok()) << left.error().message;
  EXPECT_EQ(left->rows(), play_on);
  EXPECT_TRUE(left->has_standard_columns());
  EXPECT_FALSE(sl.mirrored);
  o.team = log.team_r;  // by name
  auto right = import_rcg(log, o, &sr);
  ASSERT_TRUE(right.ok()) << right.error().message;
  EXPECT_EQ(sr.side, rcss::Side::Right);
  EXPECT_TRUE(sr.mirrored);
  // the first play_on show: ball and players as in the log, the right team rotated by 180 degrees
  const rcss::RcgShow* first = nullptr;
  for (const auto& s : log.shows)
    if (s.play_mode == rcss::PlayMode::PlayOn) { first = &s; break; }
  ASSERT_NE(first, nullptr);
  EXPECT_NEAR(left->at(0, left->column("ball_x")), first->ball_pos.x, 1e-9);
  EXPECT_NEAR(right->at(0, right->column("ball_x")), -first->ball_pos.x, 1e-9);
  EXPECT_NEAR(right->at(0, right->column("ball_y")), -first->ball_pos.y, 1e-9);
  for (const auto& p : first->players) {
    const SnapshotTable& t = p.side == rcss::Side::Left ? *left : *right;
    const double k = p.side == rcss::Side::Left ? 1.0 : -1.0;
    EXPECT_NEAR(t.at(0, t.column(agent_column(p.unum, 'x'))), k * p.pos.x, 1e-9);
    EXPECT_NEAR(t.at(0, t.column(agent_column(p.unum, 'y'))), k * p.pos.y, 1e-9);
  }
  // the right team's goalie stands near x = +52.5 globally, so near -52.5 after the rotation
  EXPECT_LT(right->at(0, right->column("p1_x")), -30.0);
  o.mirror = false;
  auto raw = import_rcg(log, o);
  ASSERT_TRUE(raw.ok());
  EXPECT_GT(raw->at(0, raw->column("p1_x")), 30.0);
  // thinning
  o = RcgImportOptions{};
  o.every = 4;
  auto thin = import_rcg(log, o);
  ASSERT_TRUE(thin.ok());
  EXPECT_EQ(thin->rows(), (play_on + 3) / 4);
  std::remove(path.c_str());
}

TEST(RcgImport, PlayModeFilterOnTheRcssserverExcerpt) {
  auto log = rcss::read_rcg_file(data_file("sim/rcssserver19_excerpt.rcg"));
  ASSERT_TRUE(log.ok()) << log.error().message;
  RcgImportOptions o;
  o.team = "TestTeam";
  auto t = import_rcg(*log, o);
  ASSERT_TRUE(t.ok()) << t.error().message;
  int play_on = 0;
  for (const auto& s : log->shows) play_on += s.play_mode == rcss::PlayMode::PlayOn;
  EXPECT_EQ(t->rows(), play_on);
  auto modes = parse_play_modes("kick_off_l,play_on");
  ASSERT_TRUE(modes.ok());
  o.play_modes = *modes;
  auto both = import_rcg(*log, o);
  ASSERT_TRUE(both.ok());
  EXPECT_GT(both->rows(), t->rows());
  // a player off the field (state 0) would be an empty cell: every slot here is on the field or NaN, never 0,0
  for (int r = 0; r < both->rows(); ++r)
    for (int u = 1; u <= kNumAgents; ++u) {
      const double x = both->at(r, both->column(agent_column(u, 'x')));
      EXPECT_TRUE(SnapshotTable::missing(x) || std::abs(x) <= 60.0);
    }
}

TEST(RcgImport, BadInputIsAClearErrorAndWritesNothing) {
  EXPECT_FALSE(parse_play_modes("play_on,kick_in_x").ok());
  auto log = rcss::read_rcg_file(data_file("sim/rcssserver19_excerpt.rcg"));
  ASSERT_TRUE(log.ok());
  RcgImportOptions o;
  o.team = "Nobody";
  auto t = import_rcg(*log, o);
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.error().message.find("Nobody"), std::string::npos);
  o = RcgImportOptions{};
  o.every = 0;
  EXPECT_FALSE(import_rcg(*log, o).ok());
  o.every = 1;
  o.play_modes = {rcss::PlayMode::CornerKick_Left};
  EXPECT_FALSE(import_rcg(*log, o).ok());
  const std::string out = test::tmp_path("none.csv");
  EXPECT_FALSE(run_import_rcg("/nonexistent.rcg", out, RcgImportOptions{}, true).ok());
  EXPECT_FALSE(std::filesystem::exists(out));
  const std::string garbage = test::tmp_path("garbage.rcg");
  std::ofstream(garbage) << "ULG6\n(show 1 ((b) 0 0\n";
  EXPECT_FALSE(run_import_rcg(garbage, out, RcgImportOptions{}, true).ok());
  EXPECT_FALSE(std::filesystem::exists(out));
  std::remove(garbage.c_str());
}

}  // namespace
}  // namespace fs::learn

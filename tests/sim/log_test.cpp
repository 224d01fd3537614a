// .rcg writer (read back with fs::rcss's reader) and CSV trace.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "fs/sim/engine.h"
#include "fs/rcss/rcg_reader.h"
#include "fs/sim/rcg_writer.h"
#include "fs/sim/trace_writer.h"

namespace fs::sim {
namespace {

namespace fsys = std::filesystem;

std::string read_all(const fsys::path& p) {
  std::ifstream in(p);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fsys::path temp_dir() {
  const fsys::path d = fsys::temp_directory_path() / ("fs_sim_log_test_" + std::to_string(::getpid()));
  fsys::create_directories(d);
  return d;
}

/// 3 v 2 players running toward the ball for `cycles` steps after kick-off.
void play(Engine& e, int cycles, RcgWriter* rcg, TraceWriter* trace) {
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(e.add_player(Side::Left).ok());
  for (int i = 0; i < 2; ++i) EXPECT_TRUE(e.add_player(Side::Right).ok());
  e.set_team_name(Side::Left, "Alpha");
  e.set_team_name(Side::Right, "Beta");
  for (int i = 0; i < 5; ++i) {  // a few before_kick_off cycles: not logged in the rcg
    e.step();
    if (rcg) rcg->write_cycle(e);
    if (trace) trace->write(e, e.cycle());
  }
  e.kick_off();
  for (int t = 0; t < cycles; ++t) {
    for (const PlayerState& p : e.players()) {
      if (!p.enabled) continue;
      const Vector2D to = e.ball().pos - p.pos;
      const double rel = normalize_deg(to.dir_deg() - p.body);
      if (std::fabs(rel) > 20) e.queue(p.side, p.unum, cmd::Turn{rel});
      else e.queue(p.side, p.unum, cmd::Dash{80, 0});
    }
    e.step();
    if (rcg) rcg->write_cycle(e);
    if (trace) trace->write(e, e.cycle());
  }
}

TEST(SimRcg, WrittenLogReadsBackWithTheSamePositions) {
  const fsys::path dir = temp_dir();
  const std::string path = (dir / "a.rcg").string();
  Engine e(rcss::ServerParam{});
  RcgHeader h{"(server_param (a 1))", "(player_param (b 2))", {"(player_type (id 0))"}};
  Result<RcgWriter> w = RcgWriter::open(path, h);
  ASSERT_TRUE(w.ok()) << w.error().message;
  play(e, 30, &*w, nullptr);
  EXPECT_FALSE(fsys::exists(path));  // still streaming into .part
  EXPECT_TRUE(fsys::exists(path + ".part"));
  ASSERT_TRUE(w->close(&e, "202612140600").ok());
  EXPECT_TRUE(fsys::exists(path));
  EXPECT_FALSE(fsys::exists(path + ".part"));

  Result<rcss::RcgLog> log = rcss::read_rcg_file(path);
  ASSERT_TRUE(log.ok()) << log.error().message;
  EXPECT_EQ(log->version, 6);
  EXPECT_EQ(log->server_param, "(server_param (a 1))");
  ASSERT_EQ(log->player_types.size(), 1u);
  EXPECT_EQ(log->team_l, "Alpha");
  ASSERT_EQ(log->shows.size(), 30u);  // no show lines before kick-off
  EXPECT_EQ(log->shows.front().time, 1);
  EXPECT_EQ(log->shows.front().play_mode, rcss::PlayMode::KickOff_Left);
  ASSERT_FALSE(log->play_modes.empty());
  EXPECT_EQ(log->play_modes.front(), (std::pair<int, rcss::PlayMode>{1, rcss::PlayMode::KickOff_Left}));
  const rcss::RcgShow& last = log->shows.back();
  EXPECT_EQ(last.time, e.time());
  ASSERT_EQ(last.players.size(), 22u);
  for (const rcss::RcgPlayer& p : last.players) {
    const PlayerState* s = e.find_player(p.side, p.unum);
    if (!s) {
      EXPECT_EQ(p.state, 0u);
      continue;
    }
    EXPECT_NE(p.state & 0x1u, 0u);
    EXPECT_NEAR(p.pos.x, s->pos.x, 1e-4);
    EXPECT_NEAR(p.pos.y, s->pos.y, 1e-4);
    EXPECT_NEAR(p.body, s->body, 1e-3);
    ASSERT_TRUE(p.stamina.has_value());
    EXPECT_NEAR(*p.stamina, s->stamina, std::fabs(s->stamina) * 1e-5);
    ASSERT_EQ(p.counts.size(), 12u);
    EXPECT_EQ(p.counts[1], s->count.dash);
    EXPECT_EQ(p.view_angle, std::optional<double>(120.0));
  }
  EXPECT_NEAR(last.ball_pos.x, e.ball().pos.x, 1e-4);
  ASSERT_EQ(log->messages.size(), 1u);
  EXPECT_EQ(log->messages[0].text, "(result 202612140600 Alpha_0-vs-Beta_0)");
  fsys::remove_all(dir);
}

TEST(SimRcg, ShowLineLayoutIsRcssserversV6) {
  Engine e(rcss::ServerParam{});
  ASSERT_TRUE(e.add_player(Side::Left, true).ok());
  ASSERT_TRUE(e.add_player(Side::Right).ok());
  e.kick_off();
  e.step();
  std::string s;
  RcgWriter::format_show(e, s);
  // captured (section 11): ((l 3) 0 0 -9 -37 0 0 0 0 (v h 90) (fp 0 0) (s 8000 1 1 130600) (c 0 0 0 ...))
  EXPECT_EQ(s.rfind("(show 1 ((b) 0 0 0 0) ((l 1) 0 0x9 -3 -37 0 0 0 0 (v h 120) (fp 0 0) (s 8000 1 1 130600) "
                    "(c 0 0 0 0 0 0 0 0 0 0 0 0)) ((l 2) 0 0 -6 -37 0 0 0 0 (v h 90) (fp 0 0) (s 8000 1 1 130600) "
                    "(c 0 0 0 0 0 0 0 0 0 0 0 0))", 0),
            0u)
      << s;
  EXPECT_NE(s.find("((r 1) 0 0x1 3 -37 0 0 0 0 (v h 120)"), std::string::npos) << s;
}

TEST(SimTrace, CsvHasTheDocumentedColumnsAndEmptyCellsForAbsentPlayers) {
  const fsys::path dir = temp_dir();
  const std::string path = (dir / "t.csv").string();
  Engine e(rcss::ServerParam{});
  {
    Result<TraceWriter> w = TraceWriter::open(path);
    ASSERT_TRUE(w.ok());
    play(e, 10, nullptr, &*w);
    ASSERT_TRUE(w->close().ok());
  }
  std::istringstream in(read_all(path));
  std::string header, row, last;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("cycle,time,playmode,score_l,score_r,ball_x,ball_y,l1_x,l1_y,l2_x", 0), 0u);
  EXPECT_EQ(header.substr(header.size() - 11), "r11_x,r11_y");
  int rows = 0;
  while (std::getline(in, row)) {
    ++rows;
    last = row;
  }
  EXPECT_EQ(rows, 15);
  // 7 leading fields + 44 coordinates = 51 cells, 50 commas
  EXPECT_EQ(std::count(last.begin(), last.end(), ','), 50);
  EXPECT_NE(last.find(",kick_off_l,"), std::string::npos);
  EXPECT_NE(last.find(",,,"), std::string::npos);  // l4.. are absent
  fsys::remove_all(dir);
}

}  // namespace
}  // namespace fs::sim

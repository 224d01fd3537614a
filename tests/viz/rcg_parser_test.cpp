#include "fs/viz/rcg_parser.h"

#include <gtest/gtest.h>

#include <random>

#include "fs/viz/file_io.h"

#include "fs/viz/trace_csv.h"
#include "test_data.h"

namespace fs::viz {
namespace {

TEST(RcgParser, ReadsRealRcssserver19BenchExcerpt) {
  auto log = load_rcg(test::data_dir() / "rcss19_bench_excerpt.rcg");
  ASSERT_TRUE(log.ok()) << log.error().message;
  EXPECT_EQ(log->version, 6);
  ASSERT_EQ(log->frames.size(), 1u);
  const ShowFrame& f = log->frames[0];
  EXPECT_EQ(f.cycle, 1);
  EXPECT_EQ(f.players.size(), 22u);
  const PlayerState* l1 = f.find('l', 1);
  ASSERT_NE(l1, nullptr);
  EXPECT_DOUBLE_EQ(l1->pos.x, -3);
  EXPECT_DOUBLE_EQ(l1->pos.y, -37);
  EXPECT_EQ(l1->state, 0x1u);
  EXPECT_FALSE(l1->goalie());
  EXPECT_EQ(l1->type, 0);
  ASSERT_TRUE(l1->stamina.has_value());
  EXPECT_DOUBLE_EQ(*l1->stamina, 8000);
  const PlayerState* r11 = f.find('r', 11);
  ASSERT_NE(r11, nullptr);
  EXPECT_DOUBLE_EQ(r11->pos.x, 33);
  EXPECT_EQ(r11->type, 10);
  // playmode lines, including the repeated (playmode 100 play_on), and both team lines.
  ASSERT_EQ(log->playmodes.size(), 6u);
  EXPECT_EQ(log->playmodes[0].mode, "kick_off_l");
  EXPECT_EQ(log->playmode_at(3050), "kick_off_r");
  EXPECT_EQ(log->playmode_at(6000), "time_over");
  ASSERT_EQ(log->teams.size(), 2u);
  EXPECT_EQ(log->team_at(1).left, "BenchL");
  EXPECT_EQ(log->team_at(1).right, "BenchR");
  ASSERT_EQ(log->messages.size(), 1u);
  EXPECT_EQ(log->messages[0].cycle, 6000);
  EXPECT_EQ(log->messages[0].board, 1);
  EXPECT_EQ(log->messages[0].text, "(result 202612140430 BenchL_0-vs-BenchR_0)");
  EXPECT_EQ(log->skipped_lines, 3);  // server_param, player_param, player_type
}

TEST(RcgParser, ReadsOptionalFieldsOfRealProbeShowLine) {
  auto log = load_rcg(test::data_dir() / "rcss19_probe_excerpt.rcg");
  ASSERT_TRUE(log.ok()) << log.error().message;
  ASSERT_EQ(log->frames.size(), 1u);
  const ShowFrame& f = log->frames[0];
  EXPECT_EQ(f.cycle, 9);
  EXPECT_DOUBLE_EQ(f.ball.pos.x, 1.5171);
  EXPECT_DOUBLE_EQ(f.ball.pos.y, -0.047);
  EXPECT_DOUBLE_EQ(f.ball.vel.x, 1.4261);
  const PlayerState* goalie = f.find('l', 1);
  ASSERT_NE(goalie, nullptr);
  EXPECT_TRUE(goalie->goalie());  // state 0x9
  EXPECT_DOUBLE_EQ(goalie->body_deg, 4.186);
  EXPECT_DOUBLE_EQ(goalie->neck_deg, 30);
  const PlayerState* kicker = f.find('l', 2);
  ASSERT_NE(kicker, nullptr);
  EXPECT_TRUE(kicker->kicking());  // state 0x3
  const PlayerState* idle = f.find('l', 3);
  ASSERT_NE(idle, nullptr);
  EXPECT_FALSE(idle->enabled());  // state 0: not connected
  EXPECT_DOUBLE_EQ(*idle->view_width_deg, 90);
  const PlayerState* r1 = f.find('r', 1);
  ASSERT_NE(r1, nullptr);
  ASSERT_TRUE(r1->focus_side.has_value());  // (f l 2)
  EXPECT_EQ(*r1->focus_side, 'l');
  EXPECT_EQ(*r1->focus_unum, 2);
  EXPECT_DOUBLE_EQ(r1->body_deg, 178.222);
  EXPECT_EQ(log->playmode_at(46), "free_kick_fault_l");
  EXPECT_EQ(log->playmode_at(100), "free_kick_r");
  EXPECT_EQ(log->team_at(9).left, "TestTeam");
}

TEST(RcgParser, ReadsPointingPlayer) {
  auto f = RcgParser::parse_show_line(
      "(show 5 ((b) 0 0 0 0) ((r 9) 3 0x1 10 -3 0.1 0 45 10 12.5 -30 (v l 60) (fp 0 0) (s 7000 1 1 100) "
      "(c 0 0 0 0 0 0 0 0 0 1 0 0)))");
  ASSERT_TRUE(f.ok()) << f.error().message;
  const PlayerState& p = f->players.at(0);
  EXPECT_EQ(p.side, 'r');
  EXPECT_EQ(p.unum, 9);
  EXPECT_EQ(p.type, 3);
  ASSERT_TRUE(p.point.has_value());  // the pointed-at global point
  EXPECT_DOUBLE_EQ(p.point->x, 12.5);
  EXPECT_DOUBLE_EQ(p.point->y, -30);
  EXPECT_FALSE(p.view_high);
  EXPECT_DOUBLE_EQ(p.vel.x, 0.1);
}

TEST(RcgParser, ReadsUlg5) {
  auto log = load_rcg(test::data_dir() / "synthetic_ulg5.rcg");
  ASSERT_TRUE(log.ok()) << log.error().message;
  EXPECT_EQ(log->version, 5);
  ASSERT_EQ(log->frames.size(), 3u);
  EXPECT_EQ(log->frames[2].cycle, 2);
  EXPECT_EQ(log->frames[0].players.size(), 4u);
  EXPECT_FALSE(log->frames[0].find('r', 2)->enabled());
  EXPECT_TRUE(log->frames[0].find('l', 1)->goalie());
  EXPECT_EQ(log->team_at(0).right, "null");
  EXPECT_EQ(log->playmode_at(2), "play_on");
}

TEST(RcgParser, ReadsUlg4ModeAndTeamInsideShow) {
  auto log = RcgParser::parse(
      "ULG4\n(show 3 (pm 3) (tm A B 1 2) ((b) 1 2 0 0) ((l 1) 0 0x9 -50 0 0 0 0 0 (v h 90) (s 8000 1 1) "
      "(c 0 0 0 0 0 0 0 0 0 0 0)))\n");
  ASSERT_TRUE(log.ok()) << log.error().message;
  EXPECT_EQ(log->playmode_at(3), "play_on");
  EXPECT_EQ(log->team_at(3).score_r, 2);
  EXPECT_EQ(log->frames.at(0).players.size(), 1u);
}

TEST(RcgParser, ReadsGzipLogTransparently) {
  auto log = load_rcg(test::data_dir() / "synthetic_game.rcg.gz");
  ASSERT_TRUE(log.ok()) << log.error().message;
  EXPECT_EQ(log->frames.size(), 120u);
  EXPECT_EQ(log->team_at(80).score_l, 1);
  EXPECT_EQ(log->team_at(79).score_l, 0);
  EXPECT_EQ(log->playmode_at(80), "goal_l");
  EXPECT_EQ(*log->frame_index_at(60), 60u);
}

void expect_error(std::string_view text, std::string_view needle) {
  auto log = RcgParser::parse(text);
  ASSERT_FALSE(log.ok()) << "accepted: " << text;
  EXPECT_NE(log.error().message.find(needle), std::string::npos)
      << "error '" << log.error().message << "' lacks '" << needle << "'";
}

TEST(RcgParser, MalformedLinesGiveClearErrorsWithLineNumbers) {
  expect_error("", "no ULG header");
  expect_error("hello\n", "line 1: not a text game log");
  expect_error("ULG9\n", "line 1: unsupported game log header");
  expect_error(std::string("ULG\x03\x00\x01", 6), "binary .rcg");
  expect_error("ULG6\n(show 1 ((b) 0 0 0 0)\n", "line 2: unbalanced parentheses");
  expect_error("ULG6\n\n(show 1 ((b) 0 x 0 0))\n", "line 3: expected a number for ball y, got 'x'");
  expect_error("ULG6\n(show 1 ((l 1) 0 0x1 1 2 0 0 0 0))\n", "line 2: show: no ball");
  expect_error("ULG6\n(show 1 ((b) 0 0 0 0) ((l 12) 0 0x1 1 2 0 0 0 0))\n", "unum 12 outside 1..11");
  expect_error("ULG6\n(show 1 ((b) 0 0 0 0) ((x 1) 0 0x1 1 2 0 0 0 0))\n", "expected side l or r");
  expect_error("ULG6\n(show 1 ((b) 0 0 0 0) ((l 1) 0 0xZZ 1 2 0 0 0 0))\n", "hex state");
  expect_error("ULG6\n(show 1 ((b) 0 0 0 0) ((l 1) 0 0x1 1 2 0 0 0))\n", "got 7 values");
  expect_error("ULG6\n(show 1 ((b) 0 0 0 0) ((l 1) 0 0x1 1 2 0 0 0 0) ((l 1) 0 0x1 1 2 0 0 0 0))\n",
               "listed twice");
  expect_error("ULG6\n(show 1 ((b) 0 0 0 0) ((l 1) 0 0x1 nan 2 0 0 0 0))\n", "expected a number for x");
  expect_error("ULG6\n(playmode 1)\n", "line 2: playmode: expected");
  expect_error("ULG6\n(team 1 A B 0)\n", "line 2: team: expected");
  expect_error("ULG6\n(msg 1 1 \"unterminated)\n", "line 2: unterminated string");
  expect_error("ULG6\n(playmode 1 play_on))\n", "line 2: unexpected ')' at column 21");
  expect_error("ULG6\n(playmode 1 play_on) (playmode 2 play_on)\n", "line 2: trailing text");
  expect_error("ULG6\n(playmode 1 no_such_mode)\n", "line 2: playmode: unknown play mode 'no_such_mode'");
  expect_error("ULG6\nplay_on\n", "line 2: expected a '(' line");
  expect_error("ULG6\n" + std::string(200, '(') + "\n", "nesting deeper");
}

TEST(RcgParser, SkipsUnknownWellFormedLinesAndCrlf) {
  auto log = RcgParser::parse("ULG6\r\n(draw 1 (circle 0 0 1))\r\n(playmode 1 play_on)\r\n");
  ASSERT_TRUE(log.ok()) << log.error().message;
  EXPECT_EQ(log->skipped_lines, 1);
  EXPECT_EQ(log->playmode_at(1), "play_on");
}

TEST(TraceCsv, ReadsTraceWithAbsentPlayers) {
  auto log = load_game(test::data_dir() / "synthetic_trace.csv");
  ASSERT_TRUE(log.ok()) << log.error().message;
  EXPECT_EQ(log->version, 0);
  ASSERT_EQ(log->frames.size(), 120u);
  const ShowFrame& f = log->frames[60];
  EXPECT_EQ(f.cycle, 60);
  EXPECT_EQ(f.players.size(), 21u);  // r11 cells are empty
  EXPECT_EQ(f.find('r', 11), nullptr);
  EXPECT_FALSE(f.find('l', 5)->has_body);
  EXPECT_DOUBLE_EQ(f.ball.pos.x, 0.0);  // -40 + 80 * 60 / 120
  EXPECT_EQ(log->team_at(100).score_l, 1);
  EXPECT_EQ(log->playmode_at(50), "play_on");
}

TEST(TraceCsv, AgreesWithTheRcgOfTheSameGame) {
  auto csv = load_game(test::data_dir() / "synthetic_trace.csv");
  auto rcg = load_game(test::data_dir() / "synthetic_game.rcg.gz");
  ASSERT_TRUE(csv.ok() && rcg.ok());
  for (int c : {0, 33, 119}) {
    const auto* a = csv->frames[c].find('l', 7);
    const auto* b = rcg->frames[c].find('l', 7);
    ASSERT_TRUE(a && b);
    EXPECT_NEAR(a->pos.x, b->pos.x, 1e-9);
    EXPECT_NEAR(a->pos.y, b->pos.y, 1e-9);
  }
}

TEST(TraceCsv, FramesTakeTheGameTimeNotTheStepCounter) {
  auto log = parse_trace_csv("cycle,time,ball_x,ball_y\n1,0,0,0\n2,0,0,0\n3,1,0.5,0\n");
  ASSERT_TRUE(log.ok()) << log.error().message;
  ASSERT_EQ(log->frames.size(), 3u);
  EXPECT_EQ(log->frames[1].cycle, 0);  // a stoppage step: same game time
  EXPECT_EQ(log->frames[2].cycle, 1);
  auto no_time = parse_trace_csv("cycle,ball_x,ball_y\n7,0,0\n");
  ASSERT_TRUE(no_time.ok());
  EXPECT_EQ(no_time->frames[0].cycle, 7);
}

TEST(TraceCsv, BadTraceGivesLineNumber) {
  EXPECT_NE(parse_trace_csv("cycle,ball_y\n").error().message.find("lacks the column 'ball_x'"), std::string::npos);
  auto r = parse_trace_csv("cycle,ball_x,ball_y,l1_x,l1_y\n0,1,2,3,4\n1,1,2,3\n");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("line 3: expected 5 cells"), std::string::npos) << r.error().message;
  r = parse_trace_csv("cycle,ball_x,ball_y,l1_x,l1_y\n0,1,2,3,abc\n");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("line 2: expected a finite number for l1_y"), std::string::npos)
      << r.error().message;
  EXPECT_FALSE(parse_trace_csv("").ok());
}

TEST(RcgParser, MutatedRealLogsNeverCrashAndErrorsNameALine) {
  auto text = read_text_file(test::data_dir() / "rcss19_probe_excerpt.rcg");
  ASSERT_TRUE(text.ok());
  std::mt19937 rng(20261214);  // seeded: the same 400 mutants every run
  const std::string alphabet = "() \"\n0x9.-eabl";
  int rejected = 0;
  for (int i = 0; i < 400; ++i) {
    std::string m = *text;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = 5 + rng() % (m.size() - 5);  // keep the ULG6 header
      switch (rng() % 3) {
        case 0: m[at] = alphabet[rng() % alphabet.size()]; break;
        case 1: m.erase(at, 1 + rng() % 8); break;
        default: m.insert(at, 1, alphabet[rng() % alphabet.size()]); break;
      }
    }
    auto log = RcgParser::parse(m);
    if (!log.ok()) {
      ++rejected;
      EXPECT_EQ(log.error().message.rfind("line ", 0), 0u) << log.error().message;
    }
  }
  EXPECT_GT(rejected, 100);  // most mutants are malformed and must be reported, not silently accepted
}

}  // namespace
}  // namespace fs::viz

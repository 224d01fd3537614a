#include "fs/stats/match_stats.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

using fs::stats::compute_stats;
using fs::stats::MatchStats;

struct P {
  char side;
  int unum;
  double x, y;
  int kicks = 0, catches = 0, tackles = 0;
};

std::string player(const P& p) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "((%c %d) 0 0x1 %.2f %.2f 0 0 0 0 (v h 120) (s 8000 1 1 130600) (c %d 0 0 %d 0 0 0 0 %d 0 0 0))",
                p.side, p.unum, p.x, p.y, p.kicks, p.catches, p.tackles);
  return buf;
}

std::string show(int t, double bx, double by, double bvx, double bvy, std::initializer_list<P> players) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "(show %d ((b) %.3f %.3f %.3f %.3f)", t, bx, by, bvx, bvy);
  std::string s = buf;
  for (const auto& p : players) s += " " + player(p);
  return s + ")\n";
}

MatchStats parse(const std::string& text) {
  auto log = fs::rcss::parse_rcg(text);
  EXPECT_TRUE(log.ok()) << (log.ok() ? "" : log.error().message);
  return compute_stats(*log);
}

// l2 passes to l3, l3 shoots, r1 (goalie) catches, r1's restart is intercepted by l4; a back pass by the left
// and a charge by the right are called.
TEST(MatchStats, PassShotCatchInterceptionAndOffences) {
  std::string g = "ULG6\n(team 1 Lefts Rights 0 0)\n(playmode 1 play_on)\n";
  g += show(1, 0.5, 0, 0, 0, {{'l', 2, 0, 0}, {'l', 3, 10, 0}, {'l', 4, 30, 5}, {'r', 1, 50, 0}});
  g += show(2, 2.0, 0, 1.41, 0, {{'l', 2, 0, 0, 1}, {'l', 3, 10, 0}, {'l', 4, 30, 5}, {'r', 1, 50, 0}});
  g += show(3, 9.5, 0, 0.5, 0, {{'l', 2, 0, 0, 1}, {'l', 3, 10, 0}, {'l', 4, 30, 5}, {'r', 1, 50, 0}});
  g += show(4, 10.0, 0, 0.4, 0, {{'l', 2, 0, 0, 1}, {'l', 3, 10, 0, 1}, {'l', 4, 30, 5}, {'r', 1, 50, 0}});
  // l3 kicks toward the goal: 2.5 m/cycle from x = 20 reaches x = 52.5 at y = 1.3 (on target).
  g += show(5, 20.0, 0, 2.5, 0.1, {{'l', 2, 0, 0, 1}, {'l', 3, 19, 0, 2}, {'l', 4, 30, 5}, {'r', 1, 50, 0}});
  g += show(6, 49.5, 1, 0.5, 0, {{'l', 2, 0, 0, 1}, {'l', 3, 25, 0, 2}, {'l', 4, 30, 5}, {'r', 1, 50, 1, 0, 1}});
  g += "(playmode 6 free_kick_r)\n";
  g += show(6, 49.5, 1, 0, 0, {{'l', 2, 0, 0, 1}, {'l', 3, 25, 0, 2}, {'l', 4, 30, 5}, {'r', 1, 50, 1, 0, 1}});
  g += "(playmode 7 play_on)\n";
  // The goalie's restart kick, away from the left's goal: a pass, which l4 intercepts.
  g += show(7, 47.0, 1, -2.0, 0, {{'l', 2, 0, 0, 1}, {'l', 3, 25, 0, 2}, {'l', 4, 30, 5}, {'r', 1, 50, 1, 1, 1}});
  g += show(8, 31.0, 4.5, -0.2, 0,
            {{'l', 2, 0, 0, 1}, {'l', 3, 25, 0, 2}, {'l', 4, 30, 5, 1}, {'r', 1, 50, 1, 1, 1}});
  g += "(playmode 9 back_pass_l)\n(playmode 20 foul_charge_r)\n(playmode 30 play_on)\n";
  g += "(team 30 Lefts Rights 1 0)\n";
  const MatchStats m = parse(g);
  EXPECT_EQ(m.result_line(), "Lefts 1 - 0 Rights");
  EXPECT_EQ(m.left.players, 3);
  EXPECT_EQ(m.right.players, 1);
  EXPECT_EQ(m.left.kicks, 4);             // l3's two kicks in a row count as a dribble, then a shot
  EXPECT_EQ(m.left.passes, 2);            // l2 -> l3, and l4's kick that nobody touches after it
  EXPECT_EQ(m.left.passes_completed, 1);
  EXPECT_EQ(m.left.shots, 1);
  EXPECT_EQ(m.left.shots_on_target, 1);
  EXPECT_EQ(m.right.catches, 1);
  EXPECT_EQ(m.right.kicks, 1);
  EXPECT_EQ(m.right.passes, 1);
  EXPECT_EQ(m.right.passes_completed, 0);  // l4 intercepted
  EXPECT_EQ(m.left.back_passes, 1);
  EXPECT_EQ(m.right.fouls, 1);
  EXPECT_EQ(m.left.fouls, 0);
  EXPECT_GT(m.play_on_cycles, 0);
  EXPECT_NEAR(m.left.possession + m.right.possession, 1.0, 1e-12);
}

// A kick that leaves the ball to the same player next (a dribble, or the first of several kicks) is neither a
// pass nor a shot; a slow ball toward the goal that stops short is no shot.
TEST(MatchStats, DribbleIsNotAPassAndShortBallIsNoShot) {
  std::string g = "ULG6\n(team 1 A B 0 0)\n(playmode 1 play_on)\n";
  g += show(1, 40.5, 0, 0, 0, {{'l', 9, 40, 0}, {'r', 5, 0, 0}});
  g += show(2, 41.0, 0, 0.5, 0, {{'l', 9, 40.3, 0, 1}, {'r', 5, 0, 0}});
  g += show(3, 41.5, 0, 0.5, 0, {{'l', 9, 41.0, 0, 2}, {'r', 5, 0, 0}});
  // 0.5 m/cycle from x = 41.5 rolls 8.3 m more: short of the goal line.
  g += show(4, 42.0, 0, 0.5, 0, {{'l', 9, 41.5, 0, 2}, {'r', 5, 0, 0}});
  const MatchStats m = parse(g);
  EXPECT_EQ(m.left.kicks, 2);
  EXPECT_EQ(m.left.shots, 0);
  EXPECT_EQ(m.left.passes, 1);  // the last kick, not followed by anyone's touch
  EXPECT_EQ(m.left.passes_completed, 0);
  EXPECT_DOUBLE_EQ(m.left.possession, 1.0);
}

// Three goals: the left wins the ball from r5 in its own third and scores after a pass; the left scores from
// its kick-in; the right wins it in the middle third (x = 5 seen from the right is -5) and scores.
TEST(MatchStats, GoalsCountedByWhereThePossessionBegan) {
  std::string g = "ULG6\n(team 1 L R 0 0)\n(playmode 1 play_on)\n";
  g += show(1, 10, 0, 0, 0, {{'l', 6, -21, 0}, {'l', 7, 30, 0}, {'r', 5, 10.3, 0}});
  g += show(2, 5, 0, -2, 0, {{'l', 6, -21, 0}, {'l', 7, 30, 0}, {'r', 5, 10.3, 0, 1}});
  g += show(3, -20, 0, 0, 0, {{'l', 6, -21, 0}, {'l', 7, 30, 0}, {'r', 5, 10.3, 0, 1}});
  g += show(4, -18, 0, 3, 0, {{'l', 6, -21, 0, 1}, {'l', 7, 30, 0}, {'r', 5, 10.3, 0, 1}});
  g += show(5, 31, 0, 2, 0, {{'l', 6, -21, 0, 1}, {'l', 7, 30, 0, 1}, {'r', 5, 10.3, 0, 1}});
  g += "(playmode 6 goal_l)\n(team 6 L R 1 0)\n";
  g += show(6, 52.6, 0, 0, 0, {{'l', 6, -21, 0, 1}, {'l', 7, 30, 0, 1}, {'r', 5, 10.3, 0, 1}});
  g += "(playmode 10 kick_in_l)\n";
  g += show(10, 40, 34, 0, 0, {{'l', 6, -21, 0, 1}, {'l', 7, 40, 34.5, 1}, {'r', 5, 10.3, 0, 1}});
  g += "(playmode 11 play_on)\n";
  g += show(11, 42, 32, 2, -2, {{'l', 6, -21, 0, 1}, {'l', 7, 40, 34.5, 2}, {'r', 5, 10.3, 0, 1}});
  g += show(12, 50, 20, 0, 0, {{'l', 6, -21, 0, 1}, {'l', 7, 49.5, 20, 2}, {'r', 5, 10.3, 0, 1}});
  g += show(13, 51, 10, 0.5, -3, {{'l', 6, -21, 0, 1}, {'l', 7, 49.5, 20, 3}, {'r', 5, 10.3, 0, 1}});
  g += "(playmode 14 goal_l)\n(team 14 L R 2 0)\n(playmode 20 play_on)\n";
  g += show(20, 5, 0, 0, 0, {{'l', 6, -21, 0, 1}, {'l', 7, 49.5, 20, 3}, {'r', 5, 5.5, 0, 1}});
  g += show(21, 2, 0, -3, 0, {{'l', 6, -21, 0, 1}, {'l', 7, 49.5, 20, 3}, {'r', 5, 5.5, 0, 2}});
  g += "(playmode 30 goal_r)\n(team 30 L R 2 1)\n";
  g += show(30, -52.6, 0, 0, 0, {{'l', 6, -21, 0, 1}, {'l', 7, 49.5, 20, 3}, {'r', 5, 5.5, 0, 2}});
  const MatchStats m = parse(g);
  EXPECT_EQ(m.result_line(), "L 2 - 1 R");
  EXPECT_EQ(m.left.goals_won_own_third, 1);
  EXPECT_EQ(m.left.goals_after_set_play, 1);
  EXPECT_EQ(m.left.goals_won_middle_third + m.left.goals_won_attacking_third, 0);
  EXPECT_EQ(m.right.goals_won_middle_third, 1);
  EXPECT_EQ(m.right.goals_won_own_third + m.right.goals_won_attacking_third + m.right.goals_after_set_play, 0);
}

TEST(MatchStats, JsonHasBothSides) {
  const MatchStats m = parse("ULG6\n(team 1 A B 2 3)\n");
  const std::string j = m.to_json();
  EXPECT_NE(j.find("\"result\":\"A 2 - 3 B\""), std::string::npos) << j;
  EXPECT_NE(j.find("\"passes_completed\""), std::string::npos);
}

TEST(MatchStats, RealServerLogReads) {
  const char* data = std::getenv("FS_TEST_DATA");
  ASSERT_NE(data, nullptr);
  auto m = fs::stats::stats_from_file(std::string(data) + "/sim/rcssserver19_excerpt.rcg");
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_EQ(m->result_line(), "TestTeam 0 - 0 OtherTeam");
  EXPECT_GE(m->left.kicks, 1);  // the kick-off
}

TEST(MatchStats, MissingFileIsAnErrorNamingIt) {
  auto m = fs::stats::stats_from_file("/nonexistent/x.rcg");
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message.find("/nonexistent/x.rcg"), std::string::npos);
}

}  // namespace

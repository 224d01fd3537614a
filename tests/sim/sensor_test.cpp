// Sensors against rcssserver 19 captures (captured-messages.txt sections 2, 4, 7, 9).
#include <gtest/gtest.h>

#include "fs/sim/sensors.h"
#include "quiet_params.h"

namespace fs::sim {
namespace {

using testing::quiet_params;

TEST(SimSensor, DistanceQuantizationFormula) {
  EXPECT_DOUBLE_EQ(Sensors::quantize_dist(10.0, 0.1), 10.0);
  EXPECT_NEAR(Sensors::quantize_dist(std::hypot(62.5, 34.0), 0.01), 70.8, 1e-9);  // (f r t) from (-10,0)
  EXPECT_NEAR(Sensors::quantize_dist(std::hypot(15.0, 3.0), 0.1), 14.9, 1e-9);
  EXPECT_NEAR(Sensors::quantize_dist(62.5, 0.01), 62.8, 1e-9);
  // players/ball: ~10 % steps; flags: ~1 %
  EXPECT_NEAR(Sensors::quantize_dist(50.0, 0.1), 49.4, 1e-9);
  EXPECT_NEAR(Sensors::quantize_dist(50.0, 0.01), 49.9, 1e-9);
}

TEST(SimSensor, SeeFromMinusTenMatchesTheCapture) {
  Engine e(quiet_params());
  e.set_team_name(Side::Left, "TestTeam");
  ASSERT_TRUE(e.add_player(Side::Left).ok());
  ASSERT_EQ(e.queue(Side::Left, 1, cmd::Move{-10, 0}), CommandResult::Executed);
  Sensors s;
  rcss::See see;
  s.see(e, Side::Left, 1, see);
  EXPECT_EQ(see.to_string(),
            "(see 0 ((f c) 10 0 0 0) ((f r t) 70.8 -29) ((f r b) 70.8 29) ((f g r b) 62.8 6) ((g r) 62.8 0) "
            "((f g r t) 62.8 -6) ((f p r b) 50.4 24) ((f p r c) 46.1 0) ((f p r t) 50.4 -24) ((f t r 20) 49.4 -52) "
            "((f t r 30) 55.7 -44) ((f t r 40) 63.4 -38) ((f t r 50) 71.5 -33) ((f b r 20) 49.4 52) "
            "((f b r 30) 55.7 44) ((f b r 40) 63.4 38) ((f b r 50) 71.5 33) ((f r 0) 67.4 0) ((f r t 10) 68 -8) "
            "((f r t 20) 70.1 -17) ((f r t 30) 73.7 -24) ((f r b 10) 68 8) ((f r b 20) 70.1 17) "
            "((f r b 30) 73.7 24) ((b) 10 0 0 0) ((l r) 62.8 90))");
}

TEST(SimSensor, SeeAfterTurningMatchesTheCaptureUpToRandomChangeDrops) {
  Engine e(quiet_params());
  ASSERT_TRUE(e.add_player(Side::Left).ok());
  ASSERT_TRUE(e.place_player(Side::Left, 1, {-10, 0}, 32.27).ok());
  Sensors s;
  rcss::See see;
  s.see(e, Side::Left, 1, see);
  const Result<rcss::See> want = rcss::See::parse(
      "(see 2 ((f c) 10 -32 0 0) ((f c b) 35.5 41) ((f r b) 70.8 -4) ((f g r b) 62.8 -26) ((g r) 62.8 -32) "
      "((f g r t) 62.8 -39) ((f p r b) 50.4 -9) ((f p r c) 46.1 -32) ((f p r t) 50.4 -56) ((f b 0) 40.4 43) "
      "((f b r 10) 43.8 31) ((f b r 20) 49.4 20) ((f b r 30) 55.7 12) ((f b r 40) 63.4 6) ((f b r 50) 71.5 1) "
      "((f b l 10) 38.9 58) ((f r 0) 67.4 -32) ((f r t 10) 68 -41) ((f r t 20) 70.1 -49) ((f r t 30) 73.7 -56) "
      "((f r b 10) 68 -24) ((f r b 20) 70.1 -16) ((f r b 30) 73.7 -8) ((b) 10 -32 0 0) ((l b) 63.4 -32))");
  ASSERT_TRUE(want.ok());
  ASSERT_EQ(see.objects.size(), want->objects.size());
  for (std::size_t i = 0; i < see.objects.size(); ++i) {
    const rcss::SeenObject& a = see.objects[i];
    const rcss::SeenObject& b = want->objects[i];
    EXPECT_EQ(a.name, b.name) << i;
    EXPECT_NEAR(*a.dist, *b.dist, 1e-9) << i;
    EXPECT_EQ(a.dir, b.dir) << i;
    if (*a.dist < 20.0) {
      EXPECT_TRUE(a.dist_chg.has_value()) << i;  // always within flag_chg_far_length
    }
    if (*a.dist >= 40.0) {
      EXPECT_FALSE(a.dist_chg.has_value()) << i;  // never beyond flag_chg_too_far_length
    }
  }
}

TEST(SimSensor, MultiPlayerSeeMatchesTheCapture) {
  Engine e(quiet_params());
  e.set_team_name(Side::Left, "TestTeam");
  e.set_team_name(Side::Right, "OtherTeam");
  ASSERT_TRUE(e.add_player(Side::Left, true).ok());
  ASSERT_TRUE(e.add_player(Side::Left).ok());
  ASSERT_TRUE(e.add_player(Side::Right).ok());
  ASSERT_EQ(e.queue(Side::Left, 1, cmd::Move{-50, 0}), CommandResult::Executed);
  ASSERT_EQ(e.queue(Side::Left, 2, cmd::Move{-5, 0}), CommandResult::Executed);
  ASSERT_EQ(e.queue(Side::Right, 1, cmd::Move{-10, 3}), CommandResult::Executed);  // stored as (10, -3)
  Sensors s;
  rcss::See see;
  s.see(e, Side::Left, 2, see);
  EXPECT_EQ(see.to_string(),
            "(see 0 ((f c) 5 0 0 0) ((f r t) 66.7 -31) ((f r b) 66.7 31) ((f g r b) 58 7) ((g r) 57.4 0) "
            "((f g r t) 58 -7) ((f p r b) 45.6 26) ((f p r c) 40.9 0) ((f p r t) 45.6 -26) ((f t r 20) 46.5 -57) "
            "((f t r 30) 52.5 -48) ((f t r 40) 59.7 -41) ((f t r 50) 67.4 -35) ((f b r 20) 46.5 57) "
            "((f b r 30) 52.5 48) ((f b r 40) 59.7 41) ((f b r 50) 67.4 35) ((f r 0) 62.8 0) ((f r t 10) 63.4 -9) "
            "((f r t 20) 65.4 -18) ((f r t 30) 69.4 -26) ((f r b 10) 63.4 9) ((f r b 20) 65.4 18) "
            "((f r b 30) 69.4 26) ((b) 5 0 0 0) ((p \"OtherTeam\" 1) 14.9 -11 0 0 0 0) ((l r) 57.4 90))");
  // the right-side player looking at its own goal (body 0 = +x): sees the left goalie far away without unum
  ASSERT_TRUE(e.place_player(Side::Right, 1, {10, -3}, 178.222).ok());
  s.see(e, Side::Right, 1, see);
  bool far_goalie = false, near_mate = false;
  for (const rcss::SeenObject& o : see.objects) {
    if (o.name.type != rcss::ObjectType::Player) continue;
    if (o.name.team == "TestTeam" && !o.name.unum && std::fabs(*o.dist - 60.3) < 1e-9) far_goalie = true;
    if (o.name.unum == 2 && std::fabs(*o.dist - 14.9) < 1e-9) near_mate = true;
  }
  EXPECT_TRUE(far_goalie);  // capture: ((p "TestTeam") 60.3 -1)
  EXPECT_TRUE(near_mate);
  EXPECT_NE(see.to_string().find("((l l) 62.8 -88)"), std::string::npos) << see.to_string();  // capture: same
}

TEST(SimSensor, CloseObjectsBehindAreUpperCase) {
  Engine e(quiet_params());
  e.set_team_name(Side::Left, "TestTeam");
  e.set_team_name(Side::Right, "OtherTeam");
  ASSERT_TRUE(e.add_player(Side::Left, true).ok());  // (-3,-37)
  ASSERT_TRUE(e.add_player(Side::Left).ok());        // (-6,-37): 3 m behind
  ASSERT_TRUE(e.add_player(Side::Right).ok());       // (3,-37): 6 m ahead
  Sensors s;
  rcss::See see;
  s.see(e, Side::Left, 1, see);
  const std::string t = see.to_string();
  EXPECT_NE(t.find("((P) 3 180)"), std::string::npos) << t;
  EXPECT_NE(t.find("((p \"OtherTeam\" 1) 6 0 0 0 0 0)"), std::string::npos) << t;
  EXPECT_NE(t.find("((f c t) 4.3 45 0 0)"), std::string::npos) << t;
  EXPECT_NE(t.find("((f t r 10) 13.2 -9 0 0)"), std::string::npos) << t;
  // goalie at (-50,0) facing the field: the left goal 2.5 m behind is (G)
  ASSERT_TRUE(e.place_player(Side::Left, 1, {-50, 0}, 0.0).ok());
  s.see(e, Side::Left, 1, see);
  EXPECT_NE(see.to_string().find("((G) 2.5 180)"), std::string::npos) << see.to_string();
}

TEST(SimSensor, LowQualityWithoutSynchSeeGivesDirectionsOnly) {
  Engine e(quiet_params());
  ASSERT_TRUE(e.add_player(Side::Left).ok());
  ASSERT_TRUE(e.set_synch_see(Side::Left, 1, false).ok());
  ASSERT_EQ(e.queue(Side::Left, 1, cmd::Move{-10, 0}), CommandResult::Executed);
  EXPECT_EQ(e.queue(Side::Left, 1, cmd::ChangeView{ViewWidth::Normal, ViewQuality::Low}), CommandResult::Executed);
  EXPECT_EQ(Sensors::see_interval_ms(*e.find_player(Side::Left, 1), e.server_param()), 75);
  Sensors s;
  rcss::See see;
  s.see(e, Side::Left, 1, see);
  const std::string t = see.to_string();
  EXPECT_EQ(t.rfind("(see 0 ((f c) 0) ((f r t) -29) ((f r b) 29)", 0), 0u) << t;  // 90 deg cone, no distances
  for (const rcss::SeenObject& o : see.objects) EXPECT_FALSE(o.dist.has_value());
}

TEST(SimSensor, UnumIsDroppedBeyondFortyMetres) {
  Engine e(quiet_params());
  e.set_team_name(Side::Left, "A");
  e.set_team_name(Side::Right, "B");
  ASSERT_TRUE(e.add_player(Side::Left).ok());
  ASSERT_TRUE(e.add_player(Side::Right).ok());
  ASSERT_TRUE(e.add_player(Side::Right).ok());
  ASSERT_TRUE(e.add_player(Side::Right).ok());
  ASSERT_TRUE(e.place_player(Side::Left, 1, {-40, 0}, 0.0).ok());
  ASSERT_TRUE(e.place_player(Side::Right, 1, {-30, 0}, 0.0).ok());  // 10 m: always full
  ASSERT_TRUE(e.place_player(Side::Right, 2, {-10, 2}, 0.0).ok());  // ~30 m: sometimes
  ASSERT_TRUE(e.place_player(Side::Right, 3, {10, -3}, 0.0).ok());  // 50 m: never
  Sensors s(3);
  rcss::See see;
  int with_unum[4] = {0, 0, 0, 0};
  const int n = 400;
  for (int k = 0; k < n; ++k) {
    s.see(e, Side::Left, 1, see);
    for (const rcss::SeenObject& o : see.objects)
      if (o.name.type == rcss::ObjectType::Player && o.name.unum) {
        ++with_unum[*o.name.unum];
        EXPECT_TRUE(o.dist_chg.has_value());
        EXPECT_TRUE(o.body_dir.has_value());
      }
  }
  EXPECT_EQ(with_unum[1], n);
  EXPECT_GT(with_unum[2], n / 5);
  EXPECT_LT(with_unum[2], n * 4 / 5);
  EXPECT_EQ(with_unum[3], 0);
}

TEST(SimSensor, SynchSeeTimingFollowsTheViewWidth) {
  Engine e(quiet_params());
  ASSERT_TRUE(e.add_player(Side::Left).ok());
  Sensors s;
  auto pattern = [&] {
    std::string r;
    for (int i = 0; i < 6; ++i) r += s.see_due(*e.find_player(Side::Left, 1)) ? 'x' : '.';
    return r;
  };
  EXPECT_EQ(pattern(), "x.x.x.");  // normal
  e.queue(Side::Left, 1, cmd::ChangeView{ViewWidth::Narrow, ViewQuality::High});
  EXPECT_EQ(pattern(), "xxxxxx");
  e.step();
  e.queue(Side::Left, 1, cmd::ChangeView{ViewWidth::Wide, ViewQuality::High});
  EXPECT_EQ(pattern(), "x..x..");
  EXPECT_DOUBLE_EQ(e.find_player(Side::Left, 1)->visible_angle(90.0), 180.0);
  EXPECT_EQ(e.queue(Side::Left, 1, cmd::ChangeView{ViewWidth::Wide, ViewQuality::Low}), CommandResult::NotAllowed);
}

TEST(SimSensor, SenseBodyAndFullstateAfterTwoTurnsAndADashMatchTheCapture) {
  Engine e(quiet_params());
  ASSERT_TRUE(e.add_player(Side::Left).ok());
  ASSERT_EQ(e.queue(Side::Left, 1, cmd::Move{-10, 0}), CommandResult::Executed);
  e.kick_off();
  e.step();
  e.queue(Side::Left, 1, cmd::Turn{30});
  e.step();
  e.queue(Side::Left, 1, cmd::Turn{30});
  e.step();
  e.queue(Side::Left, 1, cmd::Dash{100, 0});
  e.step();
  Sensors s;
  // capture: speed 0.26 with player_rand noise; noiseless it is 0.6 * 0.4 = 0.24
  EXPECT_EQ(s.sense_body(e, Side::Left, 1).to_string(),
            "(sense_body 4 (view_mode high normal) (stamina 7945 1 130555) (speed 0.24 0) (head_angle 0) (kick 0) "
            "(dash 1) (turn 2) (say 0) (turn_neck 0) (catch 0) (move 1) (change_view 0) (change_focus 0) "
            "(arm (movable 0) (expires 0) (target 0 0) (count 0)) (focus (target none) (count 0)) "
            "(tackle (expires 0) (count 0)) (collision none) (foul (charged 0) (card none)) (focus_point 0 0))");
  EXPECT_EQ(s.fullstate(e, Side::Left, 1).to_string(),
            "(fullstate 4 (pmode kick_off_l) (vmode high normal) (count 0 1 2 0 1 0 0 0 0) "
            "(arm (movable 0) (expires 0) (target 0 0) (count 0)) (score 0 0) ((b) 0 0 0 0) "
            "((p l 1 0) -9.7 0.519615 0.12 0.207846 60 0 (focus_point 0 0) (stamina 7945 1 1 130555)))");
}

rcss::SenseBody s_sense(const Engine& e) { return Sensors{}.sense_body(e, Side::Left, 1); }

TEST(SimSensor, PointToShowsInSenseBodyLikeTheCapture) {
  Engine e(quiet_params());
  ASSERT_TRUE(e.add_player(Side::Left).ok());
  ASSERT_TRUE(e.place_player(Side::Left, 1, {-8, 12.87}, 92.0).ok());
  e.kick_off();
  e.queue(Side::Left, 1, cmd::TurnNeck{45});
  e.queue(Side::Left, 1, cmd::PointTo{true, 10, 20});
  e.step();
  const rcss::SenseBody sb = s_sense(e);
  ASSERT_TRUE(sb.arm.has_value());
  EXPECT_EQ(sb.arm->movable, 4);   // capture: (arm (movable 4) (expires 19) (target 10 20) (count 1))
  EXPECT_EQ(sb.arm->expires, 19);
  EXPECT_EQ(sb.arm->target_dist, 10);
  EXPECT_EQ(sb.arm->target_dir, 20);
  EXPECT_EQ(sb.head_angle, 45);
}

TEST(SimSensor, HearDeliversSaysNextCycleWithinFiftyMetresOnePerTeam) {
  Engine e(quiet_params());
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(e.add_player(Side::Left).ok());
  ASSERT_TRUE(e.add_player(Side::Right).ok());
  ASSERT_TRUE(e.place_player(Side::Left, 1, {0, 0}, 0.0).ok());
  ASSERT_TRUE(e.place_player(Side::Left, 2, {0, 10}, 0.0).ok());   // 10 m below: dir +90
  ASSERT_TRUE(e.place_player(Side::Left, 3, {-5, -5}, 0.0).ok());
  ASSERT_TRUE(e.place_player(Side::Right, 1, {49, 40}, 0.0).ok()); // > 50 m from left 2
  e.kick_off();
  e.queue(Side::Left, 1, cmd::Say{"hi_from_1"});
  e.queue(Side::Left, 3, cmd::Say{"pass"});
  std::vector<HeardMessage> heard;
  e.hear(Side::Left, 2, heard);
  EXPECT_TRUE(heard.empty());  // not before the next cycle
  e.step();
  e.hear(Side::Left, 2, heard);
  ASSERT_EQ(heard.size(), 1u);  // hear capacity: one teammate message per cycle
  EXPECT_TRUE(heard[0].teammate);
  const rcss::Hear h = Sensors::player_hear(heard[0]);
  EXPECT_TRUE(h.to_string() == "(hear 1 -90 our 1 \"hi_from_1\")" ||
              h.to_string() == "(hear 1 -108 our 3 \"pass\")") << h.to_string();
  e.hear(Side::Left, 1, heard);
  ASSERT_EQ(heard.size(), 2u);  // own message + teammate 3
  EXPECT_EQ(Sensors::player_hear(heard[0]).to_string(), "(hear 1 self \"hi_from_1\")");
  e.hear(Side::Right, 1, heard);
  EXPECT_TRUE(heard.empty());  // out of audio_cut_dist
  EXPECT_EQ(Sensors::referee_hear(RefereeMessage{0, "kick_off_l"}).to_string(), "(hear 0 referee kick_off_l)");
}

TEST(SimSensor, CoachMessagesReachEveryPlayerAndTheCoachHearsSays) {
  Engine e(quiet_params());
  e.set_team_name(Side::Left, "TestTeam");
  ASSERT_TRUE(e.add_player(Side::Left, true).ok());
  ASSERT_TRUE(e.add_player(Side::Right).ok());
  e.kick_off();
  e.coach_say(CoachId::OnlineLeft, "(freeform \"go\")");
  e.queue(Side::Left, 1, cmd::Say{"hi_from_1"});
  ASSERT_EQ(e.says_this_cycle().size(), 1u);
  EXPECT_EQ(Sensors::coach_hear(e, e.says_this_cycle()[0]).to_string(),
            "(hear 0 (p \"TestTeam\" 1 goalie) \"hi_from_1\")");  // capture section 9
  e.step();
  std::vector<HeardMessage> heard;
  e.hear(Side::Right, 1, heard);
  ASSERT_EQ(heard.size(), 2u);  // the coach and the opponent 6 m away
  EXPECT_EQ(Sensors::player_hear(heard[0]).to_string(), "(hear 1 online_coach_left (freeform \"go\"))");
  EXPECT_EQ(Sensors::player_hear(heard[1]).to_string(), "(hear 1 180 opp \"hi_from_1\")");
}

}  // namespace
}  // namespace fs::sim

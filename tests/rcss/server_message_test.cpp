#include "fs/rcss/server_message.h"

#include <gtest/gtest.h>

#include "capture_util.h"

namespace fs::rcss {
namespace {

using testing::data_file;

// Every line parses, formats back to exactly the same text, and re-parses to an equal value.
void expect_identity(const std::vector<testing::CapturedLine>& lines, const std::string& file) {
  ASSERT_FALSE(lines.empty()) << file;
  ServerMessageParser parser;
  for (const auto& l : lines) {
    auto m = parser.parse(l.message);
    ASSERT_TRUE(m.ok()) << file << ":" << l.line_no << ": " << m.error().to_string() << "\n" << l.message;
    const std::string text = to_string(*m);
    EXPECT_EQ(text, l.message) << file << ":" << l.line_no;
    auto again = parse_server_message(text);
    ASSERT_TRUE(again.ok()) << again.error().to_string();
    EXPECT_TRUE(*again == *m) << file << ":" << l.line_no;
    EXPECT_EQ(message_name(*m), l.message.substr(1, l.message.find_first_of(" )") - 1));
  }
}

TEST(ServerMessages, CapturedSubsetRoundTripsByteForByte) {
  const std::string file = data_file("captured_subset.txt");
  auto lines = testing::read_message_lines(file);
  ASSERT_TRUE(lines.has_value()) << "missing " << file;
  EXPECT_GE(lines->size(), 50u);
  expect_identity(*lines, file);
}

TEST(ServerMessages, SyntheticFormsRoundTripByteForByte) {
  const std::string file = data_file("synthetic_messages.txt");
  auto lines = testing::read_message_lines(file);
  ASSERT_TRUE(lines.has_value()) << "missing " << file;
  expect_identity(*lines, file);
}

TEST(ServerMessages, FullCaptureParsesAndRoundTrips) {
  auto shared = testing::env("FS_SHARED_DIR");
  if (!shared) GTEST_SKIP() << "FS_SHARED_DIR not set: the full rcssserver capture is not available";
  const std::string file = *shared + "/rcss/captured-messages.txt";
  auto lines = testing::read_recv_lines(file);
  if (!lines) GTEST_SKIP() << file << " not found";
  EXPECT_GE(lines->size(), 100u);
  expect_identity(*lines, file);
}

template <class T>
T get(std::string_view text) {
  auto m = parse_server_message(text);
  EXPECT_TRUE(m.ok()) << (m.ok() ? "" : m.error().to_string());
  if (!m.ok() || !std::holds_alternative<T>(*m)) {
    ADD_FAILURE() << "not the expected type: " << text;
    return T{};
  }
  return std::get<T>(*m);
}

TEST(ServerMessages, InitForms) {
  const auto p = get<InitReply>("(init l 1 before_kick_off)");
  EXPECT_EQ(p.kind, InitReply::Kind::Player);
  EXPECT_EQ(p.side, Side::Left);
  EXPECT_EQ(p.unum, 1);
  EXPECT_EQ(p.play_mode, PlayMode::BeforeKickOff);
  EXPECT_EQ(get<InitReply>("(init r ok)").kind, InitReply::Kind::OnlineCoach);
  EXPECT_EQ(get<InitReply>("(init ok)").kind, InitReply::Kind::OfflineCoach);
  const auto r = get<ReconnectReply>("(reconnect r play_on)");
  EXPECT_EQ(r.side, Side::Right);
  EXPECT_EQ(r.play_mode, PlayMode::PlayOn);
  EXPECT_FALSE(parse_server_message("(init x 1 play_on)").ok());
  EXPECT_FALSE(parse_server_message("(init l 1 no_such_mode)").ok());
}

TEST(ServerMessages, OkErrorWarning) {
  const auto ok = get<OkMessage>("(ok clang (ver 8 8))");
  EXPECT_EQ(ok.what, "clang");
  ASSERT_EQ(ok.args.size(), 1u);
  EXPECT_EQ(ok.args[0], "(ver 8 8)");
  EXPECT_EQ(get<OkMessage>("(ok eye on)").args, std::vector<std::string>{"on"});
  EXPECT_EQ(get<ErrorMessage>("(error illegal_command_form)").what, "illegal_command_form");
  EXPECT_EQ(get<WarningMessage>("(warning moving_to_opponent_field)").what, "moving_to_opponent_field");
  EXPECT_EQ(get<ScoreMessage>("(score 27 0 2)").their, 2);
}

TEST(ServerMessages, SenseBodyFields) {
  const auto b = get<SenseBody>(
      "(sense_body 26 (view_mode high narrow) (stamina 7335 1 129565) (speed 0.26 -38) (head_angle 45) (kick 0) "
      "(dash 17) (turn 4) (say 1) (turn_neck 1) (catch 0) (move 1) (change_view 1) (change_focus 0) (arm (movable 4) "
      "(expires 19) (target 10 20) (count 1)) (focus (target l 2) (count 1)) (tackle (expires 9) (count 1)) "
      "(collision (ball) (post)) (foul (charged 3) (card yellow)) (focus_point 5 -10))");
  EXPECT_EQ(b.time, 26);
  EXPECT_EQ(b.view_width, ViewWidth::Narrow);
  EXPECT_EQ(b.view_quality, ViewQuality::High);
  EXPECT_EQ(b.stamina, 7335);
  EXPECT_EQ(b.stamina_capacity, 129565);
  EXPECT_DOUBLE_EQ(b.speed_amount, 0.26);
  EXPECT_EQ(b.speed_dir, -38);
  EXPECT_EQ(b.head_angle, 45);
  EXPECT_EQ(b.dash, 17);
  EXPECT_EQ(b.change_focus, 0);
  ASSERT_TRUE(b.arm && b.focus && b.tackle && b.collision && b.foul);
  EXPECT_EQ(b.arm->movable, 4);
  EXPECT_EQ(b.arm->target_dir, 20);
  EXPECT_EQ(b.focus->side, Side::Left);
  EXPECT_EQ(b.focus->unum, 2);
  EXPECT_EQ(b.tackle->expires, 9);
  EXPECT_TRUE(b.collision->ball);
  EXPECT_FALSE(b.collision->player);
  EXPECT_TRUE(b.collision->post);
  EXPECT_EQ(b.foul->charged, 3);
  EXPECT_EQ(b.foul->card, Card::Yellow);
  EXPECT_EQ(b.focus_point_dir, -10);
}

TEST(ServerMessages, SeeObjectLayouts) {
  const auto s = get<See>(
      "(see 30 ((f c) 10 -32 0 0) ((f b l 20) 28.8 -22 -0 -0) ((g r) 62.8 -32) ((f r t) -29) ((b) 5.5 3 .5 -1e-1) "
      "((p \"TestTeam\" 1 goalie) 10 20 0.5 1 30 40 50 k) ((p \"Other\" 4) 9 11 35 t) ((p \"Other\") 40 3) "
      "((p) 60 -10) ((P) 3 180) ((G) 2.5 180) ((l b) 30.9 43))");
  ASSERT_EQ(s.objects.size(), 12u);
  EXPECT_EQ(s.objects[0].name.type, ObjectType::Flag);
  EXPECT_EQ(kLandmarks[s.objects[0].name.landmark].name, "f c");
  EXPECT_TRUE(std::signbit(*s.objects[1].dist_chg));
  EXPECT_EQ(s.objects[2].name.type, ObjectType::Goal);
  EXPECT_EQ(kLandmarks[s.objects[2].name.landmark].pos, Vector2D(52.5, 0));
  EXPECT_FALSE(s.objects[3].dist.has_value());
  EXPECT_EQ(s.objects[3].dir, -29);
  EXPECT_DOUBLE_EQ(*s.objects[4].dist_chg, 0.5);
  EXPECT_DOUBLE_EQ(*s.objects[4].dir_chg, -0.1);
  const SeenObject& g = s.objects[5];
  EXPECT_EQ(g.name.team, "TestTeam");
  EXPECT_EQ(g.name.unum, 1);
  EXPECT_TRUE(g.name.goalie);
  EXPECT_EQ(g.body_dir, 30);
  EXPECT_EQ(g.head_dir, 40);
  EXPECT_EQ(g.point_dir, 50);
  EXPECT_EQ(g.action, ActionFlag::Kick);
  EXPECT_EQ(s.objects[6].point_dir, 35);
  EXPECT_EQ(s.objects[6].action, ActionFlag::Tackle);
  EXPECT_FALSE(s.objects[7].name.unum.has_value());
  EXPECT_TRUE(s.objects[8].name.team.empty());
  EXPECT_TRUE(s.objects[9].name.close);
  EXPECT_EQ(s.objects[9].name.type, ObjectType::Player);
  EXPECT_TRUE(s.objects[10].name.close);
  EXPECT_EQ(s.objects[10].name.type, ObjectType::Goal);
  EXPECT_EQ(s.objects[11].name.type, ObjectType::Line);
  EXPECT_EQ(s.objects[11].name.line, LineId::Bottom);
}

TEST(ServerMessages, SeeRejectsBadObjects) {
  EXPECT_FALSE(parse_server_message("(see 1 ((f x y) 10 0))").ok());          // unknown flag
  EXPECT_FALSE(parse_server_message("(see 1 ((f c) 10 0 1 2 3 4))").ok());    // body dirs on a flag
  EXPECT_FALSE(parse_server_message("(see 1 ((b) 1 2 3))").ok());             // 3 numbers on the ball
  EXPECT_FALSE(parse_server_message("(see 1 ((p \"a\" x) 1 2))").ok());       // bad unum
  EXPECT_FALSE(parse_server_message("(see 1 ((p \"a\" 1) 1 2 z))").ok());     // bad marker
  EXPECT_FALSE(parse_server_message("(see 1 ((b)))").ok());                   // no fields
  EXPECT_FALSE(parse_server_message("(see x)").ok());
  auto e = parse_server_message("(see 1 ((f c) 10 0) ((q) 1 2))");
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.error().offset, 21);
  EXPECT_NE(e.error().message.find("unknown object"), std::string::npos);
}

TEST(ServerMessages, HearForms) {
  auto h = get<Hear>("(hear 0 referee kick_off_l)");
  EXPECT_EQ(h.sender, Hear::Sender::Referee);
  EXPECT_EQ(h.message, "kick_off_l");
  EXPECT_EQ(h.form, Hear::Form::Bare);
  h = get<Hear>("(hear 25 self \"hello\")");
  EXPECT_EQ(h.sender, Hear::Sender::Self);
  EXPECT_EQ(h.form, Hear::Form::Quoted);
  h = get<Hear>("(hear 4 179 our 1 \"hi_from_1\")");
  EXPECT_EQ(h.sender, Hear::Sender::Our);
  EXPECT_EQ(h.dir, 179);
  EXPECT_EQ(h.unum, 1);
  EXPECT_EQ(h.message, "hi_from_1");
  h = get<Hear>("(hear 9 -14 opp \"pass\")");
  EXPECT_EQ(h.sender, Hear::Sender::Opp);
  EXPECT_FALSE(h.unum.has_value());
  h = get<Hear>("(hear 9 -14 our 3)");
  EXPECT_EQ(h.unum, 3);
  EXPECT_FALSE(h.message.has_value());
  h = get<Hear>("(hear 3 (p \"TestTeam\" 1 goalie) \"hi\")");
  EXPECT_EQ(h.sender, Hear::Sender::Player);
  EXPECT_EQ(h.team, "TestTeam");
  EXPECT_TRUE(h.goalie);
  h = get<Hear>("(hear 7 online_coach_right (freeform \"x y\"))");
  EXPECT_EQ(h.sender, Hear::Sender::OnlineCoachRight);
  EXPECT_EQ(h.form, Hear::Form::List);
  EXPECT_EQ(h.message, "(freeform \"x y\")");
  EXPECT_EQ(get<Hear>("(hear 7 coach \"go\")").sender, Hear::Sender::Trainer);
  EXPECT_FALSE(parse_server_message("(hear 7 nobody \"go\")").ok());
  EXPECT_FALSE(parse_server_message("(hear 7 self \"a\" \"b\")").ok());
  EXPECT_FALSE(parse_server_message("(hear 7 self)").ok());
}

TEST(ServerMessages, FullStateFields) {
  const auto f = get<FullState>(
      "(fullstate 31 (pmode kick_off_l) (vmode high narrow) (count 0 17 4 0 1 1 1 1 0) (arm (movable 0) (expires 14) "
      "(target 9.98428 20) (count 1)) (score 0 0) ((b) 0 0 0 0) ((p l 1 0) -7.98137 12.8666 -4.6325e-05 -3.86614e-07 "
      "92.0288 45 9.98428 0.348514 (focus_point 0 0) (stamina 7560 1 1 129340) k) ((p r 2 g 5) 1 2 3 4 5 6 "
      "(stamina 1 0.5 0.25 9) t y))");
  EXPECT_EQ(f.time, 31);
  EXPECT_EQ(f.play_mode, "kick_off_l");
  EXPECT_EQ(f.view_width, ViewWidth::Narrow);
  EXPECT_EQ(f.count.dash, 17);
  EXPECT_EQ(f.count.change_focus, 0);
  ASSERT_TRUE(f.arm.has_value());
  EXPECT_EQ(f.arm->expires, 14);
  ASSERT_EQ(f.players.size(), 2u);
  EXPECT_DOUBLE_EQ(f.players[0].vx, -4.6325e-05);
  EXPECT_DOUBLE_EQ(*f.players[0].arm_dir, 0.348514);
  EXPECT_EQ(f.players[0].action, ActionFlag::Kick);
  EXPECT_EQ(f.players[0].stamina_capacity, 129340);
  EXPECT_EQ(f.players[1].side, Side::Right);
  EXPECT_TRUE(f.players[1].goalie);
  EXPECT_EQ(f.players[1].type, 5);
  EXPECT_FALSE(f.players[1].focus_point_dist.has_value());
  EXPECT_EQ(f.players[1].card, Card::Yellow);
  EXPECT_FALSE(parse_server_message("(fullstate 1 (pmode play_on) ((p l 1 0) 1 2 3 4 5 6 (stamina 1 1 1)))").ok());
}

TEST(ServerMessages, SeeGlobalFields) {
  const auto s = get<SeeGlobal>(
      "(see_global 0 ((g r) 52.5 0) ((b) 0 0 0 0) ((p \"TestTeam\" 1 goalie) -3 -37 0 0 10 20))");
  ASSERT_EQ(s.objects.size(), 3u);
  EXPECT_FALSE(s.objects[0].vx.has_value());
  EXPECT_EQ(s.objects[2].name.unum, 1);
  EXPECT_EQ(s.objects[2].y, -37);
  EXPECT_EQ(s.objects[2].neck, 20);
}

TEST(ServerMessages, MalformedInputIsATypedError) {
  const std::string cases[] = {"",
                               "(",
                               "(see 1 ((f c) 10 0)",
                               "(sense_body 1 (view_mode high normal)",
                               "(sense_body 1)",
                               "(sense_body 1 (view_mode huge normal) (stamina 1 1) (speed 0 0) (head_angle 0))",
                               "(sense_body 1.5 (view_mode high normal) (stamina 1 1) (speed 0 0) (head_angle 0))",
                               "(hear 1 referee play_on)(hear 2 referee play_on)",
                               "(whatever 1 2)",
                               "((see) 1)",
                               "(score 1 2)",
                               "(think 1)",
                               "(see 1 ((f c) 1e) )",
                               std::string("(see 1 ((f c) 1\0 2))", 20),
                               std::string(100000, '('),
                               "(server_param (half_time x))"};
  for (const auto& c : cases) {
    auto m = parse_server_message(c);
    EXPECT_FALSE(m.ok()) << c.substr(0, 80);
    if (!m.ok()) {
      EXPECT_FALSE(m.error().message.empty());
    }
  }
}

TEST(ServerMessages, TrailingNulIsAccepted) {
  const std::string text("(think)\0", 8);
  auto m = parse_server_message(text);
  ASSERT_TRUE(m.ok());
  EXPECT_TRUE(std::holds_alternative<ThinkMessage>(*m));
}

}  // namespace
}  // namespace fs::rcss

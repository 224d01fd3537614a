// WorldModel: localisation through the whole update path, mirroring for the right side, fullstate, ball
// velocity estimates, dead reckoning, referee messages.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "fs/rcss/fullstate.h"
#include "fs/rcss/see.h"
#include "fs/rcss/sense_body.h"
#include "fs/world/kick_model.h"
#include "fs/world/rcss_adapter.h"
#include "fs/world/world_model.h"

namespace fs::world {
namespace {

std::string data_path(const std::string& name) {
  const char* dir = std::getenv("FS_TEST_DATA");
  return std::string(dir ? dir : "tests/data") + "/world/" + name;
}

std::string read_line(const std::string& name, int index = 0) {
  std::ifstream in(data_path(name));
  std::string line;
  int i = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("case", 0) == 0) continue;
    if (i++ == index) return line;
  }
  ADD_FAILURE() << "no line " << index << " in " << name;
  return {};
}

BodyPercept still_body(int time, double neck = 0.0) {
  BodyPercept b;
  b.time = time;
  b.neck = neck;
  return b;
}

TEST(WorldModel, LeftPlayerLocalisesAndSeesTheBallAtTheCentre) {
  WorldModel wm;
  wm.on_init(SideId::Left, 1, rcss::PlayMode::BeforeKickOff, "TestTeam", false);
  auto sb = rcss::SenseBody::parse(read_line("sense_body_0.txt"));
  ASSERT_TRUE(sb.ok()) << sb.error().to_string();
  wm.update_body(to_percept(*sb));
  auto see = rcss::See::parse(read_line("localization_cases.txt", 0));
  ASSERT_TRUE(see.ok());
  wm.update_see(to_percept(*see));
  ASSERT_TRUE(wm.self().pos);
  EXPECT_LT(wm.self().pos->dist({-10.0, 0.0}), 0.3);
  EXPECT_LT(std::abs(wm.self().body), 1.0);
  ASSERT_TRUE(wm.ball().pos);
  EXPECT_LT(wm.ball().pos->dist({0.0, 0.0}), 0.6);
  EXPECT_EQ(wm.ball().pos_count, 0);
}

TEST(WorldModel, RightPlayerWorksInItsOwnFrameAndSeesOpponentsMirrored) {
  // Client C of the capture: OtherTeam (right side) at global (10, -3), head 178.2 deg global.
  WorldModel wm;
  wm.on_init(SideId::Right, 1, rcss::PlayMode::BeforeKickOff, "OtherTeam", false);
  wm.update_body(still_body(4));
  auto see = rcss::See::parse(read_line("localization_cases.txt", 4));
  ASSERT_TRUE(see.ok());
  wm.update_see(to_percept(*see));
  ASSERT_TRUE(wm.self().pos);
  EXPECT_LT(wm.self().pos->dist({-10.0, 3.0}), 0.5) << wm.self().pos->x << "," << wm.self().pos->y;
  EXPECT_NEAR(normalize_deg(wm.self().body - (178.222 - 180.0)), 0.0, 2.0);
  EXPECT_LT(wm.to_global(*wm.self().pos).dist({10.0, -3.0}), 0.5);
  // TestTeam 2 stood at global (-5, 0): (5, 0) in C's frame, i.e. in C's attacking half.
  const auto& opp = wm.opponents()[2];
  ASSERT_TRUE(opp.pos);
  EXPECT_LT(opp.pos->dist({5.0, 0.0}), 2.0) << opp.pos->x << "," << opp.pos->y;
  EXPECT_EQ(wm.opponent_team_name().value_or(""), "TestTeam");
  // The far TestTeam player without a number is kept apart, on the opponents' side of the field.
  ASSERT_FALSE(wm.unknown_players().empty());
  EXPECT_EQ(wm.unknown_players()[0].teammate, std::optional<bool>(false));
}

TEST(WorldModel, FullstateIsConvertedToTheOwnFrameAndCanBeIgnored) {
  auto fs = rcss::FullState::parse(read_line("fullstate_3players.txt"));
  ASSERT_TRUE(fs.ok()) << fs.error().to_string();
  WorldModel wm;
  wm.on_init(SideId::Right, 1, rcss::PlayMode::PlayOn, "OtherTeam", false);
  wm.update_body(still_body(44));
  wm.update_fullstate(to_percept(*fs));
  ASSERT_TRUE(wm.self().pos);
  EXPECT_NEAR(wm.self().pos->x, -10.0, 1e-9);
  EXPECT_NEAR(wm.self().pos->y, 3.0, 1e-9);
  EXPECT_NEAR(wm.self().body, normalize_deg(178.222 + 180.0), 1e-9);
  ASSERT_TRUE(wm.ball().pos);
  EXPECT_NEAR(wm.ball().pos->x, -23.2284, 1e-9);
  // The left team's goalie is an opponent at its own goal: +49 in our frame.
  ASSERT_TRUE(wm.opponents()[1].pos);
  EXPECT_NEAR(wm.opponents()[1].pos->x, 49.0523, 1e-9);
  EXPECT_TRUE(wm.opponents()[1].goalie);
  EXPECT_TRUE(wm.using_fullstate());

  WorldModel blind(WorldModelOptions{.ignore_fullstate = true});
  blind.on_init(SideId::Right, 1, rcss::PlayMode::PlayOn, "OtherTeam", false);
  blind.update_body(still_body(44));
  blind.update_fullstate(to_percept(*fs));
  EXPECT_FALSE(blind.self().pos);
  EXPECT_FALSE(blind.ball().pos);
}

// A see with a few exact flags around `pos` (head = body = 0, neck 0) plus extra objects.
SeePercept exact_see(int time, Vector2D pos) {
  SeePercept s;
  s.time = time;
  for (Vector2D f : {Vector2D{0, 0}, Vector2D{52.5, -34}, Vector2D{52.5, 34}, Vector2D{52.5, 0}}) {
    const Vector2D r = f - pos;
    s.flags.push_back({f, r.length(), r.dir_deg()});
  }
  return s;
}

TEST(WorldModel, BallVelocityFromDistChgAndDirChg) {
  WorldModel wm;
  wm.on_init(SideId::Left, 5, rcss::PlayMode::PlayOn, "A", false);
  wm.update_body(still_body(10));
  const Vector2D self{-20.0, 5.0}, ball{-12.0, 11.0}, vel{0.8, -0.5};
  SeePercept s = exact_see(10, self);
  // Inverse of the server's fields: radial rate and angular rate (deg) of the relative motion.
  const Vector2D r = ball - self;
  const Vector2D e = r / r.length();
  SeenBall b;
  b.dist = r.length();
  b.dir = r.dir_deg();
  b.dist_chg = vel.dot(e);
  b.dir_chg = e.cross(vel) / r.length() * kRadToDeg;
  s.ball = b;
  wm.update_see(s);
  ASSERT_TRUE(wm.ball().pos);
  EXPECT_LT(wm.ball().pos->dist(ball), 1e-6);
  EXPECT_NEAR(wm.ball().vel.x, vel.x, 1e-6);
  EXPECT_NEAR(wm.ball().vel.y, vel.y, 1e-6);
  // One cycle later without a see: the ball moved by its velocity and decayed (ball_decay 0.94).
  wm.update_body(still_body(11));
  EXPECT_NEAR(wm.ball().pos->x, ball.x + vel.x, 1e-6);
  EXPECT_NEAR(wm.ball().vel.x, vel.x * 0.94, 1e-6);
  EXPECT_EQ(wm.ball().pos_count, 1);
}

TEST(WorldModel, BallVelocityFromSuccessivePositionsWhenNoMotionFields) {
  WorldModel wm;
  wm.on_init(SideId::Left, 5, rcss::PlayMode::PlayOn, "A", false);
  const Vector2D self{-20.0, 5.0};
  Vector2D ball{-10.0, 0.0};
  const Vector2D v0{1.0, 0.5};
  for (int t = 0; t < 3; ++t) {
    wm.update_body(still_body(t));
    SeePercept s = exact_see(t, self);
    const Vector2D r = ball - self;
    SeenBall b;
    b.dist = r.length();
    b.dir = r.dir_deg();
    s.ball = b;
    wm.update_see(s);
    ball += v0 * std::pow(0.94, t + 1);  // truth for the next cycle: moves by the decayed velocity
  }
  // After the third see the estimate is the velocity after two decays.
  EXPECT_NEAR(wm.ball().vel.x, v0.x * std::pow(0.94, 3), 0.02);
  EXPECT_NEAR(wm.ball().vel.y, v0.y * std::pow(0.94, 3), 0.02);
}

SeenBall seen_at_rest(Vector2D self, Vector2D ball) {
  const Vector2D r = ball - self;
  SeenBall b;
  b.dist = r.length();
  b.dir = r.dir_deg();
  b.dist_chg = 0.0;
  b.dir_chg = 0.0;
  return b;
}

// Cycle 10: our 7 at `self` sees the ball at rest at `ball`; `body` is the cycle's sense_body.
WorldModel sees_ball_at_rest(BodyPercept& body, Vector2D self, Vector2D ball) {
  WorldModel wm;
  wm.on_init(SideId::Left, 7, rcss::PlayMode::PlayOn, "A", false);
  body.time = 10;
  wm.update_body(body);
  auto see = exact_see(10, self);
  see.ball = seen_at_rest(self, ball);
  wm.update_see(see);
  return wm;
}

TEST(WorldModel, OwnKickSetsTheBallVelocityFromTheKickModel) {
  BodyPercept body;
  const Vector2D self{-10.0, 4.0}, ball{-9.4, 4.0};
  WorldModel wm = sees_ball_at_rest(body, self, ball);
  ASSERT_TRUE(wm.kickable());
  wm.note_kick(100.0, 0.0);
  body.time = 11;
  body.kick_count = 1;  // the server counted the kick
  wm.update_body(body);
  // rate = 0.027 (1 - 0.25 (0.6 - 0.385) / 0.7) = 0.024927; the ball moved with 2.4927 and decayed by 0.94.
  const double v = 100.0 * 0.027 * (1.0 - 0.25 * (0.6 - 0.385) / 0.7);
  EXPECT_NEAR(wm.ball().pos->x, ball.x + v, 1e-6);
  EXPECT_NEAR(wm.ball().vel.x, v * 0.94, 1e-6);
  EXPECT_NEAR(wm.ball().vel.y, 0.0, 1e-9);
}

TEST(WorldModel, LostKickLeavesTheBallWhereItWas) {
  BodyPercept body;
  const Vector2D self{-10.0, 4.0}, ball{-9.4, 4.0};
  WorldModel wm = sees_ball_at_rest(body, self, ball);
  wm.note_kick(100.0, 0.0);
  body.time = 11;  // kick_count still 0: the command arrived too late
  wm.update_body(body);
  EXPECT_NEAR(wm.ball().vel.length(), 0.0, 1e-9);
  EXPECT_NEAR(wm.ball().pos->x, ball.x, 1e-9);
}

TEST(WorldModel, KickModelCapsTheVelocityAtBallSpeedMax) {
  rcss::ServerParam sp;
  PlayerTypeParams t;
  const Vector2D v = ball_velocity_after_kick(sp, t, {0.4, 0.0}, {2.5, 0.0}, 0.0, 100.0, 0.0);
  EXPECT_NEAR(v.length(), sp.ball_speed_max, 1e-9);
}

TEST(WorldModel, DeadReckoningUsesVelocityBeforeDecay) {
  WorldModel wm;
  wm.on_init(SideId::Left, 5, rcss::PlayMode::PlayOn, "A", false);
  wm.update_body(still_body(1));
  wm.update_see(exact_see(1, {-20.0, 5.0}));
  BodyPercept b = still_body(2);
  b.speed = 0.4;  // reported after decay 0.4: the step moved 1.0 m
  b.speed_dir = 0.0;
  wm.update_body(b);
  EXPECT_NEAR(wm.self().pos->x, -19.0, 1e-6);
  EXPECT_EQ(wm.self().pos_count, 1);
}

TEST(WorldModel, RefereeMessagesSetModeAndScore) {
  WorldModel wm;
  wm.on_init(SideId::Right, 3, rcss::PlayMode::BeforeKickOff, "B", false);
  wm.update_referee(0, "kick_off_l");
  EXPECT_EQ(wm.gameMode().type, GameType::KickOff);
  EXPECT_TRUE(wm.their_set_play());
  wm.update_referee(100, "goal_r_1");
  EXPECT_EQ(wm.our_score(), 1);
  EXPECT_EQ(wm.their_score(), 0);
  EXPECT_EQ(wm.gameMode().type, GameType::AfterGoal);
  EXPECT_TRUE(wm.gameMode().allows_move());
  EXPECT_FALSE(wm.our_set_play());  // the left team, which conceded, kicks off
  wm.update_referee(150, "offside_l");
  EXPECT_TRUE(wm.our_set_play());   // offside by the left team: free kick for us
  wm.update_referee(160, "yellow_card_l_5");
  EXPECT_EQ(wm.gameMode().type, GameType::Offside);
  wm.update_referee(6000, "time_up");
  EXPECT_EQ(wm.gameMode().type, GameType::TimeOver);
}

TEST(WorldModel, OffsideLineIsTheSecondLastOpponentOrTheBall) {
  auto fs = rcss::FullState::parse(read_line("fullstate_3players.txt"));
  ASSERT_TRUE(fs.ok());
  WorldModel wm;
  wm.on_init(SideId::Left, 2, rcss::PlayMode::PlayOn, "TestTeam", false);
  wm.update_body(still_body(44));
  wm.update_fullstate(to_percept(*fs));
  // One opponent only (r 1 at x = 10): not enough for a line, the ball (x = 23.2) decides.
  EXPECT_NEAR(wm.offsideLineX(), 23.2284, 1e-6);
}

}  // namespace
}  // namespace fs::world

#include <gtest/gtest.h>

#include <algorithm>

#include "fs/agent/decision.h"
#include "../support/fullstate_world.h"

namespace fs::agent {
namespace {

world::FullstatePlayer player(world::SideId side, int unum, Vector2D pos, double body = 0.0) {
  return testing::fullstate_player(side, unum, pos, body);
}

// A world from a fullstate (global frame) as player `unum` of `side` sees it.
world::WorldModel world_of(world::SideId side, int unum, rcss::PlayMode mode, Vector2D ball,
                           std::vector<world::FullstatePlayer> players) {
  return testing::fullstate_world(side, unum, mode, ball, std::move(players));
}

// The next cycle of a world in which nothing moved (commands are not simulated here).
void next_cycle_same_state(world::WorldModel& wm, rcss::PlayMode mode, Vector2D ball,
                           const std::vector<world::FullstatePlayer>& players) {
  testing::next_fullstate_cycle(wm, mode, ball, {}, players);
}

TEST(Decision, KickOffPositionsAreInOurHalfAndOutsideTheCircle) {
  Decision d(std::make_unique<SbspFormation>());
  auto wm = world_of(world::SideId::Left, 5, rcss::PlayMode::BeforeKickOff, {}, {});
  for (int u = 1; u <= 11; ++u) {
    for (bool ours : {false, true}) {
      const Vector2D p = d.kickoff_position(wm, u, ours);
      EXPECT_LT(p.x, 0.0);
      if (!(ours && u == 10)) {
        EXPECT_GE(p.length(), 9.15) << u;
      }
    }
  }
  EXPECT_LT(d.kickoff_position(wm, 10, true).length(), 1.0);  // our kicker stands at the ball
}

TEST(Decision, MovesBeforeKickOffInTheOwnFrameForTheRightSide) {
  Decision d(std::make_unique<StaticFormation>());
  // Right-side player 4 still at its connect position (+12, -37) global.
  auto wm = world_of(world::SideId::Right, 4, rcss::PlayMode::BeforeKickOff, {},
                     {player(world::SideId::Right, 4, {12.0, -37.0})});
  const CycleCommands c = d.decide(wm);
  ASSERT_EQ(c.body.kind, BodyCommand::Kind::Move);
  EXPECT_LT(c.body.a, 0.0);  // own frame: own half is x < 0
  EXPECT_EQ(d.intent(), Intent::Move);
  EXPECT_EQ(d.trace().side, 'r');
  EXPECT_GT(d.trace().target.x, 0.0);  // the trace is global: the right team's half
  EXPECT_EQ(d.trace().context, "before_kick_off");
}

TEST(Decision, NearestTeammateChasesOthersPosition) {
  const Vector2D ball{10.0, 0.0};
  std::vector<world::FullstatePlayer> ps = {player(world::SideId::Left, 6, {8.0, 0.0}),
                                            player(world::SideId::Left, 7, {-10.0, 10.0})};
  Decision d6(std::make_unique<StaticFormation>());
  auto wm6 = world_of(world::SideId::Left, 6, rcss::PlayMode::PlayOn, ball, ps);
  d6.decide(wm6);
  EXPECT_EQ(d6.intent(), Intent::Intercept);
  Decision d7(std::make_unique<StaticFormation>());
  auto wm7 = world_of(world::SideId::Left, 7, rcss::PlayMode::PlayOn, ball, ps);
  d7.decide(wm7);
  EXPECT_EQ(d7.intent(), Intent::Position);
}

TEST(Decision, SetPlayKickerWaitsThenKicksAndDoesNotTouchAgain) {
  const Vector2D ball{20.0, 34.0};
  std::vector<world::FullstatePlayer> ps = {player(world::SideId::Left, 8, {20.0, 33.3}, 90.0),
                                            player(world::SideId::Left, 9, {10.0, 20.0})};
  Decision d(std::make_unique<StaticFormation>());
  auto wm = world_of(world::SideId::Left, 8, rcss::PlayMode::KickIn_Left, ball, ps);
  ASSERT_TRUE(wm.kickable());
  int kicks = 0, first_kick = -1;
  for (int cycle = 0; cycle < 100; ++cycle) {
    const CycleCommands c = d.decide(wm);
    if (c.body.kind == BodyCommand::Kind::Kick) {
      ++kicks;
      if (first_kick < 0) first_kick = cycle;
    }
    // Next cycle, nothing moved (the kick is not simulated here); the same fullstate again.
    next_cycle_same_state(wm, rcss::PlayMode::KickIn_Left, ball, ps);
  }
  EXPECT_EQ(kicks, 2);   // once, then again only after the cooldown (nobody else came to the ball)
  EXPECT_GE(first_kick, 10);
}

TEST(Decision, NoKickDuringAStoppageBeforeOurFreeKick) {
  // offside_r: the right team offended, our free kick follows after the stoppage; kicking now would fail and
  // start the kicker's cooldown.
  const Vector2D ball{-5.0, 3.0};
  std::vector<world::FullstatePlayer> ps = {player(world::SideId::Left, 8, {-5.5, 3.0}, 0.0)};
  Decision d(std::make_unique<StaticFormation>());
  auto wm = world_of(world::SideId::Left, 8, rcss::PlayMode::OffSide_Right, ball, ps);
  ASSERT_TRUE(wm.kickable());
  ASSERT_TRUE(wm.our_set_play());
  for (int i = 0; i < 30; ++i) {
    EXPECT_NE(d.decide(wm).body.kind, BodyCommand::Kind::Kick);
    wm.update_body({});
  }
}

TEST(Decision, GoalieCatchesAnIncomingBallInThePenaltyArea) {
  std::vector<world::FullstatePlayer> ps = {player(world::SideId::Left, 1, {-48.0, 0.0}, 0.0)};
  Decision d(std::make_unique<StaticFormation>());
  world::WorldModel wm;
  wm.on_init(world::SideId::Left, 1, rcss::PlayMode::PlayOn, "T", true);
  wm.update_body({});
  world::FullstatePercept fs;
  fs.play_mode = rcss::PlayMode::PlayOn;
  fs.ball_pos = {-47.2, 0.5};
  fs.ball_vel = {-1.0, 0.0};
  fs.players = ps;
  wm.update_fullstate(fs);
  const CycleCommands c = d.decide(wm);
  ASSERT_EQ(c.body.kind, BodyCommand::Kind::Catch);
  EXPECT_NEAR(c.body.a, std::atan2(0.5, 0.8) * kRadToDeg, 1e-6);
}

TEST(TraceRow, CsvMatchesTheViewerFormat) {
  TraceRow r;
  r.cycle = 12;
  r.side = 'r';
  r.unum = 3;
  r.context = "play_on";
  r.target = {-1.5, 2.25};
  EXPECT_EQ(r.to_csv(), "12,r,3,play_on,-1.500,2.250,,,,none");
  r.mark_side = 'l';
  r.mark_unum = 9;
  r.leader = 4;
  r.intent = to_string(Intent::Position);
  EXPECT_EQ(r.to_csv(), "12,r,3,play_on,-1.500,2.250,l,9,4,position");
  // One cell per header column.
  const std::string header = TraceRow::header();
  EXPECT_EQ(std::count(header.begin(), header.end(), ','), 9);
}

}  // namespace
}  // namespace fs::agent

#include "fs/context/context_machine.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace fs::context {
namespace {

using rcss::PlayMode;

// A small model: normal <-> attack by ball x (min_cycles 3), "*" -> corner_ours (dead ball, immediate),
// corner_ours -> normal on play_on, "*" -> panic on broke_through with a higher priority than attack.
constexpr const char* kModel = R"({
  "format": "fs-contexts", "version": 1, "initial": "normal", "min_cycles": 3,
  "contexts": [
    {"name": "normal", "scheme": "schemes/modular.json", "weights": "weights/normal.fsw"},
    {"name": "attack", "scheme": "schemes/attack.json", "weights": "weights/attack.fsw"},
    {"name": "panic", "scheme": "schemes/modular.json", "weights": "weights/panic.fsw"},
    {"name": "corner_ours", "scheme": "schemes/set_play.json", "weights": "weights/corner_ours.fsw", "dead_ball": true}
  ],
  "transitions": [
    {"from": "normal", "to": "attack", "when": {"ball_x": {"gt": 10}}, "priority": 10},
    {"from": "attack", "to": "normal", "when": {"ball_x": {"lt": 0}}, "priority": 10},
    {"from": "*", "to": "panic", "when": {"broke_through": true}, "priority": 50, "min_cycles": 2},
    {"from": "panic", "to": "normal", "when": {"broke_through": false}, "priority": 10, "min_cycles": 1},
    {"from": "*", "to": "corner_ours", "when": {"playmode": ["corner_kick_ours"]}, "priority": 90},
    {"from": "corner_ours", "to": "normal", "when": {"playmode": ["play_on"]}, "priority": 10}
  ]
})";

ContextConfig machine_config(const std::string& text = kModel) {
  auto cfg = parse_context_config(text, "model.json");
  EXPECT_TRUE(cfg.ok()) << cfg.error().message;
  return cfg.ok() ? *cfg : ContextConfig{};
}

GameState play_on(double ball_x, bool broke = false) {
  GameState s;
  s.play_mode = PlayMode::PlayOn;
  s.ball = {ball_x, 0};
  s.opponent_broke_through = broke;
  return s;
}

TEST(ContextMachine, ConditionHeldForMinCyclesSwitches) {
  ContextMachine m(machine_config());
  EXPECT_EQ(m.current().name, "normal");
  EXPECT_EQ(m.update(play_on(20)).name, "normal");
  EXPECT_EQ(m.update(play_on(20)).name, "normal");
  EXPECT_FALSE(m.changed());
  EXPECT_EQ(m.update(play_on(20)).name, "attack");  // third consecutive cycle
  EXPECT_TRUE(m.changed());
  EXPECT_EQ(m.current().scheme, "schemes/attack.json");
  EXPECT_EQ(m.update(play_on(20)).name, "attack");
  EXPECT_FALSE(m.changed());
}

TEST(ContextMachine, FlickeringConditionNeverSwitches) {
  ContextMachine m(machine_config());
  for (int t = 0; t < 200; ++t) {
    m.update(play_on(t % 2 == 0 ? 20 : 5));
    ASSERT_EQ(m.current().name, "normal") << "cycle " << t;
  }
  // Two cycles on, one off: still below min_cycles = 3.
  for (int t = 0; t < 200; ++t) {
    m.update(play_on(t % 3 == 2 ? 5 : 20));
    ASSERT_EQ(m.current().name, "normal") << "cycle " << t;
  }
}

TEST(ContextMachine, DeadBallSwitchesImmediatelyBothWays) {
  ContextMachine m(machine_config());
  GameState corner = play_on(40);
  corner.play_mode = PlayMode::CornerKick_Left;  // we are left: ours
  EXPECT_EQ(m.update(corner).name, "corner_ours");
  EXPECT_TRUE(m.changed());
  EXPECT_EQ(m.update(play_on(0)).name, "normal");
  EXPECT_TRUE(m.changed());
  corner.play_mode = PlayMode::CornerKick_Right;  // theirs: no transition
  EXPECT_EQ(m.update(corner).name, "normal");
  corner.our_side = rcss::Side::Right;  // now it is ours
  EXPECT_EQ(m.update(corner).name, "corner_ours");
}

TEST(ContextMachine, HigherPriorityWinsAmongReadyTransitions) {
  ContextMachine m(machine_config());
  // Ball far forward and a break-through at once: attack needs 3 cycles, panic 2 and has priority 50.
  m.update(play_on(20, true));
  EXPECT_EQ(m.update(play_on(20, true)).name, "panic");
  // Corner (priority 90, immediate) beats a pending panic -> normal.
  ContextMachine m2(machine_config());
  m2.update(play_on(20, true));
  m2.update(play_on(20, true));
  ASSERT_EQ(m2.current().name, "panic");
  GameState corner = play_on(20, false);
  corner.play_mode = PlayMode::CornerKick_Left;
  EXPECT_EQ(m2.update(corner).name, "corner_ours");
}

TEST(ContextMachine, CountersRestartAfterASwitch) {
  ContextMachine m(machine_config());
  m.update(play_on(20));
  m.update(play_on(20));
  GameState corner = play_on(20);
  corner.play_mode = PlayMode::CornerKick_Left;
  m.update(corner);
  m.update(play_on(20));  // back to normal
  ASSERT_EQ(m.current().name, "normal");
  EXPECT_EQ(m.update(play_on(20)).name, "normal");  // 1 cycle held since the switch
  EXPECT_EQ(m.update(play_on(20)).name, "normal");  // 2
  EXPECT_EQ(m.update(play_on(20)).name, "attack");  // 3
}

TEST(ContextMachine, MinimumDwellDelaysNonImmediateTransitions) {
  std::string text = kModel;
  text.replace(text.find("\"min_cycles\": 3"), 15, "\"min_cycles\": 1, \"min_dwell_cycles\": 4");
  ContextMachine m(machine_config(text));
  int stay = 0;
  while (m.update(play_on(20)).name == "normal") ++stay;
  EXPECT_EQ(stay, 4);  // condition held from the first cycle, but normal must be active 4 cycles first
  int cycles = 0;
  while (m.update(play_on(-10)).name == "attack") ++cycles;
  EXPECT_EQ(cycles, 4);
  EXPECT_EQ(m.cycles_in_context(), 0);
  GameState corner = play_on(20);
  corner.play_mode = PlayMode::CornerKick_Left;
  EXPECT_EQ(m.update(corner).name, "corner_ours");  // immediate transitions ignore the dwell
}

TEST(ContextMachine, CallbackAndReset) {
  ContextMachine m(machine_config());
  std::vector<std::string> log;
  m.set_change_callback([&](const Context& from, const Context& to, const Transition& via) {
    log.push_back(from.name + "->" + to.name + " via " + via.label);
  });
  for (int t = 0; t < 3; ++t) m.update(play_on(20));
  ASSERT_EQ(log.size(), 1u);
  EXPECT_EQ(log[0], "normal->attack via transitions[0] (normal -> attack)");
  m.reset();
  EXPECT_EQ(m.current().name, "normal");
  EXPECT_FALSE(m.changed());
  m.update(play_on(20));
  m.update(play_on(20));
  EXPECT_EQ(m.current().name, "normal");  // counters were cleared by reset
}

#ifdef FS_FORMATIONS_DIR
ContextConfig shipped() {
  auto cfg = load_context_config(std::string(FS_FORMATIONS_DIR) + "/contexts.json");
  EXPECT_TRUE(cfg.ok()) << cfg.error().message;
  return cfg.ok() ? *cfg : ContextConfig{};
}

TEST(ShippedContexts, LoadsCleanlyWithTheRequiredContexts) {
  const ContextConfig cfg = shipped();
  EXPECT_TRUE(cfg.warnings.empty()) << cfg.warnings.front();
  for (const char* name : {"kick_off", "normal", "attack", "defense", "mark", "run_away", "kick_in_ours",
                           "kick_in_theirs", "corner_ours", "corner_theirs", "free_kick_ours",
                           "free_kick_theirs", "goal_kick_ours", "goal_kick_theirs"}) {
    const int i = cfg.find(name);
    ASSERT_GE(i, 0) << name;
    EXPECT_EQ(cfg.contexts[i].weights, std::string("weights/") + name + ".fsw");
  }
  EXPECT_EQ(cfg.contexts[cfg.initial].name, "kick_off");
}

TEST(ShippedContexts, AHalfOfPlay) {
  ContextMachine m(shipped());
  GameState s;
  s.play_mode = PlayMode::BeforeKickOff;
  EXPECT_EQ(m.update(s).name, "kick_off");
  s.play_mode = PlayMode::KickOff_Left;
  EXPECT_EQ(m.update(s).name, "kick_off");
  s.play_mode = PlayMode::PlayOn;
  s.ball_control = BallControl::Ours;
  s.ball = {5, 0};
  EXPECT_EQ(m.update(s).name, "normal");  // set play over: immediate
  std::string seen;
  for (int t = 0; t < 20 && m.current().name == "normal"; ++t) m.update(s);
  EXPECT_EQ(m.current().name, "attack");
  s.ball_control = BallControl::Theirs;
  s.ball = {-30, 5};
  for (int t = 0; t < 30 && m.current().name != "mark"; ++t) {
    m.update(s);
    if (m.changed()) seen += m.current().name + " ";
  }
  EXPECT_EQ(seen, "defense mark ");
  s.opponent_broke_through = true;
  for (int t = 0; t < 10 && m.current().name != "run_away"; ++t) m.update(s);
  EXPECT_EQ(m.current().name, "run_away");
  s.play_mode = PlayMode::Foul_Charge_Right;  // they fouled: our free kick, at once
  EXPECT_EQ(m.update(s).name, "free_kick_ours");
  s.play_mode = PlayMode::GoalKick_Right;
  EXPECT_EQ(m.update(s).name, "goal_kick_theirs");
  s.play_mode = PlayMode::AfterGoal_Right;
  EXPECT_EQ(m.update(s).name, "kick_off");
}
#endif

}  // namespace
}  // namespace fs::context

// The agent loop against a scripted server conversation: fake transport, manual clock, no sockets.
#include <gtest/gtest.h>

#include <algorithm>
#include <deque>
#include <sstream>

#include "fs/agent/player_agent.h"
#include "fs/rcss/player_type.h"

namespace fs::agent {
namespace {

class ManualClock final : public Clock {
 public:
  std::int64_t now_ms() const override { return now_; }
  void advance(std::int64_t ms) { now_ += ms; }

 private:
  std::int64_t now_ = 1000;
};

class FakeTransport final : public Transport {
 public:
  explicit FakeTransport(ManualClock& clock) : clock_(clock) {}
  Status send(std::string_view m) override {
    sent.emplace_back(m);
    if (m.rfind("(reconnect", 0) == 0 && !on_reconnect.empty()) {
      for (auto& s : on_reconnect) incoming.push_back(s);
      on_reconnect.clear();
    } else if (m.rfind("(init", 0) == 0 || m.rfind("(reconnect", 0) == 0) {
      for (auto& s : on_init) incoming.push_back(s);
      on_init.clear();
    }
    return ok_status();
  }
  std::optional<std::string> receive(int timeout_ms) override {
    if (incoming.empty()) {
      clock_.advance(timeout_ms);
      return std::nullopt;
    }
    std::string m = incoming.front();
    incoming.pop_front();
    clock_.advance(1);
    if (m.rfind("@wait ", 0) == 0) {  // script directive: time passes without a message
      clock_.advance(std::stoi(m.substr(6)));
      return std::nullopt;
    }
    return m;
  }
  void reset_peer() override { ++resets; }

  std::vector<std::string> on_init;       // delivered once the init (or a reconnect, if on_reconnect is empty) is sent
  std::vector<std::string> on_reconnect;  // delivered once a reconnect is sent
  std::deque<std::string> incoming;
  std::vector<std::string> sent;
  int resets = 0;

 private:
  ManualClock& clock_;
};

const char* kSenseBody0 =
    "(sense_body 0 (view_mode high normal) (stamina 8000 1 130600) (speed 0 0) (head_angle 0) (kick 0) (dash 0) "
    "(turn 0) (say 0) (turn_neck 0) (catch 0) (move 0) (change_view 0) (change_focus 0) (arm (movable 0) "
    "(expires 0) (target 0 0) (count 0)) (focus (target none) (count 0)) (tackle (expires 0) (count 0)) "
    "(collision none) (foul (charged 0) (card none)) (focus_point 0 0))";
const char* kSee0 =
    "(see 0 ((f c) 10 0 0 0) ((f r t) 70.8 -29) ((f r b) 70.8 29) ((f g r b) 62.8 6) ((g r) 62.8 0) "
    "((f g r t) 62.8 -6) ((f p r b) 50.4 24) ((f p r c) 46.1 0) ((f p r t) 50.4 -24) ((b) 10 0 0 0) ((l r) 62.8 90))";

std::vector<std::string> handshake(bool synch) {
  rcss::ServerParam sp;
  sp.synch_mode = synch;
  return {"(init l 3 before_kick_off)", sp.to_string(), rcss::PlayerType{}.to_string(), "(ok synch_see)"};
}

AgentOptions options() {
  AgentOptions o;
  o.team = "T";
  return o;
}

TEST(PlayerAgent, SynchModeAnswersThinkWithCommandsAndDone) {
  ManualClock clock;
  FakeTransport t(clock);
  t.on_init = handshake(true);
  for (const char* m : {kSenseBody0, kSee0, "(garbage 1 2", "(think)", "(hear 0 referee time_up)"})
    t.on_init.emplace_back(m);
  std::ostringstream trace;
  PlayerAgent agent(options(), t, clock, std::make_unique<StaticFormation>(), {}, &trace);
  const AgentExit e = agent.run();
  EXPECT_EQ(e.code, 0) << e.reason;
  ASSERT_GE(t.sent.size(), 2u);
  EXPECT_EQ(t.sent[0], "(init T (version 19))");
  // Before kick-off at (-10, 0): player 3 moves to its kick-off spot and ends the cycle with (done).
  EXPECT_EQ(t.sent[1].rfind("(move ", 0), 0u) << t.sent[1];
  EXPECT_NE(t.sent[1].find("(done)"), std::string::npos);
  EXPECT_EQ(agent.malformed_received(), 1);
  EXPECT_EQ(agent.world().unum(), 3);
  EXPECT_LT(agent.world().self().pos->dist({-10.0, 0.0}), 0.3);
  // Trace: header + one row per acted cycle, global coordinates.
  std::istringstream in(trace.str());
  std::string header, row;
  std::getline(in, header);
  EXPECT_EQ(header, "cycle,side,unum,context,target_x,target_y,mark_side,mark_unum,leader,intent,command");
  std::getline(in, row);
  EXPECT_EQ(row.rfind("0,l,3,before_kick_off,", 0), 0u) << row;
  // The intent says the kick-off (move) was this cycle's aim, the command column what was sent for it.
  EXPECT_EQ(row.substr(row.rfind(',') + 1), "move") << row;
  EXPECT_NE(row.find(",move,move"), std::string::npos) << row;
}

TEST(PlayerAgent, RealTimeModeActsOnSenseBodyWithoutThink) {
  ManualClock clock;
  FakeTransport t(clock);
  t.on_init = handshake(false);
  t.on_init.emplace_back("(hear 0 referee play_on)");
  t.on_init.emplace_back(kSenseBody0);
  t.on_init.emplace_back("@wait 60");  // no see this cycle: the agent acts after see_wait_ms
  t.on_init.emplace_back("(hear 1 referee time_up)");
  PlayerAgent agent(options(), t, clock, std::make_unique<StaticFormation>());
  const AgentExit e = agent.run();
  EXPECT_EQ(e.code, 0) << e.reason;
  EXPECT_EQ(agent.acted_cycles(), 1);
  ASSERT_GE(t.sent.size(), 2u);
  EXPECT_EQ(t.sent[1].find("(done)"), std::string::npos);
}

TEST(PlayerAgent, RefusedInitExitsWithTheServersReason) {
  ManualClock clock;
  FakeTransport t(clock);
  t.on_init = {"(error no_more_team)"};
  PlayerAgent agent(options(), t, clock, std::make_unique<StaticFormation>());
  const AgentExit e = agent.run();
  EXPECT_EQ(e.code, 1);
  EXPECT_NE(e.reason.find("no_more_team"), std::string::npos) << e.reason;
}

TEST(PlayerAgent, SilentServerTriggersReconnectThenExit) {
  ManualClock clock;
  FakeTransport t(clock);
  t.on_init = handshake(true);
  AgentOptions o = options();
  o.goalie = true;
  PlayerAgent agent(o, t, clock, std::make_unique<StaticFormation>());
  const AgentExit e = agent.run();
  EXPECT_EQ(e.code, 2);
  EXPECT_NE(e.reason.find("server gone"), std::string::npos) << e.reason;
  EXPECT_EQ(t.sent[0], "(init T (version 19) (goalie))");
  bool reconnect = false;
  for (const auto& s : t.sent) reconnect |= s == "(reconnect T 3)";
  EXPECT_TRUE(reconnect);
}

TEST(PlayerAgent, ByeLeadsToReconnectAndTheGameGoesOn) {
  ManualClock clock;
  FakeTransport t(clock);
  t.on_init = handshake(true);
  t.on_init.emplace_back("(bye)");
  t.on_reconnect = {"(reconnect l play_on)", "(think)", "(hear 1 referee time_over)"};
  std::vector<std::string> log;
  PlayerAgent agent(options(), t, clock, std::make_unique<StaticFormation>(),
                    [&](std::string_view s) { log.emplace_back(s); });
  const AgentExit e = agent.run();
  EXPECT_EQ(e.code, 0) << e.reason;
  // The (reconnect) goes to the init port (peer reset) with our unum, and the player keeps its place.
  const auto reconnect = std::find(t.sent.begin(), t.sent.end(), "(reconnect T 3)");
  ASSERT_NE(reconnect, t.sent.end());
  EXPECT_GE(t.resets, 2);
  EXPECT_NE(std::find(log.begin(), log.end(), "reconnected"), log.end());
  EXPECT_EQ(agent.world().unum(), 3);
  // After the reconnect reply the (think) is answered: commands end with (done).
  ASSERT_GT(t.sent.end() - reconnect, 1);
  EXPECT_NE((reconnect + 1)->find("(done)"), std::string::npos) << *(reconnect + 1);
}

TEST(PlayerAgent, NoReplyToInitGivesUp) {
  ManualClock clock;
  FakeTransport t(clock);
  PlayerAgent agent(options(), t, clock, std::make_unique<StaticFormation>());
  const AgentExit e = agent.run();
  EXPECT_EQ(e.code, 2);
  EXPECT_EQ(t.sent.size(), 3u);  // three init attempts
}

TEST(AgentOptions, ValidateNamesFieldAndRule) {
  AgentOptions o;
  EXPECT_EQ(o.validate(), "");
  o.team = "Bad!Name";
  EXPECT_NE(o.validate().find("team=Bad!Name"), std::string::npos);
  o.team = "ok";
  o.version = 99;
  EXPECT_NE(o.validate().find("version=99"), std::string::npos);
}

}  // namespace
}  // namespace fs::agent

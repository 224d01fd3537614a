#include "fs/coach/coach_agent.h"

#include <gtest/gtest.h>

#include <deque>
#include <string>
#include <vector>

#include "fs/rcss/player_type.h"

namespace {

using fs::coach::CoachAgent;
using fs::coach::CoachOptions;

class ManualClock final : public fs::agent::Clock {
 public:
  std::int64_t now_ms() const override { return now; }
  std::int64_t now = 0;
};

// Replies to the init with `on_init`; each `receive` takes the next scripted datagram ("@wait N" lets N ms
// pass); an `(ok ...)` for every change the test wants confirmed is queued by `confirm`.
class FakeTransport final : public fs::agent::Transport {
 public:
  explicit FakeTransport(ManualClock& c) : clock(c) {}
  fs::Status send(std::string_view m) override {
    sent.emplace_back(m);
    if (m.rfind("(init", 0) == 0) {
      for (auto& s : on_init) incoming.push_back(s);
      on_init.clear();
    }
    if (m.rfind("(change_player_type", 0) == 0 && confirm) {
      // "(change_player_type U T)" -> "(ok change_player_type U T)"
      incoming.push_front("(ok " + std::string(m.substr(1)));
    }
    return fs::ok_status();
  }
  std::optional<std::string> receive(int timeout_ms) override {
    if (incoming.empty()) {
      clock.now += timeout_ms;
      return std::nullopt;
    }
    std::string m = incoming.front();
    incoming.pop_front();
    clock.now += 1;
    if (m.rfind("@wait ", 0) == 0) {
      clock.now += std::stoi(m.substr(6));
      return std::nullopt;
    }
    return m;
  }
  void reset_peer() override {}
  ManualClock& clock;
  bool confirm = true;
  std::vector<std::string> sent, on_init;
  std::deque<std::string> incoming;
};

std::vector<std::string> handshake() {
  fs::rcss::ServerParam sp;
  fs::rcss::PlayerParam pp;
  std::vector<std::string> m = {"(init l ok)", sp.to_string(), pp.to_string()};
  for (const auto& t : fs::rcss::generate_player_types(sp, pp, 7)) m.push_back(fs::rcss::to_string(t));
  return m;
}

CoachOptions team_fs() {
  CoachOptions o;
  o.team = "FS";
  return o;
}

int changes_sent(const FakeTransport& t) {
  int n = 0;
  for (const auto& s : t.sent) n += s.rfind("(change_player_type", 0) == 0;
  return n;
}

TEST(CoachAgent, GivesTenFieldPlayersTheirTypesBeforeKickOff) {
  ManualClock clock;
  FakeTransport t(clock);
  t.on_init = handshake();
  t.on_init.insert(t.on_init.begin() + 1, "(think)");
  t.on_init.insert(t.on_init.end(), {"@wait 100", "(hear 1 referee kick_off_l)", "(hear 6000 referee time_over)"});
  CoachAgent coach(team_fs(), t, clock);
  const auto e = coach.run();
  EXPECT_EQ(e.code, 0) << e.reason;
  EXPECT_EQ(t.sent.front(), "(init FS (version 19))");
  EXPECT_EQ(coach.confirmed(), 10);
  EXPECT_EQ(changes_sent(t), 10);  // confirmed at once: nothing resent
  EXPECT_EQ(coach.chosen()[1], 0);
  EXPECT_NE(std::find(t.sent.begin(), t.sent.end(), "(done)"), t.sent.end());  // answered (think)
  EXPECT_EQ(t.sent.back(), "(bye)");  // left once all ten were confirmed, before kick-off
  EXPECT_EQ(e.reason, "player types given");
}

// Players that are not connected yet are refused (a warning): the coach asks again until kick-off, then stops.
TEST(CoachAgent, ResendsUnconfirmedChangesUntilKickOff) {
  ManualClock clock;
  FakeTransport t(clock);
  t.confirm = false;
  t.on_init = handshake();
  t.on_init.insert(t.on_init.end(), {"(warning no_such_player)", "@wait 1200", "(hear 1 referee kick_off_l)",
                                     "@wait 5000", "(hear 6000 referee time_over)"});
  CoachAgent coach(team_fs(), t, clock);
  EXPECT_EQ(coach.run().code, 0);
  EXPECT_EQ(coach.confirmed(), 0);
  const int sent = changes_sent(t);
  EXPECT_GE(sent, 20);   // at least twice within the 1.2 s before kick-off (every 500 ms)
  EXPECT_LE(sent, 40);   // and not after it: at kick-off it leaves
  EXPECT_EQ(t.sent.back(), "(bye)");
}

TEST(CoachAgent, RefusedInitIsAnError) {
  ManualClock clock;
  FakeTransport t(clock);
  t.on_init = {"(error no_more_team_or_player_or_goalie)"};
  CoachAgent coach(team_fs(), t, clock);
  const auto e = coach.run();
  EXPECT_EQ(e.code, 1);
  EXPECT_NE(e.reason.find("no_more_team"), std::string::npos) << e.reason;
}

// Asked for the types, then the server went quiet (a short game over before the coach heard kick-off): done.
TEST(CoachAgent, SilenceAfterTheChangesIsNoFailure) {
  ManualClock clock;
  FakeTransport t(clock);
  t.confirm = false;
  t.on_init = handshake();
  CoachAgent coach(team_fs(), t, clock);
  const auto e = coach.run();
  EXPECT_EQ(e.code, 0) << e.reason;
  EXPECT_GT(changes_sent(t), 0);
}

TEST(CoachAgent, SilentServerEndsTheCoach) {
  ManualClock clock;
  FakeTransport t(clock);
  t.on_init = {"(init r ok)"};
  CoachOptions o = team_fs();
  o.server_timeout_ms = 3000;
  CoachAgent coach(o, t, clock);
  const auto e = coach.run();
  EXPECT_EQ(e.code, 2);
  EXPECT_NE(e.reason.find("server gone"), std::string::npos);
}

}  // namespace

#include "fs/coach/coach_agent.h"

#include <cstdio>
#include <type_traits>
#include <variant>

namespace fs::coach {

CoachAgent::CoachAgent(CoachOptions options, agent::Transport& transport, agent::Clock& clock, LogFn log)
    : options_(std::move(options)), transport_(transport), clock_(clock), log_(std::move(log)) {}

void CoachAgent::log(std::string_view s) const {
  if (log_) log_(s);
}

int CoachAgent::confirmed() const {
  int n = 0;
  for (int u = 1; u <= 11; ++u) n += confirmed_[static_cast<std::size_t>(u)];
  return n;
}

void CoachAgent::handle(std::string_view datagram) {
  if (options_.log_messages) log("recv " + std::string(datagram.substr(0, 100)));
  auto parsed = parser_.parse(datagram);
  if (!parsed) return;  // see_global, clang and the like: nothing the coach needs
  std::visit(
      [&](auto&& m) {
        using T = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<T, rcss::InitReply>) {
          if (m.kind == rcss::InitReply::Kind::OnlineCoach) connected_ = true;
        } else if constexpr (std::is_same_v<T, rcss::ErrorMessage>) {
          if (!connected_) {
            refused_ = true;
            refusal_ = m.what;
          }
          log("server error: " + m.what);
        } else if constexpr (std::is_same_v<T, rcss::WarningMessage>) {
          log("server warning: " + m.what);
        } else if constexpr (std::is_same_v<T, rcss::OkMessage>) {
          if (m.what == "change_player_type" && !m.args.empty()) {
            const int u = std::atoi(m.args[0].c_str());
            if (u >= 1 && u <= 11) confirmed_[static_cast<std::size_t>(u)] = true;
          }
        } else if constexpr (std::is_same_v<T, rcss::ServerParam>) {
          sp_ = m;
        } else if constexpr (std::is_same_v<T, rcss::PlayerParam>) {
          pp_ = m;
        } else if constexpr (std::is_same_v<T, rcss::PlayerType>) {
          bool known = false;
          for (const auto& t : types_) known = known || t.id == m.id;
          if (!known) types_.push_back(m);
        } else if constexpr (std::is_same_v<T, rcss::ThinkMessage>) {
          (void)transport_.send("(done)");
        } else if constexpr (std::is_same_v<T, rcss::Hear>) {
          if (m.sender == rcss::Hear::Sender::Referee && m.message) {
            if (*m.message == "time_over" || *m.message == "time_up") time_over_ = true;
            else if (*m.message != "before_kick_off") kicked_off_ = true;
          }
        }
      },
      *parsed);
}

void CoachAgent::send_changes() {
  for (int u = 2; u <= 11; ++u) {
    const int type = chosen_[static_cast<std::size_t>(u)];
    // Every player starts with type 0; asking for it again is refused (max_of_that_type_on_field).
    if (type == 0 || confirmed_[static_cast<std::size_t>(u)]) continue;
    (void)transport_.send("(change_player_type " + std::to_string(u) + " " + std::to_string(type) + ")");
  }
}

CoachExit CoachAgent::run() {
  if (options_.team.empty()) return {1, "no team name"};
  const std::string init = "(init " + options_.team + " (version " + std::to_string(options_.version) + "))";
  for (int attempt = 0; attempt < options_.init_attempts && !connected_ && !refused_; ++attempt) {
    transport_.reset_peer();
    if (auto st = transport_.send(init); !st) return {2, st.error().message};
    const std::int64_t start = clock_.now_ms();
    while (clock_.now_ms() - start < options_.init_timeout_ms && !connected_ && !refused_)
      if (auto msg = transport_.receive(options_.poll_ms)) handle(*msg);
  }
  if (refused_) return {1, "server refused init: (error " + refusal_ + ")"};
  if (!connected_) return {2, "no reply to init after " + std::to_string(options_.init_attempts) + " attempts"};
  log("connected");

  std::int64_t last_recv = clock_.now_ms(), last_send = -1;
  for (;;) {
    const auto msg = transport_.receive(options_.poll_ms);
    const std::int64_t now = clock_.now_ms();
    if (msg) {
      last_recv = now;
      handle(*msg);
    }
    const bool all_types = !types_.empty() && static_cast<int>(types_.size()) >= pp_.player_types;
    if (options_.change_types && all_types && !chosen_ready_) {
      chosen_ = choose_types(types_, sp_, pp_.pt_max);
      chosen_ready_ = true;
      for (int u = 1; u <= 11; ++u) {
        for (const auto& t : types_) {
          if (t.id != chosen_[static_cast<std::size_t>(u)]) continue;
          char buf[128];
          std::snprintf(buf, sizeof buf, "unum %d: type %d (top speed %.3f m/cycle in %d dashes, stamina_inc_max %.1f)",
                        u, t.id, real_speed_max(t, sp_), dashes_to_top_speed(t, sp_), t.stamina_inc_max);
          log(buf);
        }
      }
    }
    if (chosen_ready_ && !kicked_off_ && confirmed() < 10 && (last_send < 0 || now - last_send >= options_.retry_ms)) {
      send_changes();
      last_send = now;
    }
    // The coach's work ends with the types: once all are confirmed, or at kick-off (later changes would be
    // substitutions), it leaves; it has nothing to do during the game.
    const bool done = chosen_ready_ && (confirmed() == 10 || kicked_off_);
    if (done || (!options_.change_types && kicked_off_) || time_over_) {
      log("types confirmed for " + std::to_string(confirmed()) + " players");
      (void)transport_.send("(bye)");
      return {0, time_over_ ? "game over (time_over)" : "player types given"};
    }
    if (now - last_recv > options_.server_timeout_ms) {
      const std::string gone = "server gone: no message for " + std::to_string((now - last_recv) / 1000) + " s";
      if (last_send < 0) return {2, gone};
      // It connected and asked for the types, but the game ended (or went quiet) before it heard kick-off.
      log("types confirmed for " + std::to_string(confirmed()) + " players");
      return {0, gone + " after the type changes"};
    }
  }
}

}  // namespace fs::coach

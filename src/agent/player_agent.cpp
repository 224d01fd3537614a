#include "fs/agent/player_agent.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <type_traits>

#include "fs/agent/team_voice.h"
#include "fs/world/rcss_adapter.h"

namespace fs::agent {

std::string AgentOptions::validate() const {
  if (team.empty() || team.size() > 15) return "team=" + team + ": must have 1-15 characters";
  for (char c : team)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '+'))
      return "team=" + team + ": only [-+_a-zA-Z0-9] allowed";
  if (version < 7 || version > 19) return "version=" + std::to_string(version) + ": must be in [7, 19]";
  if (server_timeout_ms <= reconnect_after_ms)
    return "server_timeout_ms=" + std::to_string(server_timeout_ms) + ": must exceed reconnect_after_ms";
  if (poll_ms <= 0) return "poll_ms=" + std::to_string(poll_ms) + ": must be > 0";
  return {};
}

PlayerAgent::PlayerAgent(AgentOptions options, Transport& transport, Clock& clock,
                         std::unique_ptr<Formation> formation, LogFn log, std::ostream* trace,
                         ContextSource contexts)
    : options_(std::move(options)),
      transport_(transport),
      clock_(clock),
      wm_(world::WorldModelOptions{options_.ignore_fullstate}),
      decision_(std::move(formation), options_.decision, std::move(contexts)),
      log_(std::move(log)),
      trace_(trace) {
  decision_.set_mark_weights(options_.mark_weights);
  if (trace_) *trace_ << TraceRow::header() << ",command\n";
}

void PlayerAgent::log(std::string_view s) const {
  if (log_) log_(s);
}

void PlayerAgent::handle(std::string_view datagram) {
  if (datagram.rfind("(bye", 0) == 0) {
    bye_ = true;
    return;
  }
  auto parsed = parser_.parse(datagram);
  if (!parsed) {
    ++malformed_;
    log("skipping message: " + parsed.error().to_string() + ": " + std::string(datagram.substr(0, 80)));
    return;
  }
  std::visit(
      [&](auto&& m) {
        using T = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<T, rcss::InitReply>) {
          if (m.kind != rcss::InitReply::Kind::Player) return;
          wm_.on_init(world::to_side(m.side), m.unum, m.play_mode, options_.team, options_.goalie);
          init_state_ = InitState::Accepted;
          log("connected as " + std::string(1, world::side_char(wm_.side())) + " " + std::to_string(m.unum));
        } else if constexpr (std::is_same_v<T, rcss::ReconnectReply>) {
          wm_.on_init(world::to_side(m.side), wm_.unum(), m.play_mode, options_.team, options_.goalie);
          init_state_ = InitState::Accepted;
          log("reconnected");
        } else if constexpr (std::is_same_v<T, rcss::ServerParam>) {
          wm_.set_server_param(m);
        } else if constexpr (std::is_same_v<T, rcss::PlayerType>) {
          types_.push_back(world::to_params(m));
          if (m.id == 0) wm_.set_self_type(types_.back());
          wm_.set_player_types(types_);
        } else if constexpr (std::is_same_v<T, rcss::ChangePlayerTypeMessage>) {
          if (m.type && m.unum == wm_.unum()) wm_.change_self_type(*m.type);
        } else if constexpr (std::is_same_v<T, rcss::SenseBody>) {
          wm_.update_body(world::to_percept(m));
          sense_pending_ = true;
          see_this_cycle_ = false;
          sense_time_ms_ = clock_.now_ms();
        } else if constexpr (std::is_same_v<T, rcss::See>) {
          wm_.update_see(world::to_percept(m));
          see_this_cycle_ = true;
        } else if constexpr (std::is_same_v<T, rcss::FullState>) {
          if (options_.ignore_fullstate && wm_.self().pos && wm_.self().pos_count <= 1) {
            // Measure the see-based estimate against the truth the server sent anyway.
            for (const auto& p : m.players) {
              if (world::to_side(p.side) != wm_.side() || p.unum != wm_.unum()) continue;
              const double err = wm_.self().pos->dist(wm_.to_own({p.x, p.y}));
              const double derr = std::abs(normalize_deg(wm_.self().body - wm_.dir_to_own(p.body)));
              ++loc_stats_.samples;
              loc_stats_.sum_error += err;
              loc_stats_.max_error = std::max(loc_stats_.max_error, err);
              loc_stats_.max_dir_error = std::max(loc_stats_.max_dir_error, derr);
              if (err > 5.0) {
                char buf[200];
                std::snprintf(buf, sizeof buf, "localisation off by %.1f m at T=%d: estimate (%.1f, %.1f) age %d, truth (%.1f, %.1f), mode %s",
                              err, m.time, wm_.self().pos->x, wm_.self().pos->y, wm_.self().pos_count,
                              wm_.to_own({p.x, p.y}).x, wm_.to_own({p.x, p.y}).y, m.play_mode.c_str());
                log(buf);
              }
            }
          }
          wm_.update_fullstate(world::to_percept(m));
        } else if constexpr (std::is_same_v<T, rcss::Hear>) {
          if (m.sender == rcss::Hear::Sender::Referee && m.message) {
            wm_.update_referee(m.time, *m.message);
            if (wm_.gameMode().type == world::GameType::TimeOver) time_over_ = true;
          } else if (m.sender == rcss::Hear::Sender::Our && m.unum && m.message && options_.say) {
            if (auto heard = decode(*m.message)) {
              const int before = wm_.ball().pos_count;
              apply(wm_, *m.unum, *heard);
              ball_stats_.heard += wm_.ball().pos_count != before;
            }
          }
        } else if constexpr (std::is_same_v<T, rcss::ThinkMessage>) {
          think_pending_ = true;
        } else if constexpr (std::is_same_v<T, rcss::ErrorMessage>) {
          ++errors_;
          if (init_state_ == InitState::None) {
            init_state_ = InitState::Refused;
            refusal_ = m.what;
          }
          log("server error: " + m.what);
        } else if constexpr (std::is_same_v<T, rcss::WarningMessage>) {
          log("server warning: " + m.what);
        }
      },
      *parsed);
}

void PlayerAgent::act(bool synch_done) {
  if (acted_cycle_ == wm_.cycle()) {
    if (synch_done) (void)transport_.send("(done)");
    return;
  }
  acted_cycle_ = wm_.cycle();
  CycleCommands cmds = decision_.decide(wm_);
  cmds.done = synch_done;
  if (options_.say && !cmds.say) cmds.say = compose(wm_);
  if (wm_.gameMode().type == world::GameType::PlayOn) {
    ++ball_stats_.decisions;
    ball_stats_.fresh += wm_.ball().pos && wm_.ball().pos_count < 3;
  }
  switch (cmds.body.kind) {
    case BodyCommand::Kind::Turn: wm_.note_turn(cmds.body.a); break;
    case BodyCommand::Kind::Move: wm_.note_move({cmds.body.a, cmds.body.b}); break;
    case BodyCommand::Kind::Kick: wm_.note_kick(cmds.body.a, cmds.body.b); break;
    default: break;
  }
  const std::string out = cmds.to_string();
  if (!out.empty()) {
    if (auto st = transport_.send(out); !st) log(st.error().message);
  }
  ++acted_;
  // The body command's name: tools/timing.py matches it with the server's text log (real-time mode).
  if (trace_) *trace_ << decision_.trace().to_csv() << ',' << cmds.body.name() << "\n";
}

AgentExit PlayerAgent::connect() {
  std::string init = "(init " + options_.team + " (version " + std::to_string(options_.version) + ")";
  if (options_.goalie) init += " (goalie)";
  init += ")";
  for (int attempt = 0; attempt < options_.init_attempts; ++attempt) {
    transport_.reset_peer();
    if (auto st = transport_.send(init); !st) return {2, st.error().message, 0};
    const std::int64_t start = clock_.now_ms();
    while (clock_.now_ms() - start < options_.init_timeout_ms) {
      auto msg = transport_.receive(options_.poll_ms);
      if (!msg) continue;
      handle(*msg);
      if (init_state_ == InitState::Accepted) return {0, {}, 0};
      if (init_state_ == InitState::Refused) return {1, "server refused init: (error " + refusal_ + ")", 0};
    }
  }
  return {2, "no reply to init after " + std::to_string(options_.init_attempts) + " attempts", 0};
}

AgentExit PlayerAgent::run() {
  if (auto problem = options_.validate(); !problem.empty()) return {1, "bad options: " + problem, 0};
  if (AgentExit e = connect(); e.code != 0) return e;
  std::int64_t last_recv = clock_.now_ms();
  std::int64_t time_over_at = -1;
  bool reconnect_sent = false;
  for (;;) {
    auto msg = transport_.receive(options_.poll_ms);
    const std::int64_t now = clock_.now_ms();
    if (msg) {
      last_recv = now;
      reconnect_sent = false;
      handle(*msg);
      if (think_pending_) {
        think_pending_ = false;
        sense_pending_ = false;
        act(true);
      }
    }
    if (bye_) {
      bye_ = false;
      log("server said bye; reconnecting");
      transport_.reset_peer();
      (void)transport_.send("(reconnect " + options_.team + " " + std::to_string(wm_.unum()) + ")");
      reconnect_sent = true;
    }
    if (!wm_.server_param().synch_mode && sense_pending_ &&
        (see_this_cycle_ || now - sense_time_ms_ >= options_.see_wait_ms)) {
      sense_pending_ = false;
      act(false);
    }
    if (time_over_) {
      if (time_over_at < 0) time_over_at = now;
      // Keep answering (think) for a moment so a synch-mode server can finish its game_over_wait.
      if (now - time_over_at > 1000) {
        if (ball_stats_.decisions > 0) {
          char buf[160];
          std::snprintf(buf, sizeof buf, "ball younger than 3 cycles in %.1f %% of %d play_on decisions (%d heard)",
                        100.0 * ball_stats_.fresh / ball_stats_.decisions, ball_stats_.decisions, ball_stats_.heard);
          log(buf);
        }
        if (loc_stats_.samples > 0) {
          char buf[160];
          std::snprintf(buf, sizeof buf, "localisation vs fullstate: %d samples, mean %.3f m, max %.3f m, max body %.2f deg",
                        loc_stats_.samples, loc_stats_.sum_error / loc_stats_.samples, loc_stats_.max_error,
                        loc_stats_.max_dir_error);
          log(buf);
        }
        return {0, "game over (time_over)", acted_};
      }
    }
    const std::int64_t silent = now - last_recv;
    if (silent > options_.server_timeout_ms)
      return {2, "server gone: no message for " + std::to_string(silent / 1000) + " s", acted_};
    if (silent > options_.reconnect_after_ms && !reconnect_sent && wm_.unum() > 0) {
      log("server silent; trying (reconnect)");
      transport_.reset_peer();
      (void)transport_.send("(reconnect " + options_.team + " " + std::to_string(wm_.unum()) + ")");
      reconnect_sent = true;
    }
  }
}

}  // namespace fs::agent

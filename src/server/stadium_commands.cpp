// Stadium: commands of connected clients (rcssserver src/player.cpp parseMsg and the command handlers,
// src/coach.cpp for the online coach, src/monitor.cpp).
#include <cmath>
#include <type_traits>

#include <spdlog/spdlog.h>

#include "fs/common/overloaded.h"
#include "fs/rcss/coach_command.h"
#include "fs/rcss/hear.h"
#include "fs/rcss/simple_messages.h"
#include "fs/server/stadium.h"
#include "fs/server/text_log.h"

namespace fs::server {

using rcss::Side;

namespace {

sim::ViewWidth to_sim(rcss::ViewWidth w) {
  switch (w) {
    case rcss::ViewWidth::Narrow: return sim::ViewWidth::Narrow;
    case rcss::ViewWidth::Wide: return sim::ViewWidth::Wide;
    default: return sim::ViewWidth::Normal;
  }
}

// rcssserver replies (warning message_not_null_terminated) to v8+ clients whose datagram does not end in NUL,
// and executes it anyway (Player::parseMsg).
bool null_terminated(std::string_view bytes) { return !bytes.empty() && bytes.back() == '\0'; }

bool is_blank(std::string_view s) {
  for (char c : s)
    if (!std::isspace(static_cast<unsigned char>(c))) return false;
  return true;
}

}  // namespace

void Stadium::on_player_datagram(int s, std::string_view bytes) {
  PlayerClient& p = players_[s];
  if (!null_terminated(bytes) && p.version >= 8.0) send_to_player(s, "(warning message_not_null_terminated)");
  const std::string_view text = datagram_text(bytes);
  if (text_log_) text_log_->received(engine_, engine_.team_name(side_of(s)) + "_" + std::to_string(unum_of(s)), text);
  if (is_blank(text)) return;
  // The commands of one datagram run in order; the first one the parser rejects ends the datagram with
  // (error illegal_command_form), as rcssserver's parser does (earlier commands stay executed).
  for (const rcss::ParsedCommand& c : rcss::parse_commands(text)) {
    if (!c.command.ok()) {
      ++stats_.errors_sent;
      send_to_player(s, "(error illegal_command_form)");
      spdlog::debug("Error parsing >{}<: {}", text, c.command.error().to_string());
      return;
    }
    execute(s, *c.command);
    if (!players_[s].connected) return;  // (bye)
  }
}

void Stadium::execute(int s, const rcss::PlayerCommand& command) {
  PlayerClient& p = players_[s];
  const Side side = side_of(s);
  const int unum = unum_of(s);
  auto queue = [&](const sim::Command& c) { return engine_.queue(side, unum, c); };
  auto illegal = [&] {
    ++stats_.errors_sent;
    send_to_player(s, "(error illegal_command_form)");
  };
  auto team_ref = [&](auto team, const std::string& name) -> std::optional<sim::TeamRef> {
    using T = decltype(team);
    if (team == T::Our) return sim::TeamRef::Our;
    if (team == T::Opp) return sim::TeamRef::Opp;
    if (team == T::Left) return sim::TeamRef::Left;
    if (team == T::Right) return sim::TeamRef::Right;
    if (name == engine_.team_name(Side::Left)) return sim::TeamRef::Left;
    if (name == engine_.team_name(Side::Right)) return sim::TeamRef::Right;
    return std::nullopt;
  };

  std::visit(
      Overloaded{
          [&](const rcss::InitCommand&) { illegal(); },
          [&](const rcss::ReconnectCommand&) { illegal(); },
          [&](const rcss::ByeCommand&) {
            // rcssserver Player::bye: the player leaves the field; a (reconnect) brings it back.
            engine_.remove_player(side, unum);
            disconnect_player(s);
          },
          [&](const rcss::DashCommand& c) { queue(sim::cmd::Dash{c.power, c.dir.value_or(0.0)}); },
          [&](const rcss::LegDashCommand& c) {
            // The per-leg form is executed as one dash with the mean power and direction.
            queue(sim::cmd::Dash{(c.left_power + c.right_power) * 0.5, (c.left_dir + c.right_dir) * 0.5});
          },
          [&](const rcss::TurnCommand& c) { queue(sim::cmd::Turn{c.moment}); },
          [&](const rcss::TurnNeckCommand& c) { queue(sim::cmd::TurnNeck{c.angle}); },
          [&](const rcss::KickCommand& c) { queue(sim::cmd::Kick{c.power, c.dir}); },
          [&](const rcss::TackleCommand& c) { queue(sim::cmd::Tackle{c.dir, c.foul.value_or(false)}); },
          [&](const rcss::CatchCommand& c) { queue(sim::cmd::Catch{c.dir}); },
          [&](const rcss::MoveCommand& c) { queue(sim::cmd::Move{c.x, c.y}); },
          [&](const rcss::ChangeViewCommand& c) {
            const auto q = c.quality.value_or(rcss::ViewQuality::High) == rcss::ViewQuality::Low
                               ? sim::ViewQuality::Low
                               : sim::ViewQuality::High;
            queue(sim::cmd::ChangeView{to_sim(c.width), q});
          },
          [&](const rcss::SayCommand& c) {
            if (queue(sim::cmd::Say{c.message}) != sim::CommandResult::Executed) return;
            // The online coaches hear a player at once, with the current time (facts §8).
            rcss::Hear h;
            h.time = engine_.time();
            h.sender = rcss::Hear::Sender::Player;
            h.team = engine_.team_name(side);
            h.unum = unum;
            h.goalie = p.goalie;
            h.message = c.message;
            h.form = rcss::Hear::Form::Quoted;
            const std::string msg = h.to_string();
            for (int i = 0; i < 2; ++i) send_to_coach(i, msg);
          },
          [&](const rcss::PointToCommand& c) { queue(sim::cmd::PointTo{!c.off, c.dist, c.dir}); },
          [&](const rcss::AttentionToCommand& c) {
            if (c.off) {
              queue(sim::cmd::AttentionTo{false, sim::TeamRef::Our, 0});
              return;
            }
            if (auto t = team_ref(c.team, c.team_name)) queue(sim::cmd::AttentionTo{true, *t, c.unum});
          },
          [&](const rcss::ChangeFocusCommand& c) { queue(sim::cmd::ChangeFocus{c.dist, c.dir}); },
          [&](const rcss::ScoreCommand&) {
            const Side other = side == Side::Left ? Side::Right : Side::Left;
            send_to_player(s, rcss::ScoreMessage{engine_.time(), engine_.score(side), engine_.score(other)}.to_string());
          },
          [&](const rcss::SenseBodyCommand&) { send_sense_body_to(s); },
          [&](const rcss::SynchSeeCommand&) {
            p.synch_see = true;
            set_engine_synch_see(side, unum, true);
            send_to_player(s, "(ok synch_see)");
          },
          [&](const rcss::GaussianSeeCommand&) {
            // Accepted and acknowledged like rcssserver; the bundled engine keeps its noise model.
            send_to_player(s, "(ok gaussian_see)");
          },
          [&](const rcss::DoneCommand&) { p.done = true; },
          [&](const rcss::EarCommand& c) {
            std::optional<Side> which;
            switch (c.team) {
              case rcss::EarCommand::Team::All: break;
              case rcss::EarCommand::Team::Our: which = side; break;
              case rcss::EarCommand::Team::Opp: which = side == Side::Left ? Side::Right : Side::Left; break;
              case rcss::EarCommand::Team::Left: which = Side::Left; break;
              case rcss::EarCommand::Team::Right: which = Side::Right; break;
              case rcss::EarCommand::Team::Named:
                if (c.team_name == engine_.team_name(Side::Left)) which = Side::Left;
                else if (c.team_name == engine_.team_name(Side::Right)) which = Side::Right;
                else return send_to_player(s, "(error no team with name " + c.team_name + ")");
                break;
            }
            const bool complete = c.mode != rcss::EarCommand::Mode::Partial;
            const bool partial = c.mode != rcss::EarCommand::Mode::Complete;
            auto apply = [&](bool& comp, bool& part) {
              if (complete) comp = c.on;
              if (partial) part = c.on;
            };
            if (!which || *which == Side::Left) apply(p.ear.left_complete, p.ear.left_partial);
            if (!which || *which == Side::Right) apply(p.ear.right_complete, p.ear.right_partial);
          },
          [&](const rcss::ClangCommand& c) {
            p.clang_min = c.min;
            p.clang_max = c.max;
            send_to_player(s, "(ok clang (ver " + std::to_string(c.min) + " " + std::to_string(c.max) + "))");
          },
          [&](const rcss::CompressionCommand&) {
            // What rcssserver answers when built without zlib: fs_server sends plain text only.
            send_to_player(s, "(warning compression_unsupported)");
          },
      },
      command);
}

void Stadium::on_coach_datagram(int i, std::string_view bytes) {
  CoachClient& c = coaches_[i];
  if (!null_terminated(bytes) && c.version >= 8.0) send_to_coach(i, "(warning message_not_null_terminated)");
  const std::string_view text = datagram_text(bytes);
  const Side side = i == 0 ? Side::Left : Side::Right;
  if (text_log_) text_log_->received(engine_, engine_.team_name(side) + "_Coach", text);
  if (is_blank(text)) return;
  for (const rcss::ParsedCoachCommand& pc : rcss::parse_coach_commands(text)) {
    if (!pc.command.ok()) {
      ++stats_.errors_sent;
      send_to_coach(i, "(error illegal_command_form)");
      return;
    }
    std::visit(
        Overloaded{
            [&](const rcss::CoachInitCommand&) { send_to_coach(i, "(error illegal_command_form)"); },
            [&](const rcss::EyeCommand& e) {
              c.eye_on = e.on;
              send_to_coach(i, e.on ? "(ok eye on)" : "(ok eye off)");
            },
            [&](const rcss::LookCommand&) { send_to_coach(i, look_message()); },
            [&](const rcss::CoachSayCommand& say) {
              // Heard by every player in the next cycle (engine audio); clang/freeform lists stay verbatim.
              engine_.coach_say(i == 0 ? sim::CoachId::OnlineLeft : sim::CoachId::OnlineRight, say.message);
              send_to_coach(i, "(ok say)");
            },
            [&](const rcss::CoachChangePlayerTypeCommand& cpt) {
              const Status st = engine_.change_player_type(side, cpt.unum, cpt.type);
              if (!st) return send_to_coach(i, "(warning no_such_player)");
              send_to_coach(i, "(ok change_player_type " + std::to_string(cpt.unum) + " " +
                                   std::to_string(cpt.type) + ")");
              for (int s = 0; s < 22; ++s) {
                const bool mate = side_of(s) == side;
                send_to_player(s, rcss::ChangePlayerTypeMessage{cpt.unum, mate ? std::optional<int>(cpt.type)
                                                                               : std::nullopt}
                                      .to_string());
              }
            },
            [&](const rcss::TeamNamesCommand&) {
              std::string m = "(ok team_names";
              if (!engine_.team_name(Side::Left).empty()) m += " (team l " + engine_.team_name(Side::Left) + ")";
              if (!engine_.team_name(Side::Right).empty()) m += " (team r " + engine_.team_name(Side::Right) + ")";
              send_to_coach(i, m + ")");
            },
            [&](const rcss::DoneCommand&) { c.done = true; },
            [&](const rcss::ByeCommand&) {
              coach_left_[i] = true;
              by_peer_.erase(c.peer);
              by_socket_.erase(c.socket);
              transport_.close_socket(c.socket);
              c = CoachClient{};
            },
            [&](const rcss::EarCommand&) { send_to_coach(i, "(ok ear)"); },
            [&](const rcss::ClangCommand& cl) {
              send_to_coach(i, "(ok clang (ver " + std::to_string(cl.min) + " " + std::to_string(cl.max) + "))");
            },
            [&](const rcss::CompressionCommand&) { send_to_coach(i, "(warning compression_unsupported)"); },
        },
        *pc.command);
    if (!c.connected) return;
  }
}

void Stadium::on_monitor_datagram(int index, std::string_view bytes) {
  const std::string_view text = datagram_text(bytes);
  if (text.substr(0, 11) == "(dispstart)") {
    // The monitor's kick-off button (rcssserver Monitor::parseCommand dispstart).
    if (engine_.play_mode() == rcss::PlayMode::BeforeKickOff) engine_.kick_off();
  } else if (text.substr(0, 9) == "(dispbye)") {
    MonitorClient& m = monitors_[index];
    by_peer_.erase(m.peer);
    by_socket_.erase(m.socket);
    transport_.close_socket(m.socket);
    m.socket = -1;
    m.peer = Endpoint{};
  }
}

}  // namespace fs::server

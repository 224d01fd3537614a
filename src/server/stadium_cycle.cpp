// Stadium: the per-cycle work (rcssserver Stadium::doNewSimulatorStep, sendSenseBody, sendVisuals,
// sendSynchVisuals, sendCoachMessages, doSendThink, checkAutoMode, finalize).
#include <cmath>

#include <spdlog/spdlog.h>

#include "fs/rcss/hear.h"
#include "fs/server/stadium.h"
#include "fs/server/game_log.h"
#include "fs/server/text_log.h"
#ifdef FS_SERVER_HAVE_RCG
#include "fs/sim/rcg_writer.h"
#endif

namespace fs::server {

using rcss::PlayMode;
using rcss::Side;

void Stadium::simulation_step() {
  if (!alive_) return;
  engine_.step();
  write_game_log();
  check_auto_mode();
}

void Stadium::check_auto_mode() {
  if (!sp_.auto_mode) return;
  // rcssserver Stadium::checkAutoMode: before the first kick-off wait kick_off_wait cycles once all 22 players
  // are there (or the game already ran), else at most connect_wait cycles; both counters restart whenever the
  // mode is not before_kick_off.
  const int total = engine_.half_time_cycles() * sp_.nr_normal_halfs;
  if (engine_.play_mode() == PlayMode::BeforeKickOff && engine_.time() < total) {
    if (connected_players() == 22 || engine_.time() > 0) {
      if (kick_off_wait_ == sp_.kick_off_wait) print("Waiting to kick off");
      if (kick_off_wait_ > 0) --kick_off_wait_;
    } else {
      if (connect_wait_ == sp_.connect_wait) print("Waiting for players to connect");
      if (connect_wait_ > 0) --connect_wait_;
    }
    if (kick_off_wait_ <= 0 || connect_wait_ <= 0) engine_.kick_off();
  } else {
    kick_off_wait_ = std::max(0, sp_.kick_off_wait);
    connect_wait_ = std::max(0, sp_.connect_wait);
  }
  if (engine_.play_mode() == PlayMode::TimeOver) {
    if (game_over_wait_ == sp_.game_over_wait) print("Waiting after end of match");
    if (game_over_wait_ > 0) --game_over_wait_;
    if (game_over_wait_ <= 0) finish("Game Over. Exiting...");
  } else {
    game_over_wait_ = sp_.game_over_wait;
  }
}

void Stadium::on_referee(const sim::RefereeMessage& m) {
  // Referee messages go out as they happen, with the time of that moment (facts §8).
  rcss::Hear h;
  h.time = m.time;
  h.sender = rcss::Hear::Sender::Referee;
  h.message = m.text;
  const std::string msg = h.to_string();
  for (int s = 0; s < 22; ++s) send_to_player(s, msg);
  for (int i = 0; i < 2; ++i) send_to_coach(i, msg);
}

void Stadium::send_sense_body() {
  for (int s = 0; s < 22; ++s) {
    if (!players_[s].connected) continue;
    send_sense_body_to(s);
    const bool fullstate = side_of(s) == Side::Left ? sp_.fullstate_l : sp_.fullstate_r;
    if (fullstate) send_to_player(s, fullstate_message(s));
  }
  for (int s = 0; s < 22; ++s)
    if (players_[s].connected) deliver_hear(s);
}

void Stadium::send_sense_body_to(int s) { send_to_player(s, sense_body_message(s)); }

void Stadium::deliver_hear(int s) {
  const Side side = side_of(s);
  const PlayerClient& p = players_[s];
  heard_.clear();
  engine_.hear(side, unum_of(s), heard_);
  for (const sim::HeardMessage& m : heard_) {
    if (!m.coach && !m.self) {
      // (ear ...) filter: complete = with the message text, partial = without it.
      const Side from = m.teammate ? side : (side == Side::Left ? Side::Right : Side::Left);
      const bool complete = from == Side::Left ? p.ear.left_complete : p.ear.right_complete;
      const bool partial = from == Side::Left ? p.ear.left_partial : p.ear.right_partial;
      if (!complete && !partial) continue;
      rcss::Hear h = sim::Sensors::player_hear(m);
      if (!complete) h.message.reset();
      send_to_player(s, h.to_string());
      continue;
    }
    send_to_player(s, sim::Sensors::player_hear(m).to_string());
  }
}

void Stadium::send_visuals() {
  // rcssserver Player::sendVisual: every send_step/4 tick each player without synch_see counts up to its
  // interval (narrow 2, normal 4, wide 8 ticks; halved for low quality).
  for (int s = 0; s < 22; ++s) {
    PlayerClient& p = players_[s];
    if (!p.connected || p.synch_see) continue;
    const sim::PlayerState* ps = engine_.find_player(side_of(s), unum_of(s));
    if (!ps) continue;
    int interval = ps->view_width == sim::ViewWidth::Narrow ? 2 : ps->view_width == sim::ViewWidth::Wide ? 8 : 4;
    if (ps->view_quality == sim::ViewQuality::Low) interval /= 2;
    if (++p.visual_count >= interval) {
      p.visual_count = 0;
      if (auto see = see_message(s)) send_to_player(s, *see);
    }
  }
}

void Stadium::send_synch_visuals() {
  // synch_see: narrow every cycle, normal every 2nd, wide every 3rd (rcssserver Player::synch_see intervals).
  for (int s = 0; s < 22; ++s) {
    PlayerClient& p = players_[s];
    if (!p.connected || !p.synch_see) continue;
    const sim::PlayerState* ps = engine_.find_player(side_of(s), unum_of(s));
    if (!ps) continue;
    const int interval = ps->view_width == sim::ViewWidth::Narrow ? 1 : ps->view_width == sim::ViewWidth::Wide ? 3 : 2;
    if (++p.visual_count >= interval) {
      p.visual_count = 0;
      if (auto see = see_message(s)) send_to_player(s, *see);
    }
  }
}

void Stadium::send_coach_visuals() {
  bool any = false;
  for (const CoachClient& c : coaches_) any |= c.connected && c.eye_on;
  if (!any) return;
  const std::string msg = see_global_message();
  for (int i = 0; i < 2; ++i)
    if (coaches_[i].connected && coaches_[i].eye_on) send_to_coach(i, msg);
}

void Stadium::send_think() {
  keeping_ = sp_.synch_mode;
  for (int s = 0; s < 22; ++s) {
    PlayerClient& p = players_[s];
    p.done = !p.connected;
    if (p.connected) send_to_player(s, "(think)");
  }
  for (int i = 0; i < 2; ++i) {
    CoachClient& c = coaches_[i];
    c.done = !(c.connected && c.eye_on);
    if (!c.done) send_to_coach(i, "(think)");
  }
}

bool Stadium::all_done() const {
  for (const PlayerClient& p : players_)
    if (p.connected && !p.done) return false;
  for (const CoachClient& c : coaches_)
    if (c.connected && c.eye_on && !c.done) return false;
  return true;
}

void Stadium::think_timed_out() {
  run_kept();
  ++stats_.missed_cycles;
  if (engine_.play_mode() != PlayMode::TimeOver) ++stats_.missed_in_game;
  if (engine_.time() > 0) {
    ++missed_in_a_row_;
    spdlog::warn("Someone missed a cycle at {}", engine_.time());
  }
  // rcssserver doSendThink: more than 20 missed cycles in a row shut the server down.
  if (missed_in_a_row_ > 20) finish("Waiting too long for clients! Exiting");
}

void Stadium::cycle_completed() {
  run_kept();
  missed_in_a_row_ = 0;
}

void Stadium::write_game_log() {
#ifdef FS_SERVER_HAVE_RCG
  if (game_log_) game_log_->write_cycle(engine_);
  bool any_monitor = false;
  for (const MonitorClient& m : monitors_) any_monitor |= m.socket >= 0;
  if (any_monitor && engine_.play_mode() != PlayMode::BeforeKickOff) {
    show_buffer_.clear();
    sim::RcgWriter::format_show(engine_, show_buffer_);
    for (const MonitorClient& m : monitors_)
      if (m.socket >= 0) send(m.socket, m.peer, show_buffer_);
  }
#endif
}

void Stadium::close_logs() {
#ifdef FS_SERVER_HAVE_RCG
  if (game_log_) {
    const std::string path = game_log_->finish(engine_, start_time_);
    if (!path.empty()) print("Game log: " + path);
    game_log_.reset();
  }
#endif
  if (text_log_) {
    const std::string path =
        text_log_->finish(start_time_, engine_.team_name(Side::Left), engine_.score(Side::Left),
                          engine_.team_name(Side::Right), engine_.score(Side::Right));
    if (!path.empty()) print("Text log: " + path);
    text_log_.reset();
  }
}

std::string Stadium::result_line() const {
  auto name = [&](Side s) {
    const std::string& n = engine_.team_name(s);
    return n.empty() ? std::string("null") : n;
  };
  return name(Side::Left) + " " + std::to_string(engine_.score(Side::Left)) + " - " +
         std::to_string(engine_.score(Side::Right)) + " " + name(Side::Right);
}

void Stadium::finish(std::string_view why) {
  if (finished_) return;
  finished_ = true;
  alive_ = false;
  print(std::string(why));
  close_logs();
  print("Game Results: '" + engine_.team_name(Side::Left) + "' vs '" + engine_.team_name(Side::Right) +
        "' Score: " + std::to_string(engine_.score(Side::Left)) + " - " + std::to_string(engine_.score(Side::Right)));
  print(result_line());
}

}  // namespace fs::server

#pragma once
/// @file
/// `WorldModel`: the agent's belief about the game, updated from percepts (see percepts.h). Everything is kept
/// in one internal frame where **our goal is at x = -52.5** whatever side we play on (as librcsc does): for a
/// left-side player that is rcssserver's global frame, for a right-side player it is the global frame rotated by
/// 180 deg. `(move)` uses exactly this frame; `to_global()` converts back for logs and the overlay trace.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "fs/rcss/server_param.h"
#include "fs/world/game_mode.h"
#include "fs/world/localization.h"
#include "fs/world/percepts.h"
#include "fs/world/player_object.h"

namespace fs::world {

struct WorldModelOptions {
  bool ignore_fullstate = false;    ///< use only see/sense_body even when fullstate messages arrive
  int forget_player_cycles = 60;    ///< a player not seen for this many cycles is forgotten
};

class WorldModel {
 public:
  explicit WorldModel(WorldModelOptions options = {});

  // ---- set-up ----
  /// `(init SIDE UNUM MODE)` / `(reconnect SIDE MODE)` reply.
  void on_init(SideId side, int unum, rcss::PlayMode mode, const std::string& team_name, bool goalie);
  void set_server_param(const rcss::ServerParam& sp) { sp_ = sp; }
  /// Our player type (id 0 unless changed); the skills read it via self_type().
  void set_self_type(const PlayerTypeParams& t) { self_type_ = t; }
  void set_player_types(std::vector<PlayerTypeParams> types) { player_types_ = std::move(types); }
  /// `(change_player_type UNUM TYPE)` for ourselves.
  void change_self_type(int type_id);

  // ---- per-message updates ----
  /// `(sense_body)`: starts a new cycle (ages everything, dead-reckons self and ball).
  void update_body(const BodyPercept& body);
  /// `(see)`: localisation, ball and players.
  void update_see(const SeePercept& see);
  /// `(fullstate)`: global truth (ignored with `ignore_fullstate`).
  void update_fullstate(const FullstatePercept& fs);
  /// `(hear T referee MSG)`: play mode, goals, time_up.
  void update_referee(int time, const std::string& message);
  /// Called by the agent right after it sent its commands, so dead reckoning knows what was done.
  void note_turn(double moment) { pending_turn_ = moment; }
  void note_move(Vector2D own_pos) { pending_move_ = own_pos; }
  void note_kick() { last_kick_cycle_ = cycle_; }

  // ---- queries (librcsc names) ----
  const SelfObject& self() const { return self_; }
  const BallObject& ball() const { return ball_; }
  /// Teammate slots indexed by unum 1..11 (index 0 unused); our own slot mirrors self().
  const std::array<PlayerObject, 12>& teammates() const { return teammates_; }
  const std::array<PlayerObject, 12>& opponents() const { return opponents_; }
  /// Players seen without a uniform number (their side may be known or not).
  const std::vector<PlayerObject>& unknown_players() const { return unknown_players_; }
  const GameMode& gameMode() const { return game_mode_; }
  /// Server time T of the last message (stays constant during stoppages).
  int time() const { return time_; }
  /// Our own cycle counter: +1 on every sense_body (keeps counting during stoppages).
  int cycle() const { return cycle_; }
  SideId side() const { return side_; }
  int unum() const { return unum_; }
  bool is_goalie() const { return goalie_; }
  const std::string& team_name() const { return team_name_; }
  const std::optional<std::string>& opponent_team_name() const { return opponent_team_name_; }
  int our_score() const { return our_score_; }
  int their_score() const { return their_score_; }
  const rcss::ServerParam& server_param() const { return sp_; }
  const PlayerTypeParams& self_type() const { return self_type_; }
  ViewWidth view_width() const { return view_width_; }
  /// Cycle at which the last see / fullstate arrived.
  int last_see_cycle() const { return last_see_cycle_; }
  int last_fullstate_cycle() const { return last_fullstate_cycle_; }
  bool using_fullstate() const { return !options_.ignore_fullstate && last_fullstate_cycle_ == cycle_; }

  /// Opponents' offside line in the own frame: max(ball x, second-last known opponent x), at least 0.
  double offsideLineX() const;
  /// True if our side restarts play in the current mode.
  bool our_set_play() const { return game_mode_.restart_side() == side_; }
  bool their_set_play() const { return game_mode_.restart_side() && *game_mode_.restart_side() != side_; }
  /// Distance from self to ball, 1e9 when either is unknown.
  double ball_dist() const;
  /// True if the ball is within our kickable area (by the latest estimate).
  bool kickable() const;

  // ---- heard from teammates (say/hear, one cycle old when heard) ----
  /// A teammate saw the ball at `pos` with `vel` last cycle: taken (advanced one step, age 1) unless our own
  /// estimate is as fresh.
  void hear_ball(Vector2D pos, Vector2D vel);
  /// Teammate `unum` was at `pos` last cycle: taken (age 1) unless we saw it more recently.
  void hear_teammate(int unum, Vector2D pos);

  // ---- frames ----
  /// Own frame -> rcssserver global frame (identity for the left side, 180 deg rotation for the right).
  Vector2D to_global(Vector2D own) const { return side_ == SideId::Left ? own : -own; }
  Vector2D to_own(Vector2D global) const { return side_ == SideId::Left ? global : -global; }
  double dir_to_global(double own_deg) const {
    return side_ == SideId::Left ? own_deg : normalize_deg(own_deg + 180.0);
  }
  double dir_to_own(double global_deg) const { return dir_to_global(global_deg); }

 private:
  void update_players_from_see(const SeePercept& see, double head);
  void age_players();
  PlayerObject* match_player(std::array<PlayerObject, 12>& team, const Vector2D& pos);

  WorldModelOptions options_;
  rcss::ServerParam sp_;
  PlayerTypeParams self_type_;
  std::vector<PlayerTypeParams> player_types_;

  SideId side_ = SideId::Left;
  int unum_ = 0;
  bool goalie_ = false;
  std::string team_name_;
  std::optional<std::string> opponent_team_name_;
  GameMode game_mode_;
  int time_ = 0;
  int cycle_ = 0;
  int our_score_ = 0;
  int their_score_ = 0;
  ViewWidth view_width_ = ViewWidth::Normal;

  SelfObject self_;
  BallObject ball_;
  std::array<PlayerObject, 12> teammates_{};
  std::array<PlayerObject, 12> opponents_{};
  std::vector<PlayerObject> unknown_players_;

  std::vector<LandmarkObservation> landmarks_;  // reused per see
  std::optional<double> pending_turn_;
  std::optional<Vector2D> pending_move_;
  int last_turn_count_ = 0;
  int last_move_count_ = 0;
  int last_see_cycle_ = -1000;
  int last_fullstate_cycle_ = -1000;
  int last_kick_cycle_ = -1000;
  bool have_body_ = false;
};

}  // namespace fs::world

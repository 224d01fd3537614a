#pragma once
/// @file
/// fs::sim::Engine: an in-process, headless soccer simulation following rcssserver 19's model (src/stadium.cpp,
/// src/player.cpp, src/object.cpp, src/referee.cpp). No sockets, no clocks: the caller drives it with queue()
/// and step(). Deterministic for a given seed (one std::mt19937_64 per engine; no global state).
///
/// Timing contract (same as rcssserver): a command given to queue() during cycle T is applied at once the way
/// rcssserver applies a parsed command (turn/turn_neck/move/catch change the state immediately; dash, kick and
/// tackle push an acceleration), and its motion effect appears in the next step(). One body command
/// (dash/turn/kick/tackle/catch/move) per player per cycle -- the first wins --, turn_neck has its own slot,
/// change_view/say/pointto/attentionto/change_focus are not limited.

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "fs/common/result.h"
#include "fs/rcss/server_param.h"
#include "fs/sim/command.h"
#include "fs/sim/player_type.h"
#include "fs/sim/state.h"

namespace fs::sim {

class Referee;

struct EngineOptions {
  std::uint64_t seed = 1;          ///< seed of the engine's only RNG (noise, shuffles, catch/tackle draws)
  int auto_kick_off_wait = -1;     ///< cycles spent in before_kick_off before the engine kicks off by itself
                                   ///< (rcssserver auto_mode's kick_off_wait); -1 = only kick_off() starts a half
  std::vector<PlayerType> player_types;  ///< empty -> only type 0 derived from the ServerParam

  /// Error naming the offending field, value and rule.
  Status validate() const;
};

/// A referee announcement, `(hear TIME referee TEXT)` on the wire.
struct RefereeMessage {
  int time = 0;
  std::string text;  ///< play mode name, goal_l_N, half_time, time_up, goalie_catch_ball_l, ...
};

/// A say command as executed (delivery to listeners: Engine::hear()).
struct SayMessage {
  int time = 0;           ///< game time when said
  int speaker = -1;       ///< player index (0..10 left, 11..21 right)
  Vector2D pos;           ///< speaker position when said
  std::string text;
};

/// Who sent a coach message.
enum class CoachId { OnlineLeft, OnlineRight, Trainer };

/// One message a player hears this cycle (v8+ semantics; direction relative to the listener's body).
struct HeardMessage {
  int time = 0;
  std::optional<CoachId> coach;  ///< set for coach messages (then `text` is the message as the coach gave it)
  bool self = false;      ///< the listener's own message
  bool teammate = false;
  int unum = 0;           ///< speaker unum (teammates only on the wire)
  double dir = 0.0;       ///< deg, relative to the listener's body
  std::string text;
};

class Engine {
 public:
  explicit Engine(const rcss::ServerParam& sp, EngineOptions opt = {});
  ~Engine();
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;

  const rcss::ServerParam& server_param() const { return sp_; }
  const std::vector<PlayerType>& player_types() const { return types_; }

  // ---- teams and players -------------------------------------------------------------------------------
  void set_team_name(Side side, std::string name);
  const std::string& team_name(Side side) const { return side == Side::Left ? team_l_ : team_r_; }
  /// Puts a player on the field at rcssserver's initial spot (-3*unum, -37) (right: +3*unum), body 0.
  /// `unum` 0 takes the lowest free number. Errors: team full, unum taken/out of range, second goalie.
  Result<int> add_player(Side side, bool goalie = false, int unum = 0);
  /// `(bye)`: takes the player off the field.
  void remove_player(Side side, int unum);
  /// Sets the player type (index into player_types()).
  Status change_player_type(Side side, int unum, int type);

  // ---- commands and time -------------------------------------------------------------------------------
  /// Applies `c` for that player now, under rcssserver's per-cycle slot rules (see file comment).
  CommandResult queue(Side side, int unum, const Command& c);
  /// One simulation step (rcssserver Stadium::step): move objects, collisions, referee, stamina.
  void step();
  /// Starts the next half from before_kick_off (rcssserver Stadium::kickOff: kick_off_l in even halves,
  /// kick_off_r in odd ones). No effect in other play modes.
  void kick_off();
  /// Changes the play mode as the referee would (announces it, runs the mode-change rules).
  void change_play_mode(PlayMode pm);

  /// Trainer `(recover)`: stamina, effort, recovery, capacity and hear capacity of every player to their maxima.
  void recover() { recover_all(); }
  /// Drops the ball at `pos` (truncated to the pitch, moved out of the penalty areas) and continues in play_on.
  void drop_ball(Vector2D pos);
  /// Monitor `(dispfoul X Y SIDE)`: free kick for `side` at `pos`.
  void award_free_kick(Side side, Vector2D pos);

  // ---- scenario helpers --------------------------------------------------------------------------------
  /// Moves the ball (no referee reaction until the next step).
  void place_ball(Vector2D pos, Vector2D vel = {});
  /// Moves a player; `body` in global degrees when given.
  Status place_player(Side side, int unum, Vector2D pos, std::optional<double> body = {}, Vector2D vel = {});
  /// Overrides the player's stamina model values (scenarios / tests).
  Status set_stamina(Side side, int unum, double stamina, double effort, double recovery, double capacity);

  // ---- ground truth ------------------------------------------------------------------------------------
  const BallState& ball() const { return ball_; }
  /// nullptr when that player is not on the field.
  const PlayerState* find_player(Side side, int unum) const;
  /// All 22 slots, left 1..11 then right 1..11; check `enabled`.
  std::span<const PlayerState> players() const { return players_; }
  PlayMode play_mode() const { return pm_; }
  int time() const { return time_; }
  int stoppage_time() const { return stoppage_time_; }
  /// Number of step() calls so far (monotonic, counts stoppage cycles too).
  long cycle() const { return cycle_; }
  int score(Side side) const { return side == Side::Left ? score_l_ : score_r_; }
  Side kick_off_side() const { return kick_off_side_; }
  /// The goalie holding the ball (free kick after a catch), or nullptr.
  const PlayerState* ball_catcher() const { return catcher_ < 0 ? nullptr : &players_[catcher_]; }
  /// Cycles of one normal half (half_time * 1000 / simulator_step).
  int half_time_cycles() const;

  // ---- messages ----------------------------------------------------------------------------------------
  /// Called for every referee message as it happens (optional).
  void set_referee_listener(std::function<void(const RefereeMessage&)> f) { referee_listener_ = std::move(f); }
  /// Referee messages since the last call, in order (moved into `out`, which is cleared first).
  void take_referee_messages(std::vector<RefereeMessage>& out);
  /// Says executed in the current (open) cycle: what an online coach hears at once.
  const std::vector<SayMessage>& says_this_cycle() const { return says_now_; }
  /// Says executed in the previous cycle, delivered with the current time.
  const std::vector<SayMessage>& says_for_delivery() const { return says_deliver_; }
  /// What player (side, unum) hears this cycle from other players (audio_cut_dist, hear capacity per team,
  /// attentionto first), plus its own say. Consumes hear capacity, so call it once per player per cycle.
  void hear(Side side, int unum, std::vector<HeardMessage>& out);

  /// A coach message (online coach freeform/clang text such as `(freeform "hi")`, or the trainer's): heard by
  /// every player in the next cycle, not limited by distance or hear capacity.
  void coach_say(CoachId from, std::string text);
  /// v18+ clients use synch_see (the default); a client of an older version sees on the 150 ms grid.
  Status set_synch_see(Side side, int unum, bool on);

  /// Index 0..21 of a player slot.
  static int index(Side side, int unum) { return (side == Side::Left ? 0 : kMaxPlayers) + unum - 1; }

 private:
  friend class Referee;

  // rcssserver Stadium helpers
  void place_ball_for(PlayMode pm, Side kick_off_side, Vector2D pos);  // placeBall(pm, side, pos)
  void place_ball_side(Side kick_off_side, Vector2D pos);               // placeBall(side, pos)
  void collisions();
  void place_players_in_field();
  void call_half_time(Side kick_off_side, int half_time_count);
  void recover_all();
  void announce(std::string_view text);
  void inc_movable_objects();
  void move_object(int idx);  // MPObject::_inc for a player index or the ball (idx 22)
  void update_stamina(PlayerState& p);
  void red_card(PlayerState& p);

  // commands
  CommandResult do_dash(PlayerState& p, const cmd::Dash& c);
  CommandResult do_turn(PlayerState& p, const cmd::Turn& c);
  CommandResult do_kick(PlayerState& p, const cmd::Kick& c);
  CommandResult do_tackle(PlayerState& p, const cmd::Tackle& c);
  CommandResult do_catch(PlayerState& p, const cmd::Catch& c);
  CommandResult do_move(PlayerState& p, const cmd::Move& c);
  CommandResult do_say(PlayerState& p, const cmd::Say& c);
  CommandResult do_pointto(PlayerState& p, const cmd::PointTo& c);
  CommandResult do_attentionto(PlayerState& p, const cmd::AttentionTo& c);

  double drand(double lo, double hi);
  Vector2D noise_vector(double max_len);
  const PlayerType& type_of(const PlayerState& p) const { return types_[p.type]; }
  bool ball_kickable(const PlayerState& p) const;
  int player_index(const PlayerState& p) const { return index(p.side, p.unum); }

  rcss::ServerParam sp_;
  EngineOptions opt_;
  std::vector<PlayerType> types_;
  std::mt19937_64 rng_;

  std::string team_l_, team_r_;
  BallState ball_;
  std::array<PlayerState, 2 * kMaxPlayers> players_{};
  std::array<int, 2 * kMaxPlayers + 1> order_{};  // shuffled move order, 22 = ball
  PlayMode pm_ = PlayMode::BeforeKickOff;
  int time_ = 0;
  int stoppage_time_ = 0;
  long cycle_ = 0;
  int score_l_ = 0, score_r_ = 0;
  Side kick_off_side_ = Side::Left;
  int catcher_ = -1;
  int kick_off_wait_ = 0;
  int last_playon_start_ = 0;
  std::unique_ptr<Referee> referee_;

  std::vector<RefereeMessage> referee_msgs_;
  std::function<void(const RefereeMessage&)> referee_listener_;
  std::vector<SayMessage> says_now_, says_deliver_;
  std::vector<std::pair<CoachId, std::string>> coach_now_, coach_deliver_;
};

}  // namespace fs::sim

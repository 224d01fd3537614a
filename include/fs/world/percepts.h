#pragma once
/// @file
/// What one server message tells the world model, decoupled from the wire format: the protocol library
/// (fs_rcss) parses a datagram, `rcss_adapter.h` turns the typed message into one of these percepts, and
/// `WorldModel` only ever consumes percepts. Landmark names are already resolved to their **global rcssserver**
/// positions (never mirrored); the world model mirrors them for a right-side player.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "fs/common/vector2d.h"
#include "fs/rcss/play_mode.h"

namespace fs::world {

/// Which side of the field a team plays on (rcssserver's `l` / `r`).
enum class SideId { Left, Right };

inline char side_char(SideId s) { return s == SideId::Left ? 'l' : 'r'; }

/// One seen landmark (flag or goal) with its known global position.
struct SeenFlag {
  Vector2D global_pos;  ///< landmark position in rcssserver's global frame (m)
  double dist = 0.0;    ///< observed distance (m), quantized by the server
  double dir = 0.0;     ///< observed direction relative to the head (deg, + toward +y)
};

/// One seen field line: `(l l|r|t|b)`.
struct SeenLine {
  enum class Id { Left, Right, Top, Bottom } id = Id::Left;  ///< global line x=-52.5, x=52.5, y=-34, y=34
  double dist = 0.0;  ///< distance to the line along the view centre (m)
  double dir = 0.0;   ///< angle between the line of sight and the line (deg)
};

/// The ball as seen: distance may be missing (far), motion only within ball_vel_far_length.
struct SeenBall {
  std::optional<double> dist;     ///< m
  double dir = 0.0;               ///< deg, relative to the head
  std::optional<double> dist_chg; ///< radial velocity term (m/cycle), relative to own motion
  std::optional<double> dir_chg;  ///< angular velocity (deg/cycle), relative to own motion
  bool behind = false;            ///< upper-case `(B)`: close but outside the view cone
};

/// A seen player; team and uniform number may be unknown (far away).
struct SeenPlayer {
  std::optional<std::string> team;  ///< team name, nullopt for `(p)`
  std::optional<int> unum;          ///< 1..11, nullopt when not seen
  bool goalie = false;
  std::optional<double> dist;       ///< m
  double dir = 0.0;                 ///< deg, relative to the head
  std::optional<double> dist_chg;
  std::optional<double> dir_chg;
  std::optional<double> body_dir;   ///< that player's body direction relative to our head (deg)
  std::optional<double> head_dir;   ///< that player's head direction relative to our head (deg)
  bool kicking = false;             ///< `k` flag
  bool tackling = false;            ///< `t` flag
  bool behind = false;              ///< upper-case `(P)`
};

/// `(see T ...)`.
struct SeePercept {
  int time = 0;
  std::vector<SeenFlag> flags;
  std::vector<SeenLine> lines;
  std::optional<SeenBall> ball;
  std::vector<SeenPlayer> players;
};

enum class ViewWidth { Narrow, Normal, Wide };

/// `(sense_body T ...)`: the subset the world model uses.
struct BodyPercept {
  int time = 0;
  ViewWidth view_width = ViewWidth::Normal;
  double stamina = 8000.0;
  double effort = 1.0;
  double stamina_capacity = 130600.0;
  double speed = 0.0;      ///< |velocity| (m/cycle), after this cycle's decay
  double speed_dir = 0.0;  ///< velocity direction relative to the head (deg)
  double neck = 0.0;       ///< head angle relative to the body (deg)
  int kick_count = 0, dash_count = 0, turn_count = 0, say_count = 0, turn_neck_count = 0;
  int catch_count = 0, move_count = 0, change_view_count = 0;
  int tackle_expires = 0;  ///< cycles the player stays frozen after a tackle
  int foul_charged = 0;    ///< cycles frozen by a foul
};

/// One player in a fullstate (global, not mirrored).
struct FullstatePlayer {
  SideId side = SideId::Left;
  int unum = 0;
  bool goalie = false;
  int type = 0;
  Vector2D pos;          ///< global (m)
  Vector2D vel;          ///< global (m/cycle)
  double body = 0.0;     ///< global body direction (deg)
  double neck = 0.0;     ///< relative to the body (deg)
  double stamina = 8000.0;
};

/// `(fullstate T ...)` (v8+): global truth, only when the server runs with fullstate_l/r.
struct FullstatePercept {
  int time = 0;
  std::optional<rcss::PlayMode> play_mode;
  int our_score = 0;
  int their_score = 0;
  Vector2D ball_pos;  ///< global
  Vector2D ball_vel;  ///< global
  std::vector<FullstatePlayer> players;
};

/// Heterogeneous player type values the skills need (`(player_type ...)`; id 0 = ServerParam values).
struct PlayerTypeParams {
  int id = 0;
  double player_speed_max = 1.05;  ///< m/cycle
  double stamina_inc_max = 45.0;
  double player_decay = 0.4;
  double inertia_moment = 5.0;
  double dash_power_rate = 0.006;
  double player_size = 0.3;        ///< m
  double kickable_margin = 0.7;    ///< m
  double kick_rand = 0.1;
  double extra_stamina = 50.0;
  double effort_max = 1.0;
  double effort_min = 0.6;
  double kick_power_rate = 0.027;
  double catchable_area_l_stretch = 1.0;
};

}  // namespace fs::world

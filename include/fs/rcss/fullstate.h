#pragma once
/// @file
/// `(fullstate T ...)`, v8+ form (rcssserver src/fullstatesender.cpp), sent when server::fullstate_l/r is on.
/// Positions, velocities and body angles are global and not mirrored for the right team; the score is
/// (own, opponent) for the receiver.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fs/common/result.h"
#include "fs/rcss/object_name.h"
#include "fs/rcss/play_mode.h"
#include "fs/rcss/types.h"

namespace fs::rcss {

namespace sexp { class Value; }

struct FullState {
  /// `(count KICK DASH TURN CATCH MOVE TURN_NECK CHANGE_VIEW SAY [CHANGE_FOCUS])`
  struct Counts {
    int kick = 0, dash = 0, turn = 0, catch_count = 0, move = 0, turn_neck = 0, change_view = 0, say = 0;
    std::optional<int> change_focus;  ///< v18+
    bool operator==(const Counts&) const = default;
  };
  /// `(arm (movable N) (expires N) (target DIST DIR) (count N))`
  struct Arm {
    int movable = 0, expires = 0;
    double target_dist = 0.0, target_dir = 0.0;
    int count = 0;
    bool operator==(const Arm&) const = default;
  };
  /// `((p SIDE UNUM [g] TYPE) X Y VX VY BODY NECK [ARMDIST ARMDIR] [(focus_point D A)] (stamina S E R C) [t|k|f] [r|y])`
  struct Player {
    Side side = Side::Left;
    int unum = 0;
    bool goalie = false;
    int type = 0;
    double x = 0, y = 0, vx = 0, vy = 0;  ///< global, m and m/cycle
    double body = 0;                      ///< global body angle, deg
    double neck = 0;                      ///< relative to body, deg
    std::optional<double> arm_dist;       ///< while pointing: target distance, m
    std::optional<double> arm_dir;        ///< while pointing: target direction, **radians**
    std::optional<double> focus_point_dist, focus_point_dir;  ///< v18+
    double stamina = 0, effort = 0, recovery = 0;
    std::optional<double> stamina_capacity;  ///< v13+
    ActionFlag action = ActionFlag::None;
    Card card = Card::None;
    bool operator==(const Player&) const = default;
  };

  int time = 0;
  std::string play_mode;   ///< as sent (a PlayMode name, or e.g. goalie_catch_ball_l)
  ViewQuality view_quality = ViewQuality::High;
  ViewWidth view_width = ViewWidth::Normal;
  Counts count;
  std::optional<Arm> arm;
  int score_our = 0, score_their = 0;
  double ball_x = 0, ball_y = 0, ball_vx = 0, ball_vy = 0;
  std::vector<Player> players;

  static Result<FullState> parse(std::string_view text);
  static Result<FullState> from_sexp(const sexp::Value& list);
  std::string to_string() const;
  bool operator==(const FullState&) const = default;
};

}  // namespace fs::rcss

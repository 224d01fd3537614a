#pragma once
/// @file
/// `(see T OBJ...)` for players (v7+; rcssserver src/visualsenderplayer.cpp, serializerplayerstdv*.cpp).
///
/// Object field layouts (after the name): `DIR` | `DIST DIR` | `DIST DIR DISTCHG DIRCHG`; players additionally
/// `DIST DIR POINTDIR`, `DIST DIR DISTCHG DIRCHG BODYDIR HEADDIR [POINTDIR]`, each optionally followed by `t`/`k`.
/// All directions are relative to the observer's head, degrees, positive toward +y (clockwise on a monitor).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fs/common/result.h"
#include "fs/rcss/object_name.h"
#include "fs/rcss/types.h"

namespace fs::rcss {

namespace sexp { class Value; }

struct SeenObject {
  ObjectName name;
  std::optional<double> dist;      ///< m (quantised); absent in the direction-only (low quality / far) layout
  double dir = 0.0;                ///< deg, relative to the head
  std::optional<double> dist_chg;  ///< m/cycle
  std::optional<double> dir_chg;   ///< deg/cycle
  std::optional<double> body_dir;  ///< players: their body direction relative to the observer's head, deg
  std::optional<double> head_dir;  ///< players: their head direction relative to the observer's head, deg
  std::optional<double> point_dir; ///< players: their pointing direction, deg (v8+, only while pointing)
  ActionFlag action = ActionFlag::None;  ///< players: `t` / `k`
  Card card = Card::None;                ///< players: `y` / `r` (not sent to players by 19.0.0; accepted)

  bool operator==(const SeenObject&) const = default;
};

struct See {
  int time = 0;
  std::vector<SeenObject> objects;  ///< in message order (flags/goals, ball, players, lines)

  static Result<See> parse(std::string_view text);
  static Result<See> from_sexp(const sexp::Value& list);
  std::string to_string() const;
  /// Appends the message to `out` (no allocation when `out` has capacity).
  void append_to(std::string& out) const;
  bool operator==(const See&) const = default;
};

/// One object of the coach's `(see_global T ...)`: global position (and velocity, body, neck for movables).
struct GlobalObject {
  ObjectName name;             ///< `(b)`, `(g l)`, `(g r)`, `(p "TEAM" N [goalie])`
  double x = 0.0, y = 0.0;     ///< m, global frame
  std::optional<double> vx, vy;      ///< m/cycle (ball, players)
  std::optional<double> body, neck;  ///< players: body (global) and neck (relative) angle, deg
  std::optional<double> point_dir;   ///< players while pointing, deg
  ActionFlag action = ActionFlag::None;
  Card card = Card::None;
  bool operator==(const GlobalObject&) const = default;
};

/// `(see_global T ...)` sent to the online coach with eye on (and to the trainer after `(look)` as `(ok look T ...)`).
struct SeeGlobal {
  int time = 0;
  std::vector<GlobalObject> objects;

  static Result<SeeGlobal> parse(std::string_view text);
  static Result<SeeGlobal> from_sexp(const sexp::Value& list);
  std::string to_string() const;
  bool operator==(const SeeGlobal&) const = default;
};

}  // namespace fs::rcss

#pragma once
/// @file
/// The name part of a see / see_global object, v7+ short names: `(b)`, `(p "TEAM" UNUM [goalie])`, `(p "TEAM")`,
/// `(p)`, `(f ...)`, `(g l|r)`, `(l l|r|t|b)`, and the upper-case "close but not in view" forms `(B)`, `(P)`, `(F)`,
/// `(G)`.

#include <cstdint>
#include <optional>
#include <string>

#include "fs/common/result.h"
#include "fs/rcss/field.h"

namespace fs::rcss {

namespace sexp { class Value; }

enum class ObjectType : std::uint8_t { Ball, Player, Flag, Goal, Line };

struct ObjectName {
  ObjectType type = ObjectType::Ball;
  /// Upper-case name: the object is within visible_distance behind the player, not in the view cone; it carries
  /// no team/unum/landmark.
  bool close = false;
  std::string team;              ///< players: team name without quotes, empty = team unknown
  std::optional<int> unum;       ///< players: uniform number if known
  bool goalie = false;           ///< players: `goalie` marker
  int landmark = -1;             ///< flags and goals: index into kLandmarks (-1 for close `(F)`/`(G)`)
  LineId line = LineId::Left;    ///< lines

  /// Reads the name list (e.g. the `(p "a" 3)` of `((p "a" 3) 10 20)`); errors name the offending token.
  static Result<ObjectName> from_sexp(const sexp::Value& name);
  /// As from_sexp, filling `out` in place (the see parser's allocation-free path); `out` must be default-valued.
  static Status read(const sexp::Value& name, ObjectName& out);
  /// Appends the name list in rcssserver's form.
  void append_to(std::string& out) const;
  bool operator==(const ObjectName&) const = default;
};

/// Per-player action marker after the numbers: `t` tackling, `k` kicked (v13+), `f` foul-charged (coach v14+).
enum class ActionFlag : std::uint8_t { None, Tackle, Kick, Foul };

}  // namespace fs::rcss

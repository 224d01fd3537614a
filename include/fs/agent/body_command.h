#pragma once
/// @file
/// The actions one cycle produces (librcsc's body/neck/view effectors): at most one body command, an optional
/// neck turn and view change. `CycleCommands::to_string()` composes the single datagram the agent sends.

#include <optional>
#include <string>
#include <string_view>

#include "fs/common/vector2d.h"

namespace fs::agent {

/// One body command (the server executes at most one per cycle; src/player.cpp).
struct BodyCommand {
  enum class Kind { None, Turn, Dash, Kick, Move, Catch, Tackle } kind = Kind::None;
  double a = 0.0;  ///< turn: moment (deg); dash/kick: power; move: x (own frame, m); catch/tackle: dir (deg)
  double b = 0.0;  ///< dash/kick: direction relative to the body (deg); move: y (m)

  static BodyCommand none() { return {}; }
  static BodyCommand turn(double moment) { return {Kind::Turn, moment, 0.0}; }
  static BodyCommand dash(double power, double dir = 0.0) { return {Kind::Dash, power, dir}; }
  static BodyCommand kick(double power, double dir) { return {Kind::Kick, power, dir}; }
  static BodyCommand move(Vector2D p) { return {Kind::Move, p.x, p.y}; }
  static BodyCommand catch_ball(double dir) { return {Kind::Catch, dir, 0.0}; }
  static BodyCommand tackle(double dir) { return {Kind::Tackle, dir, 0.0}; }

  bool is_none() const { return kind == Kind::None; }
  /// rcssserver syntax, e.g. `(dash 100 0)`; empty for None. Values are clamped to the server's ranges.
  std::string to_string() const;
  /// The command's name as rcssserver spells it (`dash`); empty for None.
  std::string_view name() const;
};

/// Everything sent in one cycle.
struct CycleCommands {
  BodyCommand body;
  std::optional<double> turn_neck;          ///< relative neck moment (deg)
  std::optional<std::string> change_view;   ///< "narrow" | "normal" | "wide"
  std::optional<std::string> say;           ///< <= 10 characters of the allowed set
  bool done = false;                        ///< append `(done)` (synch mode)

  std::string to_string() const;
};

}  // namespace fs::agent

#pragma once
/// @file
/// Formation sources behind one interface (librcsc's Formation): given the world (ball position, context),
/// the 11 target positions of our team in the world model's own frame (our goal at x = -52.5), index 0 = unum 1.
///  - `StaticFormation`: fixed 4-4-2 home positions;
///  - `SbspFormation`: Situation Based Strategic Positioning (Reis, Lau, Oliveira 2001): home position plus an
///    attraction toward the ball per role, clipped to a rectangle per role;
///  - `LearnedFormation` (learned_formation.h): one FormationModel per context via fs_learn.

#include <array>
#include <memory>
#include <string>
#include <string_view>

#include "fs/common/result.h"
#include "fs/common/vector2d.h"
#include "fs/world/world_model.h"

namespace fs::agent {

using Targets = std::array<Vector2D, 11>;

class Formation {
 public:
  virtual ~Formation() = default;
  /// Targets for the current situation (own frame, m). Uses the ball estimate (centre spot when unknown).
  virtual Targets targets(const world::WorldModel& wm) const { return targets_for(ball_or_centre(wm), context_of(wm)); }
  /// Targets for a ball at `ball` (own frame) in context `context` (see context_of()).
  virtual Targets targets_for(Vector2D ball, std::string_view context) const = 0;
  /// Short name for logs ("static", "sbsp", "learned").
  virtual std::string name() const = 0;

  static Vector2D ball_or_centre(const world::WorldModel& wm) { return wm.ball().pos.value_or(Vector2D{}); }
  /// Built-in context from the play mode until the context library is wired in: "before_kick_off" (moves
  /// allowed), "our_set_play", "their_set_play", "play_on".
  static std::string context_of(const world::WorldModel& wm);
};

/// Role data of the 4-4-2 used by the static and SBSP formations.
struct RoleSpec {
  Vector2D home;       ///< home position with the ball on the centre spot (own frame, m)
  Vector2D attraction; ///< SBSP: fraction of the ball's x/y offset added to the home position
  Vector2D min, max;   ///< SBSP: rectangle the target is clipped to
};

/// The built-in SBSP 4-4-2 (unum 1 goalie, 2-5 defenders, 6-9 midfielders, 10-11 forwards).
const std::array<RoleSpec, 11>& default_roles();
/// The static formation's fixed positions (a 4-4-2 over the whole pitch, own frame).
const std::array<Vector2D, 11>& static_positions();

class StaticFormation final : public Formation {
 public:
  Targets targets_for(Vector2D ball, std::string_view context) const override;
  std::string name() const override { return "static"; }
};

class SbspFormation final : public Formation {
 public:
  explicit SbspFormation(std::array<RoleSpec, 11> roles = default_roles()) : roles_(roles) {}
  Targets targets_for(Vector2D ball, std::string_view context) const override;
  std::string name() const override { return "sbsp"; }

 private:
  std::array<RoleSpec, 11> roles_;
};

/// Field limits and the offside rule applied to every target (own frame): |x| <= 51, |y| <= 32, and in the
/// opponent half x <= offside_line - 0.5.
Vector2D constrain_target(Vector2D target, double offside_line_x);

/// `static` | `sbsp` | `learned` (with `formations_dir`). Learned falls back to the static formation when the
/// directory cannot be loaded; `note` then says why (and on success lists the contexts that have a model).
Result<std::unique_ptr<Formation>> make_formation(std::string_view kind, const std::string& formations_dir,
                                                  std::string* note = nullptr);

}  // namespace fs::agent

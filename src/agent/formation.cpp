#include "fs/agent/formation.h"

#include <algorithm>

#include "fs/agent/learned_formation.h"

namespace fs::agent {

std::string Formation::context_of(const world::WorldModel& wm) {
  const auto& gm = wm.gameMode();
  if (gm.allows_move()) return "before_kick_off";
  if (wm.our_set_play()) return "our_set_play";
  if (wm.their_set_play()) return "their_set_play";
  return "play_on";
}

const std::array<RoleSpec, 11>& default_roles() {
  // Home positions of a 4-4-2 with the ball at the centre; attraction and rectangles as in the SBSP papers'
  // spirit: defenders follow the ball little in x, forwards stay high, everybody shifts toward the ball's side.
  static const std::array<RoleSpec, 11> roles = {{
      {{-50.0, 0.0}, {0.05, 0.12}, {-51.0, -7.0}, {-44.0, 7.0}},      // 1 goalie
      {{-32.0, -7.0}, {0.55, 0.25}, {-47.0, -20.0}, {10.0, 10.0}},    // 2 centre back
      {{-32.0, 7.0}, {0.55, 0.25}, {-47.0, -10.0}, {10.0, 20.0}},     // 3 centre back
      {{-30.0, -22.0}, {0.55, 0.35}, {-47.0, -32.0}, {15.0, 0.0}},    // 4 left back
      {{-30.0, 22.0}, {0.55, 0.35}, {-47.0, 0.0}, {15.0, 32.0}},      // 5 right back
      {{-12.0, -8.0}, {0.65, 0.40}, {-40.0, -25.0}, {35.0, 15.0}},    // 6 centre mid
      {{-12.0, 8.0}, {0.65, 0.40}, {-40.0, -15.0}, {35.0, 25.0}},     // 7 centre mid
      {{-9.0, -24.0}, {0.65, 0.40}, {-38.0, -32.0}, {42.0, -2.0}},    // 8 left mid
      {{-9.0, 24.0}, {0.65, 0.40}, {-38.0, 2.0}, {42.0, 32.0}},       // 9 right mid
      {{4.0, -8.0}, {0.70, 0.35}, {-20.0, -25.0}, {47.0, 20.0}},      // 10 forward
      {{4.0, 8.0}, {0.70, 0.35}, {-20.0, -20.0}, {47.0, 25.0}},       // 11 forward
  }};
  return roles;
}

const std::array<Vector2D, 11>& static_positions() {
  // A fixed 4-4-2 spread over the whole pitch (no ball dependence at all): the weakest sensible baseline.
  static const std::array<Vector2D, 11> pos = {{{-50.0, 0.0}, {-33.0, -8.0}, {-33.0, 8.0}, {-30.0, -24.0},
                                                {-30.0, 24.0}, {-8.0, -9.0}, {-8.0, 9.0}, {-5.0, -26.0},
                                                {-5.0, 26.0}, {18.0, -8.0}, {18.0, 8.0}}};
  return pos;
}

Targets StaticFormation::targets_for(Vector2D, std::string_view) const {
  Targets t;
  for (int i = 0; i < 11; ++i) t[i] = static_positions()[i];
  return t;
}

Targets SbspFormation::targets_for(Vector2D ball, std::string_view) const {
  Targets t;
  for (int i = 0; i < 11; ++i) {
    const RoleSpec& r = roles_[i];
    Vector2D p{r.home.x + r.attraction.x * ball.x, r.home.y + r.attraction.y * ball.y};
    p.x = std::clamp(p.x, r.min.x, r.max.x);
    p.y = std::clamp(p.y, r.min.y, r.max.y);
    t[i] = p;
  }
  return t;
}

Vector2D constrain_target(Vector2D p, double offside_line_x) {
  p.x = std::clamp(p.x, -51.0, 51.0);
  p.y = std::clamp(p.y, -32.0, 32.0);
  if (p.x > 0.0) p.x = std::min(p.x, std::max(0.0, offside_line_x - 0.5));
  return p;
}

Result<std::unique_ptr<Formation>> make_formation(std::string_view kind, const std::string& dir,
                                                  std::string* note) {
  if (kind == "static") return std::unique_ptr<Formation>(std::make_unique<StaticFormation>());
  if (kind == "sbsp") return std::unique_ptr<Formation>(std::make_unique<SbspFormation>());
  if (kind == "learned") {
    std::vector<std::string> loaded;
    auto learned = LearnedFormation::load(dir, &loaded);
    if (learned) {
      if (note) {
        *note = "learned formation: models for";
        for (const auto& c : loaded) *note += " " + c;
      }
      return std::unique_ptr<Formation>(std::move(*learned));
    }
    if (note) *note = "learned formation unavailable (" + learned.error().message + "), using static";
    return std::unique_ptr<Formation>(std::make_unique<StaticFormation>());
  }
  return Error{"unknown formation kind '" + std::string(kind) + "' (expected learned, static or sbsp)"};
}

}  // namespace fs::agent

#include "fs/agent/attack_line.h"

#include <algorithm>

namespace fs::agent {

Vector2D attack_line_target(const Targets& targets, int role, double offside_line_x, Vector2D ball,
                            const AttackLineOptions& options) {
  Vector2D t = targets[static_cast<std::size_t>(std::clamp(role, 1, 11) - 1)];
  if (role <= 1) return t;
  int ahead = 0;
  for (int r = 2; r <= 11; ++r)
    if (r != role && targets[static_cast<std::size_t>(r - 1)].x > t.x) ++ahead;
  if (ahead >= options.forwards) return t;
  const double line = std::min(offside_line_x - options.line_gap, ball.x + options.max_ahead_of_ball);
  t.x = std::max(t.x, line);
  return t;
}

}  // namespace fs::agent

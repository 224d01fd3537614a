#include "fs/agent/context_source.h"

#include <algorithm>

#include "fs/agent/formation.h"
#include "fs/agent/intercept.h"

namespace fs::agent {

Result<ContextSource> ContextSource::load(const std::string& path) {
  auto cfg = context::load_context_config(path);
  if (!cfg) return cfg.error();
  ContextSource s;
  s.machine_ = std::make_shared<context::ContextMachine>(std::move(*cfg));
  s.current_ = s.machine_->current().name;
  return s;
}

context::GameState ContextSource::game_state(const world::WorldModel& wm) {
  context::GameState g;
  g.play_mode = wm.gameMode().play_mode;
  g.our_side = wm.side() == world::SideId::Left ? rcss::Side::Left : rcss::Side::Right;
  g.ball = wm.ball().pos.value_or(Vector2D{});
  g.score_diff = wm.our_score() - wm.their_score();
  g.time = wm.time();
  if (!wm.ball().pos) return g;
  // Ball control from intercept times (our own estimates for everybody, the same model as the chaser choice).
  const auto& sp = wm.server_param();
  auto fastest = [&](const std::array<world::PlayerObject, 12>& team, bool mates) {
    int best = -1;
    for (int u = 1; u <= 11; ++u) {
      const auto& p = team[u];
      if (!p.known(10)) continue;
      RunnerState r{*p.pos, p.vel, p.body, 1.0};
      const int c = intercept(r, *wm.ball().pos, wm.ball().vel, sp, wm.self_type()).cycle;
      if (best < 0 || c < best) best = c;
    }
    if (mates && wm.self().pos) {
      const int c = intercept(self_runner(wm), *wm.ball().pos, wm.ball().vel, sp, wm.self_type()).cycle;
      if (best < 0 || c < best) best = c;
    }
    return best;
  };
  const int ours = fastest(wm.teammates(), true);
  const int theirs = fastest(wm.opponents(), false);
  g.ball_control = context::ball_control_from_intercept(ours, theirs);
  // Break-through: an opponent at the ball is deeper than all our known field players.
  double last_defender = 1e9;
  for (int u = 1; u <= 11; ++u) {
    const auto& p = wm.teammates()[u];
    if (p.known(20) && !p.goalie && u != 1) last_defender = std::min(last_defender, p.pos->x);
  }
  for (int u = 1; u <= 11; ++u) {
    const auto& o = wm.opponents()[u];
    if (o.known(5) && o.pos->dist(*wm.ball().pos) < 2.0 && o.pos->x < last_defender) g.opponent_broke_through = true;
  }
  return g;
}

const std::string& ContextSource::update(const world::WorldModel& wm) {
  if (machine_) {
    current_ = machine_->update(game_state(wm)).name;
  } else {
    current_ = Formation::context_of(wm);
  }
  return current_;
}

}  // namespace fs::agent

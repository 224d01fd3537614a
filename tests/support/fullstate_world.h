#pragma once
// World models fed with a fullstate (the global truth) for the decision tests: no vision, no noise.

#include <utility>
#include <vector>

#include "fs/world/world_model.h"

namespace fs::testing {

/// A player of a fullstate, global frame.
inline world::FullstatePlayer fullstate_player(world::SideId side, int unum, Vector2D pos, double body = 0.0,
                                               bool goalie = false) {
  return {.side = side, .unum = unum, .goalie = goalie, .pos = pos, .body = body};
}

/// One cycle of `wm`: the sense_body `body`, then a fullstate of the given play mode, ball and players.
inline void next_fullstate_cycle(world::WorldModel& wm, rcss::PlayMode mode, Vector2D ball, Vector2D ball_vel,
                                 std::vector<world::FullstatePlayer> players, const world::BodyPercept& body = {}) {
  wm.update_body(body);
  wm.update_fullstate({.play_mode = mode, .ball_pos = ball, .ball_vel = ball_vel, .players = std::move(players)});
}

/// The world of player `unum` of `side` (the goalie when unum is 1, team "T") after one such cycle.
inline world::WorldModel fullstate_world(world::SideId side, int unum, rcss::PlayMode mode, Vector2D ball,
                                         std::vector<world::FullstatePlayer> players) {
  world::WorldModel wm;
  wm.on_init(side, unum, mode, "T", unum == 1);
  next_fullstate_cycle(wm, mode, ball, {}, std::move(players));
  return wm;
}

}  // namespace fs::testing

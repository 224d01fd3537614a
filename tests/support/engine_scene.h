#pragma once
// A scene on the in-process engine for the skill tests: teams "A" (left) and "B" (right), players placed in the
// global frame, and one left player's world model fed with the engine's truth.

#include <gtest/gtest.h>

#include "fs/rcss/server_param.h"
#include "fs/scenario/skill_scenarios.h"
#include "fs/sim/engine.h"

namespace fs::testing {

struct EngineScene {
  rcss::ServerParam sp;
  sim::Engine eng{sp};

  EngineScene() {
    eng.set_team_name(sim::Side::Left, "A");
    eng.set_team_name(sim::Side::Right, "B");
  }

  /// Adds player `unum` of `side` at `pos`, its body at `body` degrees.
  void put(sim::Side side, int unum, Vector2D pos, double body, bool goalie = false) {
    ASSERT_TRUE(eng.add_player(side, goalie, unum).ok()) << unum;
    ASSERT_TRUE(eng.place_player(side, unum, pos, body).ok()) << unum;
  }

  /// Play on, and the world of our (left) player `unum` as of the engine's current state.
  world::WorldModel world_of(int unum) {
    if (eng.play_mode() != rcss::PlayMode::PlayOn) eng.change_play_mode(rcss::PlayMode::PlayOn);
    auto wm = scenario::make_engine_world(eng, sim::Side::Left, unum);
    scenario::sync_world_from_engine(wm, eng, sim::Side::Left, unum);
    return wm;
  }
};

}  // namespace fs::testing

#pragma once
/// @file
/// A simple scripted attacking team on the engine's ground truth (no perception): every attacker runs to its own
/// spot in front of the goal it attacks; the one at the ball shoots within `shoot_distance`, sometimes passes to
/// an attacker nearer the goal with a free lane (always when pressed), otherwise dribbles toward the goal; the attacker nearest a
/// loose ball chases it. Turns and dashes obey the server's limits (moment, inertia, dash power, stamina), kicks
/// the kick power rate, so the attack moves as real players would.

#include <cstdint>
#include <random>
#include <vector>

#include "fs/sim/engine.h"

namespace fs::scenario {

struct ScriptedAttackOptions {
  std::vector<Vector2D> spots;      ///< per attacker (same order as the unums given to ScriptedAttack), global
  double dash_power = 80.0;         ///< running to a spot (0..100); chasing the ball uses 100
  double pass_probability = 0.05;   ///< per cycle with the ball, when a pass is on
  double pressed_distance = 4.0;    ///< passes whenever an opponent is this close and a pass is on (m)
  double shoot_distance = 22.0;     ///< shoots when this close to the goal centre (m)
  double dribble_speed = 0.8;       ///< ball speed of a dribble kick (m/cycle)
};

class ScriptedAttack {
 public:
  /// `side` attacks the other side's goal; `unums` are the attackers (index i runs to options.spots[i]).
  ScriptedAttack(sim::Side side, std::vector<int> unums, ScriptedAttackOptions options, std::uint64_t seed);
  /// Queues this cycle's commands from the engine's truth.
  void act(sim::Engine& engine);
  int shots() const { return shots_; }
  int passes() const { return passes_; }

 private:
  void run_to(sim::Engine& e, const sim::PlayerState& p, Vector2D to, double power);
  void kick_to_velocity(sim::Engine& e, const sim::PlayerState& p, Vector2D vel);

  sim::Side side_;
  std::vector<int> unums_;
  ScriptedAttackOptions options_;
  std::mt19937_64 rng_;
  int shots_ = 0;
  int passes_ = 0;
};

}  // namespace fs::scenario

#pragma once
/// @file
/// Attack depth: with the ball ours, the most advanced field roles of the formation stand on the opponents'
/// offside line rather than short of it, so passes can go behind their defence (helios-base plays its offense
/// formation the same way: forwards on the offside line). The learned formation gives where each role is;
/// this only moves those roles forward along x, never back, and never ahead of the line.

#include "fs/agent/formation.h"

namespace fs::agent {

struct AttackLineOptions {
  int forwards = 3;            ///< this many most advanced field roles go up to the line
  double line_gap = 1.0;       ///< stand this far short of the offside line (m)
  double max_ahead_of_ball = 30.0;  ///< never more than this ahead of the ball (m)
};

/// The target of `role` (1..11) when we attack: `targets[role - 1]`, moved forward to the offside line when
/// the role is one of the `forwards` most advanced field roles (role 1, the goalie, never is).
Vector2D attack_line_target(const Targets& targets, int role, double offside_line_x, Vector2D ball,
                            const AttackLineOptions& options = {});

}  // namespace fs::agent

#pragma once
/// @file
/// Dynamic position assignment (paper §5): the formation gives k target positions (one per role), n <= k
/// available agents each get a distinct role so that the summed weight is maximal.

#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "fs/assign/hungarian_solver.h"
#include "fs/common/result.h"
#include "fs/common/vector2d.h"

namespace fs::assign {

/// The default weight of agent -> target.
enum class DistanceWeight {
  /// -|agent - target| (metres). The default: the assignment minimising the summed Euclidean distance never
  /// has two crossing paths (if two crossed, swapping their targets would be shorter by the triangle
  /// inequality), so players do not run through each other to swap places.
  NegativeDistance,
  /// -|agent - target|^2 (m^2): penalises one long run more than several short ones (balances travel).
  NegativeSquaredDistance,
};

/// Options of `PositionAssigner`; every default is the one a player uses.
struct PositionAssignerOptions {
  DistanceWeight weight = DistanceWeight::NegativeDistance;  ///< default weight when no custom function
  /// Weights are rounded to integer multiples of `quantum` (weight units: m, or m^2) before solving; 0 = no
  /// rounding. Two players whose world models differ by less than about quantum/2 then usually solve the
  /// *identical* integer matrix, and exact ties are broken the same way by every player (see class doc).
  double quantum = 0.05;
  /// Added to the weight of an agent keeping its `previous_role` (weight units, >= 0): a stickiness that
  /// stops roles swapping back and forth on noise.
  double keep_bonus = 1.0;

  /// Names the first invalid field, its value and the rule.
  Status validate() const;
};

/// One agent as seen by the player doing the assignment. Agents are given in a fixed order that every
/// player shares (by uniform number); that order is the tie-break order.
struct AgentInput {
  std::optional<Vector2D> pos;       ///< global position (m); nullopt = unknown
  bool excluded = false;             ///< not available for a role (chasing the ball, missing, goalie, ...)
  std::optional<int> previous_role;  ///< role index the agent had last cycle, if any
};

/// Result: `agent_of_role[j]` is the agent (index into the input) given role j, or -1 when no agent took
/// it (k > n); `role_of_agent[i]` is agent i's role, -1 for excluded agents.
struct RoleAssignment {
  std::vector<int> agent_of_role;
  std::vector<int> role_of_agent;
  double total_weight = 0.0;  ///< in quantised weight units x quantum (= weight units), bonus included
};

/// Custom weight of agent i at `agent_pos` taking role j at `target` (larger is better, finite).
using WeightFunction =
    std::function<double(int agent, const Vector2D& agent_pos, int role, const Vector2D& target)>;

/// Solves role -> agent every cycle, allocation-free after the first call for the same shape.
///
/// Unknown agent positions: an agent with no position but a `previous_role` is assumed to stand at that
/// role's target (it was going there); with neither it gets the same weight for every role, so it takes
/// whatever role is left after the others are served optimally.
///
/// Deterministic tie-breaking (so that players with slightly different noisy world models agree):
/// (1) weights are quantised to integers (units of `quantum`) so near-exact ties (symmetric formations)
/// become exact ties, solved exactly with integer arithmetic; (2) among equal optima the solver's fixed
/// scan order decides (agents inserted by index, lower role index first on equal reduced cost), and every
/// player uses the same agent order (uniform numbers) and role order; (3) `keep_bonus` rewards last cycle's
/// role, so once the players agree, noise smaller than the bonus cannot make one of them switch. Measured
/// (agreement_table): 10 agents, 11 roles, 0.5 m noise: 90.9 % identical without the bonus, 99.3 % with 1 m.
class PositionAssigner {
 public:
  explicit PositionAssigner(PositionAssignerOptions options = {});

  const PositionAssignerOptions& options() const { return options_; }

  /// Assigns the non-excluded `agents` to distinct `targets` (role j = targets[j]). Errors: invalid options,
  /// more available agents than targets, a non-finite target or weight, a `previous_role` out of range.
  Status assign(std::span<const AgentInput> agents, std::span<const Vector2D> targets, RoleAssignment& out,
                const WeightFunction& weight = {});

 private:
  PositionAssignerOptions options_;
  HungarianSolver solver_;
  WeightMatrix w_;
  Assignment solution_;
  std::vector<int> rows_;  // agent index of each matrix row
};

/// Convenience wrapper with a fresh assigner.
Result<RoleAssignment> assign_positions(std::span<const AgentInput> agents, std::span<const Vector2D> targets,
                                        const PositionAssignerOptions& options = {},
                                        const WeightFunction& weight = {});

}  // namespace fs::assign

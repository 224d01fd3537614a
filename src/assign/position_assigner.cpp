#include "fs/assign/position_assigner.h"

#include <cmath>
#include <string>

namespace fs::assign {

Status PositionAssignerOptions::validate() const {
  if (!(quantum >= 0.0) || !std::isfinite(quantum))
    return Error{"PositionAssignerOptions.quantum = " + std::to_string(quantum) +
                 ": must be finite and >= 0"};
  if (!(keep_bonus >= 0.0) || !std::isfinite(keep_bonus))
    return Error{"PositionAssignerOptions.keep_bonus = " + std::to_string(keep_bonus) +
                 ": must be finite and >= 0"};
  return ok_status();
}

PositionAssigner::PositionAssigner(PositionAssignerOptions options) : options_(options) {}

Status PositionAssigner::assign(std::span<const AgentInput> agents, std::span<const Vector2D> targets,
                                RoleAssignment& out, const WeightFunction& weight) {
  if (auto s = options_.validate(); !s.ok()) return s;
  const int k = static_cast<int>(targets.size());
  for (int j = 0; j < k; ++j)
    if (!std::isfinite(targets[j].x) || !std::isfinite(targets[j].y))
      return Error{"position assignment: target " + std::to_string(j) + " is not finite"};

  rows_.clear();
  for (int i = 0; i < static_cast<int>(agents.size()); ++i) {
    const AgentInput& a = agents[i];
    if (a.previous_role && (*a.previous_role < 0 || *a.previous_role >= k))
      return Error{"position assignment: agent " + std::to_string(i) + " previous_role " +
                   std::to_string(*a.previous_role) + " is not a role in [0, " + std::to_string(k) + ")"};
    if (!a.excluded) rows_.push_back(i);
  }
  const int n = static_cast<int>(rows_.size());
  if (n > k)
    return Error{"position assignment: " + std::to_string(n) + " available agents but only " +
                 std::to_string(k) + " target positions"};

  w_.resize(n, k);
  for (int r = 0; r < n; ++r) {
    const int i = rows_[r];
    const AgentInput& a = agents[i];
    std::optional<Vector2D> pos = a.pos;
    if (!pos && a.previous_role) pos = targets[*a.previous_role];
    for (int j = 0; j < k; ++j) {
      double value = 0.0;  // unknown agent without a previous role: indifferent
      if (pos) {
        if (weight) {
          value = weight(i, *pos, j, targets[j]);
        } else {
          const double d2 = (*pos - targets[j]).length_sq();
          value = options_.weight == DistanceWeight::NegativeDistance ? -std::sqrt(d2) : -d2;
        }
      }
      if (!std::isfinite(value))
        return Error{"position assignment: weight of agent " + std::to_string(i) + " for role " +
                     std::to_string(j) + " is not finite"};
      if (a.previous_role && *a.previous_role == j) value += options_.keep_bonus;
      // Integer-valued weights make sums and potentials exact, so ties are exact ties.
      w_(r, j) = options_.quantum > 0.0 ? std::round(value / options_.quantum) : value;
    }
  }
  if (auto s = solver_.solve(w_, solution_); !s.ok()) return s;

  out.agent_of_role.assign(static_cast<std::size_t>(k), -1);
  out.role_of_agent.assign(agents.size(), -1);
  for (int r = 0; r < n; ++r) {
    const int j = solution_.position_of_agent[r];
    out.agent_of_role[j] = rows_[r];
    out.role_of_agent[rows_[r]] = j;
  }
  out.total_weight =
      options_.quantum > 0.0 ? solution_.total_weight * options_.quantum : solution_.total_weight;
  return ok_status();
}

Result<RoleAssignment> assign_positions(std::span<const AgentInput> agents, std::span<const Vector2D> targets,
                                        const PositionAssignerOptions& options,
                                        const WeightFunction& weight) {
  PositionAssigner assigner(options);
  RoleAssignment out;
  if (auto s = assigner.assign(agents, targets, out, weight); !s.ok()) return s.error();
  return out;
}

}  // namespace fs::assign

#pragma once
/// @file
/// Dynamic position assignment and marking as one player computes them for the whole team, from its own world
/// model and without communication (paper §5, §6 "Mark"). Every teammate runs the same computation on its own
/// (noisy, partial) view; what makes them agree: fs_assign's quantisation and fixed tie order (uniform
/// numbers, role indices), a keep bonus on every teammate's home role (the same for every player, no state),
/// forgotten teammates assumed at their home role rather than excluded, the ball chaser kept in the problem,
/// and a confirmation delay before this player takes a new role. Own frame throughout (our goal at x = -52.5).
///
/// Roles: role 1 stays with the goalie (unum 1). The field roles 2..11 go to the field players 2..11 that are
/// available (not missing; not the chaser with `exclude_chaser`). Weight of agent i for role j =
/// -|pos_i - target_j| + role_cover * |target_j - ball|: when fewer agents than roles are available, the role
/// left empty is the one nearest the ball (the chaser covers it); when all roles are filled the second term is
/// a per-role constant and changes nothing.

#include <array>
#include <optional>
#include <string_view>
#include <vector>

#include "fs/agent/formation.h"
#include "fs/assign/marking_assigner.h"
#include "fs/assign/position_assigner.h"
#include "fs/world/world_model.h"

namespace fs::agent {

/// Which role the keep bonus rewards (see TeamAssignmentOptions::role_memory).
enum class RoleMemory {
  /// Each teammate's home role (its own unum): no state, so every player rewards the same roles whatever it
  /// saw before. A swap happens when it gains more than 2 x keep_bonus in summed distance, and it keeps
  /// itself: once the swapped players have run to their new targets, the swap is the shorter assignment.
  Home,
  /// The role this player's own last solution gave each teammate. Under the server's vision each player's
  /// memory diverges (it solved a different, partial problem last cycle), so the bonus locks disagreements in.
  Previous,
};
const char* to_string(RoleMemory m);
/// Parses "home" | "previous".
Result<RoleMemory> parse_role_memory(std::string_view s);

struct TeamAssignmentOptions {
  bool assignment = true;       ///< false: every player keeps its own unum's role (the old behaviour)
  RoleMemory role_memory = RoleMemory::Home;
  int seen_cycles = 20;         ///< a teammate seen within this many cycles is used at its position
  int missing_cycles = 300;     ///< a teammate unseen for longer is excluded (assumed missing); in between it is
                                ///< assumed at its remembered role's target (fs_assign's unknown-position rule),
                                ///< also after the world model forgot its position
  /// The ball chaser leaves the assignment (its role goes to the others). Off by default: the players' chaser
  /// estimates differ, and an exclusion only some of them make changes everybody's problem.
  bool exclude_chaser = false;
  /// weight per metre of a role's distance from the ball (see file doc), >= 0. Default 0: with 2 the sim match
  /// tests regress (seeds 5, 7 fail); with 0 the chaser's role simply stays empty.
  double role_cover = 0.0;
  double quantum = 0.05;        ///< fs_assign PositionAssigner quantum (m)
  /// This player takes a new role only after its solutions gave it that role this many cycles in a row
  /// (1 = at once): with the stateless home memory a swap near its threshold would otherwise flip on noise.
  int confirm_cycles = 5;
  double keep_bonus = 3.0;      ///< fs_assign PositionAssigner keep bonus (m) for the `role_memory` role
  int opponent_seen_cycles = 10;  ///< opponents seen within this many cycles can be marked
  double mark_half_x = 0.0;     ///< only opponents with x below this (own frame, m) are marked
  /// Baseline for comparisons: each marker takes the opponent nearest to it (fs_assign greedy_nearest_marking)
  /// instead of the max-weight matching; opponents may be marked twice. Allocates per cycle.
  bool greedy_marking = false;
};

/// One cycle's result for the whole team, indexed by unum 1..11 (index 0 unused).
struct TeamPlan {
  std::array<int, 12> role_of{};                    ///< role (1..11) of each unum, 0 = none (chaser/missing)
  std::array<int, 12> unum_of_role{};               ///< unum playing each role, 0 = empty
  std::array<int, 12> mark_of{};                    ///< opponent unum marked by each unum, 0 = none
  std::array<Vector2D, 12> mark_point{};            ///< marking point of mark_of (own frame)
  int chaser = 0;                                   ///< the excluded ball chaser, 0 = none
};

class TeamAssignment {
 public:
  explicit TeamAssignment(TeamAssignmentOptions options = {});
  const TeamAssignmentOptions& options() const { return options_; }

  /// Sets the marking weights (enables marking when `mark` is passed to update()).
  void set_mark_weights(std::optional<assign::MarkWeights> w) { mark_weights_ = w; }
  bool has_mark_weights() const { return mark_weights_.has_value(); }

  /// One cycle: `targets` are the formation's 11 targets (own frame, index 0 = role 1), `chaser` the unum
  /// going for the ball (0 = none), `mark` whether the active context marks. Allocation-free after the first
  /// cycle. Errors (from fs_assign) leave the identity assignment in the plan.
  Status update(const world::WorldModel& wm, const Targets& targets, int chaser, bool mark);

  const TeamPlan& plan() const { return plan_; }
  /// The role `unum` plays this cycle in this player's plan (its own unum when assignment is off or it has none).
  int role_of(int unum) const;
  /// The role this player takes: its plan's role once confirmed (`confirm_cycles`); while it chases the ball
  /// (no role in its plan) the role from before, its unum at first.
  int self_role() const { return self_role_; }

 private:
  Status assign_roles(const world::WorldModel& wm, const Targets& targets);
  Status assign_marks(const world::WorldModel& wm);

  TeamAssignmentOptions options_;
  std::optional<assign::MarkWeights> mark_weights_;
  assign::PositionAssigner positions_;
  assign::MarkingAssigner marking_;
  std::vector<assign::AgentInput> agents_;       // unums 2..11
  std::vector<Vector2D> field_targets_;          // roles 2..11
  assign::RoleAssignment roles_;
  std::vector<std::optional<Vector2D>> ours_;    // markers (unums 2..11, nullopt = not marking)
  std::vector<Vector2D> opponents_;
  std::vector<int> opponent_unum_;
  std::vector<int> previous_marks_;
  assign::MarkingResult marks_;
  std::array<int, 12> last_role_{};
  std::array<int, 12> last_mark_{};
  void confirm_self_role(int unum);

  Vector2D ball_;
  TeamPlan plan_;
  int self_role_ = 0;
  int pending_role_ = 0;
  int pending_count_ = 0;
};

}  // namespace fs::agent

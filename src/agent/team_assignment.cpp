#include "fs/agent/team_assignment.h"

#include <algorithm>
#include <string>

namespace fs::agent {

namespace {
assign::PositionAssignerOptions assigner_options(const TeamAssignmentOptions& o) {
  assign::PositionAssignerOptions p;
  p.quantum = o.quantum;
  p.keep_bonus = o.keep_bonus;
  return p;
}
}  // namespace

const char* to_string(RoleMemory m) { return m == RoleMemory::Home ? "home" : "previous"; }

Result<RoleMemory> parse_role_memory(std::string_view s) {
  if (s == "home") return RoleMemory::Home;
  if (s == "previous") return RoleMemory::Previous;
  return Error{"unknown role memory '" + std::string(s) + "' (expected home or previous)"};
}

TeamAssignment::TeamAssignment(TeamAssignmentOptions options)
    : options_(options), positions_(assigner_options(options)) {
  agents_.resize(10);
  field_targets_.resize(10);
  ours_.resize(10);
  previous_marks_.resize(10);
  opponents_.reserve(11);
  opponent_unum_.reserve(11);
  for (int u = 0; u < 12; ++u) last_role_[u] = u;
}

int TeamAssignment::role_of(int unum) const {
  if (unum < 1 || unum > 11) return unum;
  const int r = plan_.role_of[static_cast<std::size_t>(unum)];
  return r > 0 ? r : unum;
}

Status TeamAssignment::update(const world::WorldModel& wm, const Targets& targets, int chaser, bool mark) {
  ball_ = Formation::ball_or_centre(wm);
  plan_.chaser = chaser;
  for (int u = 0; u < 12; ++u) {
    plan_.role_of[u] = u;
    plan_.unum_of_role[u] = u;
    plan_.mark_of[u] = 0;
  }
  Status st = ok_status();
  if (options_.assignment) st = assign_roles(wm, targets);
  if (st && mark && mark_weights_) st = assign_marks(wm);
  confirm_self_role(std::clamp(wm.unum(), 1, 11));
  return st;
}

void TeamAssignment::confirm_self_role(int unum) {
  const int planned = plan_.role_of[static_cast<std::size_t>(unum)];
  if (planned == 0) {  // chasing the ball: no role this cycle; the one from before is kept for afterwards
    if (self_role_ == 0) self_role_ = unum;
    pending_count_ = 0;
    return;
  }
  if (self_role_ == 0 || options_.confirm_cycles <= 1) {
    self_role_ = planned;
    pending_count_ = 0;
    return;
  }
  if (planned == self_role_) {
    pending_count_ = 0;
    return;
  }
  pending_count_ = planned == pending_role_ ? pending_count_ + 1 : 1;
  pending_role_ = planned;
  if (pending_count_ >= options_.confirm_cycles) {
    self_role_ = planned;
    pending_count_ = 0;
  }
}

Status TeamAssignment::assign_roles(const world::WorldModel& wm, const Targets& targets) {
  for (int k = 0; k < 10; ++k) {
    const int u = k + 2;
    auto& a = agents_[static_cast<std::size_t>(k)];
    const auto& m = wm.teammates()[static_cast<std::size_t>(u)];
    a = {};
    if (u == wm.unum()) {
      a.pos = wm.self().pos;
    } else if (m.known(options_.seen_cycles)) {
      a.pos = m.pos;
    } else if (m.pos_count > options_.missing_cycles) {
      a.excluded = true;
    }  // else: position unknown (the world model may have forgotten it), assumed at its remembered role's target
    if (u == plan_.chaser && options_.exclude_chaser) a.excluded = true;
    const int last = options_.role_memory == RoleMemory::Home ? u : last_role_[static_cast<std::size_t>(u)];
    if (last >= 2) a.previous_role = last - 2;
    field_targets_[static_cast<std::size_t>(k)] = targets[static_cast<std::size_t>(k + 1)];
  }
  // Captures only `this`: fits std::function's small buffer, so no allocation per cycle.
  const Status st = positions_.assign(agents_, field_targets_, roles_, [this](int, const Vector2D& p, int, const Vector2D& t) {
    return -p.dist(t) + options_.role_cover * t.dist(ball_);
  });
  if (!st) return st;
  for (int u = 2; u <= 11; ++u) plan_.role_of[static_cast<std::size_t>(u)] = 0, plan_.unum_of_role[static_cast<std::size_t>(u)] = 0;
  for (int k = 0; k < 10; ++k) {
    const int r = roles_.role_of_agent[static_cast<std::size_t>(k)];
    if (r < 0) continue;
    plan_.role_of[static_cast<std::size_t>(k + 2)] = r + 2;
    plan_.unum_of_role[static_cast<std::size_t>(r + 2)] = k + 2;
  }
  // Keep bonus memory: the chaser keeps its old role in memory so it returns to it (or near it) afterwards.
  for (int u = 2; u <= 11; ++u)
    if (plan_.role_of[static_cast<std::size_t>(u)] > 0) last_role_[static_cast<std::size_t>(u)] = plan_.role_of[static_cast<std::size_t>(u)];
  return ok_status();
}

Status TeamAssignment::assign_marks(const world::WorldModel& wm) {
  opponents_.clear();
  opponent_unum_.clear();
  for (int u = 1; u <= 11; ++u) {
    const auto& o = wm.opponents()[static_cast<std::size_t>(u)];
    if (!o.known(options_.opponent_seen_cycles) || o.goalie || o.pos->x >= options_.mark_half_x) continue;
    opponents_.push_back(*o.pos);
    opponent_unum_.push_back(u);
  }
  for (int k = 0; k < 10; ++k) {
    const int u = k + 2;
    const auto& m = wm.teammates()[static_cast<std::size_t>(u)];
    auto& p = ours_[static_cast<std::size_t>(k)];
    p.reset();
    if (u != plan_.chaser) {
      if (u == wm.unum()) p = wm.self().pos;
      else if (m.known(options_.seen_cycles)) p = m.pos;
    }
    // Last cycle's mark (by opponent unum) as the index into this cycle's opponent list.
    int prev = -1;
    const int last = last_mark_[static_cast<std::size_t>(u)];
    for (std::size_t j = 0; j < opponent_unum_.size(); ++j)
      if (opponent_unum_[j] == last) prev = static_cast<int>(j);
    previous_marks_[static_cast<std::size_t>(k)] = prev;
  }
  last_mark_.fill(0);
  if (opponents_.empty()) return ok_status();
  if (options_.greedy_marking) {
    auto greedy = assign::greedy_nearest_marking(ours_, opponents_, marking_.geometry());
    if (!greedy) return greedy.error();
    marks_ = std::move(*greedy);
  } else {
    const Status st = marking_.assign(ours_, opponents_, ball_, *mark_weights_, marks_, previous_marks_);
    if (!st) return st;
  }
  for (int k = 0; k < 10; ++k) {
    const int j = marks_.opponent_of_player[static_cast<std::size_t>(k)];
    if (j < 0) continue;
    const auto u = static_cast<std::size_t>(k + 2);
    plan_.mark_of[u] = opponent_unum_[static_cast<std::size_t>(j)];
    plan_.mark_point[u] = marks_.marking_points[static_cast<std::size_t>(j)];
    last_mark_[u] = plan_.mark_of[u];
  }
  return ok_status();
}

}  // namespace fs::agent

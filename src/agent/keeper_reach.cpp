#include "fs/agent/keeper_reach.h"

#include <algorithm>
#include <cmath>

namespace fs::agent {

namespace {
constexpr double kOurGoalLineX = -52.5;  // own frame
constexpr int kMaxShotSteps = 20;        // a shot of 2.3+ m/cycle is 30+ m on
}  // namespace

double dash_dir_rate(const rcss::ServerParam& sp, double dir) {
  const double a = std::abs(normalize_deg(dir));
  if (a <= 90.0) return 1.0 - (1.0 - sp.side_dash_rate) * a / 90.0;
  return sp.side_dash_rate + (sp.back_dash_rate - sp.side_dash_rate) * (a - 90.0) / 90.0;
}

double best_dash_efficiency(const rcss::ServerParam& sp, double rel, double* dir_out) {
  double best_dir = 0.0, best = -1.0;
  for (double d = -180.0; d <= 180.0; d += 5.0) {
    const double eff = dash_dir_rate(sp, d) * std::cos((rel - d) * kDegToRad);
    if (eff > best) {
      best = eff;
      best_dir = d;
    }
  }
  if (dir_out) *dir_out = best_dir;
  return best;
}

double dash_cover(int n, double accel, double v0, const world::PlayerTypeParams& type) {
  double v = v0, covered = 0.0;
  for (int i = 0; i < n; ++i) {
    v = std::min(v + accel, type.player_speed_max);
    covered += v;
    v *= type.player_decay;
  }
  return covered;
}

int keeper_reach_cycles(const KeeperBody& k, Vector2D p, double reach, const rcss::ServerParam& sp,
                        const world::PlayerTypeParams& type, int max_cycles) {
  const Vector2D to = p - k.pos;
  const double dist = to.length() - reach;
  if (dist <= 0.0) return 0;
  const double rel = normalize_deg(to.dir_deg() - k.body);
  const double eff = std::max(0.0, best_dash_efficiency(sp, rel));
  const double accel = sp.max_dash_power * type.dash_power_rate * std::max(k.effort, 0.1);
  // Both ways at once, one dash a cycle: dashing now in the best direction, or turning now and dashing forward.
  double v_omni = std::max(0.0, k.vel.dot(to) / std::max(to.length(), 1e-6)), omni = 0.0;
  double v_fwd = 0.0, fwd = 0.0;
  for (int n = 1; n <= max_cycles; ++n) {
    if (eff > 0.05) {
      v_omni = std::min(v_omni + accel * eff, type.player_speed_max);
      omni += v_omni;
      v_omni *= type.player_decay;
      if (omni >= dist) return n;
    }
    if (n >= 2) {
      v_fwd = std::min(v_fwd + accel, type.player_speed_max);
      fwd += v_fwd;
      v_fwd *= type.player_decay;
      if (fwd >= dist) return n;
    }
  }
  return 1000;
}

ShotReach shot_reach(const KeeperBody& k, Vector2D from, Vector2D aim, double speed, int reaction, double reach,
                     const rcss::ServerParam& sp, const world::PlayerTypeParams& type) {
  ShotReach best;
  Vector2D b = from, v = (aim - from).with_length(speed);
  for (int step = 1; step <= kMaxShotSteps; ++step) {
    b += v;
    v *= sp.ball_decay;
    if (b.x < kOurGoalLineX) break;
    // Lateness beyond kMaxShotSteps cycles is all the same to the callers.
    const int cycles = keeper_reach_cycles(k, b, reach, sp, type, step - reaction + kMaxShotSteps);
    const int margin = std::max(step - reaction - cycles, -kMaxShotSteps);
    if (margin > best.margin) best = {margin, b};
    if (v.length() < 0.3) break;
  }
  return best;
}

WorstShot worst_shot(const KeeperBody& k, Vector2D from, double speed, int reaction, double reach,
                     const rcss::ServerParam& sp, const world::PlayerTypeParams& type, int targets,
                     double post_margin) {
  WorstShot worst;
  worst.reach.margin = 1000;
  const double half = sp.goal_width * 0.5 - post_margin;
  for (int i = 0; i < targets; ++i) {
    const double y = targets > 1 ? -half + 2.0 * half * i / (targets - 1) : 0.0;
    const Vector2D aim{kOurGoalLineX, y};
    const ShotReach r = shot_reach(k, from, aim, speed, reaction, reach, sp, type);
    if (r.margin < worst.reach.margin) worst = {aim, r};
  }
  return worst;
}

}  // namespace fs::agent

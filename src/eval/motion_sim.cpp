#include <algorithm>
#include <cmath>
#include <random>

#include "fs/eval/motion_experiments.h"

namespace fs::eval {
namespace {

// Slot of an extra feature named pN_x / pN_y in the positions, or -1.
struct ExtraRef {
  int agent = -1;
  bool y = false;
};
std::vector<ExtraRef> extra_refs(const learn::FormationFunction& f) {
  std::vector<ExtraRef> refs;
  for (const auto& name : f.extra_features()) {
    ExtraRef r;
    int u = 0;
    char c = 0;
    if (std::sscanf(name.c_str(), "p%d_%c", &u, &c) == 2 && u >= 1 && u <= learn::kNumAgents && (c == 'x' || c == 'y')) {
      r.agent = u - 1;
      r.y = c == 'y';
    }
    refs.push_back(r);
  }
  return refs;
}

learn::Targets targets_at(const learn::FormationFunction& f, const std::vector<ExtraRef>& refs, Vector2D ball,
                          const Positions& now, std::vector<double>& extra) {
  for (size_t i = 0; i < refs.size(); ++i)
    extra[i] = refs[i].agent < 0 ? 0.0 : (refs[i].y ? now[refs[i].agent].y : now[refs[i].agent].x);
  return f.targets({ball, extra});
}

Vector2D step_toward(Vector2D from, Vector2D to, double max_step) {
  const Vector2D d = to - from;
  const double len = d.length();
  return len <= max_step ? to : from + d * (max_step / len);
}

}  // namespace

Positions settle(const learn::FormationFunction& f, Vector2D ball, Positions guess, int iterations) {
  const auto refs = extra_refs(f);
  std::vector<double> extra(refs.size());
  for (int i = 0; i < iterations; ++i) guess = targets_at(f, refs, ball, guess, extra);
  return guess;
}

MotionTrace simulate(const learn::FormationFunction& f, Vector2D ball0, Vector2D vel0, const Positions& start,
                     const MotionOptions& o) {
  const auto refs = extra_refs(f);
  std::vector<double> extra(refs.size());
  std::mt19937_64 rng(o.noise_seed);
  std::normal_distribution<double> noise(0.0, o.ball_noise_m > 0 ? o.ball_noise_m : 1.0);
  MotionTrace tr;
  Vector2D ball = ball0, vel = vel0;
  Positions pos = start;
  tr.ball.push_back(ball);
  tr.agents.push_back(pos);
  tr.chaser.push_back(0);
  for (int c = 0; c < o.cycles; ++c) {
    Vector2D seen = ball;
    if (o.ball_noise_m > 0) seen += Vector2D{noise(rng), noise(rng)};
    const auto targets = targets_at(f, refs, seen, pos, extra);
    int chaser = -1;
    if (o.chaser) {
      double best = 1e300;
      for (int i = 0; i < learn::kNumAgents; ++i)
        if (const double d = pos[i].dist(ball); d < best) best = d, chaser = i;
    }
    for (int i = 0; i < learn::kNumAgents; ++i)
      pos[i] = step_toward(pos[i], i == chaser ? ball : targets[i], o.max_step_m);
    ball += vel;
    vel *= o.ball_decay;
    // The ball stays on the pitch (a kicked ball in these scenarios is not meant to go out).
    ball.x = std::clamp(ball.x, -52.5, 52.5);
    ball.y = std::clamp(ball.y, -34.0, 34.0);
    tr.ball.push_back(ball);
    tr.agents.push_back(pos);
    tr.chaser.push_back(chaser + 1);
  }
  return tr;
}

double distance_to_segment(Vector2D p, Vector2D a, Vector2D b) {
  const Vector2D ab = b - a;
  const double l2 = ab.length_sq();
  if (l2 <= 0) return p.dist(a);
  const double t = std::clamp((p - a).dot(ab) / l2, 0.0, 1.0);
  return p.dist(a + ab * t);
}

double largest_empty_circle(const std::vector<Vector2D>& points, double step_m) {
  double best = 0;
  for (double x = -52.5; x <= 0.0 + 1e-9; x += step_m)
    for (double y = -34.0; y <= 34.0 + 1e-9; y += step_m) {
      double r = std::min({x + 52.5, -x, y + 34.0, 34.0 - y});
      if (r <= best) continue;
      for (const auto& p : points) r = std::min(r, p.dist({x, y}));
      best = std::max(best, r);
    }
  return best;
}

int direction_reversals(const std::vector<Vector2D>& path, double min_move_m) {
  int n = 0;
  std::optional<Vector2D> last;
  for (size_t i = 1; i < path.size(); ++i) {
    const Vector2D m = path[i] - path[i - 1];
    if (m.length() <= min_move_m) continue;
    if (last && last->dot(m) < 0) ++n;
    last = m;
  }
  return n;
}

void movement_stats(const std::vector<Vector2D>& path, double min_move_m, std::vector<double>& angle_changes_deg,
                    std::vector<double>& distances_m) {
  std::optional<Vector2D> last;
  for (size_t i = 1; i < path.size(); ++i) {
    const Vector2D m = path[i] - path[i - 1];
    distances_m.push_back(m.length());
    if (m.length() <= min_move_m) continue;
    if (last) angle_changes_deg.push_back(std::abs(normalize_deg(m.dir_deg() - last->dir_deg())));
    last = m;
  }
}

}  // namespace fs::eval

#include "fs/assign/marking_scenario.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <thread>

namespace fs::assign {

namespace {

Vector2D step_toward(const Vector2D& from, const Vector2D& to, double max_step) {
  const Vector2D d = to - from;
  const double len = d.length();
  return len <= max_step ? to : from + d * (max_step / len);
}
}  // namespace

Status MarkingScenario::validate() const {
  if (defenders < 0)
    return Error{"MarkingScenario.defenders = " + std::to_string(defenders) + ": must be >= 0"};
  if (opponents < 1)
    return Error{"MarkingScenario.opponents = " + std::to_string(opponents) + ": must be >= 1"};
  if (cycles < 1) return Error{"MarkingScenario.cycles = " + std::to_string(cycles) + ": must be >= 1"};
  if (!(opponent_speed >= 0.0) || !std::isfinite(opponent_speed))
    return Error{"MarkingScenario.opponent_speed = " + std::to_string(opponent_speed) + ": must be finite and >= 0"};
  if (!(opponent_heading_noise_deg >= 0.0) || !std::isfinite(opponent_heading_noise_deg))
    return Error{"MarkingScenario.opponent_heading_noise_deg = " + std::to_string(opponent_heading_noise_deg) +
                 ": must be finite and >= 0"};
  if (!(defender_speed > 0.0) || !std::isfinite(defender_speed))
    return Error{"MarkingScenario.defender_speed = " + std::to_string(defender_speed) + ": must be finite and > 0"};
  if (!(observation_noise >= 0.0) || !std::isfinite(observation_noise))
    return Error{"MarkingScenario.observation_noise = " + std::to_string(observation_noise) +
                 ": must be finite and >= 0"};
  return ok_status();
}

std::vector<MarkingScenario> make_marking_scenarios(int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> defenders(4, 6), delta(-1, 1);
  std::uniform_real_distribution<double> dspeed(0.5, 1.0), ospeed(0.3, 0.8);
  std::vector<MarkingScenario> out;
  for (int i = 0; i < count; ++i) {
    MarkingScenario s;
    s.seed = rng();
    s.defenders = defenders(rng);
    s.opponents = std::max(1, s.defenders + delta(rng));
    s.defender_speed = dspeed(rng);
    s.opponent_speed = ospeed(rng);
    out.push_back(s);
  }
  return out;
}

Result<ScenarioRun> run_marking_scenario(const MarkingScenario& sc, MarkingPolicy policy,
                                         const MarkWeights& weights, const MarkingMetricOptions& mo,
                                         bool keep_frames) {
  if (auto s = sc.validate(); !s.ok()) return s.error();
  if (auto s = weights.validate(); !s.ok()) return s.error();
  if (auto s = mo.validate(); !s.ok()) return s.error();
  const MarkingGeometry& g = mo.geometry;
  // Which way is "toward our goal" (+1 when we defend the right goal).
  const double toward_goal = g.our_goal.x < 0.0 ? -1.0 : 1.0;

  std::mt19937_64 rng(sc.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };

  // Opponents start in midfield and head for spots 8..20 m in front of our goal line.
  std::vector<Vector2D> opp(sc.opponents), opp_goal(sc.opponents), ours(sc.defenders);
  for (int j = 0; j < sc.opponents; ++j) {
    opp[j] = {-toward_goal * uniform(-15.0, 25.0), uniform(-30.0, 30.0)};
    opp_goal[j] = {g.our_goal.x - toward_goal * uniform(8.0, 20.0), g.our_goal.y + uniform(-16.0, 16.0)};
  }
  for (int i = 0; i < sc.defenders; ++i)
    ours[i] = {g.our_goal.x - toward_goal * uniform(3.0, 25.0), uniform(-25.0, 25.0)};
  const int carrier = static_cast<int>(unit(rng) * sc.opponents) % sc.opponents;

  MarkingAssigner assigner(g);
  MarkingResult result;
  std::vector<std::optional<Vector2D>> view_ours(ours.size());
  std::vector<Vector2D> view_opp(opp.size()), target(ours.size());
  // Keep bonus on the marks visible in the defender's own view (remembering its own last solution instead
  // would also lock in disagreements between teammates).
  std::vector<int> previous;
  std::vector<MarkingFrame> frames;
  frames.reserve(static_cast<std::size_t>(sc.cycles));

  for (int t = 0; t < sc.cycles; ++t) {
    const Vector2D ball = opp[carrier];
    frames.push_back({ours, opp, ball});
    // Each defender decides on its own noisy view (no communication): teammates may disagree.
    for (int d = 0; d < sc.defenders; ++d) {
      auto noisy = [&](const Vector2D& p) {
        return Vector2D{p.x + sc.observation_noise * gauss(rng), p.y + sc.observation_noise * gauss(rng)};
      };
      for (int i = 0; i < sc.defenders; ++i) view_ours[i] = i == d ? ours[i] : noisy(ours[i]);
      for (int j = 0; j < sc.opponents; ++j) view_opp[j] = noisy(opp[j]);
      const Vector2D view_ball = view_opp[carrier];
      if (policy == MarkingPolicy::Assignment) {
        current_marks(view_ours, view_opp, g, mo.mark_radius, previous);
        if (auto s = assigner.assign(view_ours, view_opp, view_ball, weights, result, previous); !s.ok())
          return s.error();
      } else {
        auto r = greedy_nearest_marking(view_ours, view_opp, g);
        if (!r.ok()) return r.error();
        result = std::move(*r);
      }
      const int j = result.opponent_of_player[d];
      target[d] = j >= 0 ? result.marking_points[j] : ours[d];  // a free defender holds its place
    }
    for (int d = 0; d < sc.defenders; ++d) ours[d] = step_toward(ours[d], target[d], sc.defender_speed);
    for (int j = 0; j < sc.opponents; ++j) {
      const Vector2D to = opp_goal[j] - opp[j];
      if (to.length() < 1.0) continue;  // arrived: waits for a pass
      const double heading = to.dir_deg() + sc.opponent_heading_noise_deg * gauss(rng);
      opp[j] += Vector2D::polar(std::min(sc.opponent_speed, to.length()), heading);
    }
  }
  ScenarioRun run;
  run.metrics = compute_marking_metrics(frames, mo);
  if (keep_frames) run.frames = std::move(frames);
  return run;
}

Status MarkingObjectiveOptions::validate() const {
  if (auto s = metrics.validate(); !s.ok()) return s;
  if (!(time_weight >= 0.0) || !std::isfinite(time_weight))
    return Error{"MarkingObjectiveOptions.time_weight = " + std::to_string(time_weight) + ": must be finite and >= 0"};
  if (!(unmarked_weight >= 0.0) || !std::isfinite(unmarked_weight))
    return Error{"MarkingObjectiveOptions.unmarked_weight = " + std::to_string(unmarked_weight) +
                 ": must be finite and >= 0"};
  if (!(double_weight >= 0.0) || !std::isfinite(double_weight))
    return Error{"MarkingObjectiveOptions.double_weight = " + std::to_string(double_weight) +
                 ": must be finite and >= 0"};
  if (threads < 1)
    return Error{"MarkingObjectiveOptions.threads = " + std::to_string(threads) + ": must be >= 1"};
  return ok_status();
}

Result<MarkingEvaluation> evaluate(const MarkWeights& weights, std::span<const MarkingScenario> scenarios,
                                   const MarkingObjectiveOptions& options, MarkingPolicy policy) {
  if (auto s = options.validate(); !s.ok()) return s.error();
  const int n = static_cast<int>(scenarios.size());
  if (n == 0) return Error{"marking evaluation: no scenarios"};
  std::vector<Result<ScenarioRun>> runs(static_cast<std::size_t>(n), Error{"not run"});
  auto work = [&](int t, int stride) {
    for (int i = t; i < n; i += stride)
      runs[i] = run_marking_scenario(scenarios[i], policy, weights, options.metrics);
  };
  const int threads = std::min(options.threads, n);
  if (threads <= 1) {
    work(0, 1);
  } else {
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) pool.emplace_back(work, t, threads);
    for (auto& th : pool) th.join();
  }
  MarkingEvaluation e;
  e.scenarios = n;
  for (int i = 0; i < n; ++i) {
    if (!runs[i].ok()) return Error{"scenario " + std::to_string(i) + ": " + runs[i].error().message};
    const MarkingMetrics& m = runs[i]->metrics;
    e.mean_time_to_mark += m.time_to_mark_most_dangerous;
    e.mean_unmarked_dangerous += m.mean_unmarked_dangerous;
    e.mean_double_marked += m.mean_double_marked;
    e.all_marked_fraction += m.all_marked_fraction;
    e.all_marked_at_end += m.all_marked_at_end ? 1.0 : 0.0;
    e.objective += options.time_weight * m.time_to_mark_most_dangerous / m.cycles +
                   options.unmarked_weight * m.mean_unmarked_dangerous +
                   options.double_weight * m.mean_double_marked;
  }
  e.mean_time_to_mark /= n;
  e.mean_unmarked_dangerous /= n;
  e.mean_double_marked /= n;
  e.all_marked_fraction /= n;
  e.all_marked_at_end /= n;
  e.objective /= n;
  return e;
}

}  // namespace fs::assign

#include "fs/scenario/engine_marking.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <thread>

#include "fs/agent/decision.h"
#include "fs/agent/formation.h"
#include "fs/scenario/scripted_attack.h"
#include "fs/scenario/seeing_player.h"
#include "fs/sim/engine.h"

namespace fs::scenario {

namespace {
using sim::Side;
std::string num(double v) { return std::to_string(v); }
}  // namespace

Status EngineMarkingScenario::validate() const {
  auto bad = [](const std::string& field, const std::string& value, const char* rule) {
    return Error{"EngineMarkingScenario." + field + " = " + value + ": " + rule};
  };
  if (defenders < 1 || defenders > 10) return bad("defenders", std::to_string(defenders), "must be in 1..10");
  if (attackers < 1 || attackers > 10) return bad("attackers", std::to_string(attackers), "must be in 1..10");
  if (cycles < 1) return bad("cycles", std::to_string(cycles), "must be >= 1");
  if (!(attacker_dash_power >= 0.0 && attacker_dash_power <= 100.0))
    return bad("attacker_dash_power", num(attacker_dash_power), "must be in 0..100");
  if (!(pass_probability >= 0.0 && pass_probability <= 1.0))
    return bad("pass_probability", num(pass_probability), "must be in 0..1");
  if (!(defender_stamina >= 0.0 && defender_stamina <= rcss::ServerParam{}.stamina_max))
    return bad("defender_stamina", num(defender_stamina), "must be in 0..stamina_max");
  return ok_status();
}

std::vector<EngineMarkingScenario> make_engine_marking_scenarios(int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> defenders(4, 6), delta(-1, 1);
  std::uniform_real_distribution<double> power(60.0, 100.0), pass(0.02, 0.10), stamina(4000.0, 8000.0);
  std::vector<EngineMarkingScenario> out;
  for (int i = 0; i < count; ++i) {
    EngineMarkingScenario s;
    s.seed = rng();
    s.defenders = defenders(rng);
    s.attackers = std::max(1, s.defenders + delta(rng));
    s.attacker_dash_power = power(rng);
    s.pass_probability = pass(rng);
    s.defender_stamina = stamina(rng);
    out.push_back(s);
  }
  return out;
}

Result<EngineScenarioRun> run_engine_marking_scenario(const EngineMarkingScenario& sc, assign::MarkingPolicy policy,
                                                      const assign::MarkWeights& weights,
                                                      const assign::MarkingMetricOptions& mo, bool keep_frames) {
  if (auto s = sc.validate(); !s.ok()) return s.error();
  if (auto s = weights.validate(); !s.ok()) return s.error();
  if (auto s = mo.validate(); !s.ok()) return s.error();

  rcss::ServerParam sp;
  // Scripted passes ignore the offside line; an offside call would end most attacks before they test marking.
  sp.use_offside = false;
  sim::EngineOptions eo;
  eo.seed = sc.seed;
  sim::Engine eng(sp, eo);
  eng.set_team_name(Side::Left, "Defence");
  eng.set_team_name(Side::Right, "Attack");
  if (auto r = eng.add_player(Side::Left, true, 1); !r.ok()) return r.error();
  for (int d = 0; d < sc.defenders; ++d)
    if (auto r = eng.add_player(Side::Left, false, 2 + d); !r.ok()) return r.error();
  std::vector<int> attackers;
  for (int a = 0; a < sc.attackers; ++a) {
    if (auto r = eng.add_player(Side::Right, false, 2 + a); !r.ok()) return r.error();
    attackers.push_back(2 + a);
  }

  // The random attacking shape: attackers in midfield facing our goal, each with a spot 5..20 m in front of it
  // (midfield to 30 m out: the attack reaches our third within a few seconds).
  std::mt19937_64 rng(sc.seed ^ 0x9e3779b97f4a7c15ULL);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
  ScriptedAttackOptions ao;
  ao.dash_power = sc.attacker_dash_power;
  ao.pass_probability = sc.pass_probability;
  for (int a : attackers) {
    (void)eng.place_player(Side::Right, a, {uniform(-30.0, 0.0), uniform(-28.0, 28.0)}, 180.0);
    ao.spots.push_back({uniform(-47.5, -32.5), uniform(-16.0, 16.0)});
  }
  (void)eng.place_player(Side::Left, 1, {-50.0, 0.0}, 0.0);
  for (int d = 0; d < sc.defenders; ++d) {
    (void)eng.place_player(Side::Left, 2 + d, {uniform(-49.5, -27.5), uniform(-25.0, 25.0)}, 0.0);
    const sim::PlayerState* p = eng.find_player(Side::Left, 2 + d);
    (void)eng.set_stamina(Side::Left, 2 + d, sc.defender_stamina, p->effort, p->recovery, p->capacity);
  }
  const int carrier = attackers[static_cast<std::size_t>(unit(rng) * sc.attackers) % attackers.size()];
  eng.place_ball(eng.find_player(Side::Right, carrier)->pos + Vector2D{-0.6, 0.0});
  eng.change_play_mode(rcss::PlayMode::PlayOn);

  // Our players: fs_agent decisions marking for the whole attack (the built-in context mapping names play on
  // "play_on"; making it the mark context measures the weights, not the context transitions).
  SeeingTeam ours(sc.seed + 1);
  for (int u = 1; u <= sc.defenders + 1; ++u) {
    agent::DecisionOptions dopt;
    dopt.mark_context = "play_on";
    dopt.team.greedy_marking = policy == assign::MarkingPolicy::GreedyNearest;
    auto d = std::make_unique<agent::Decision>(std::make_unique<agent::StaticFormation>(), dopt);
    d->set_mark_weights(weights);
    ours.add(std::make_unique<SeeingPlayer>(sp, Side::Left, u, u == 1, "Defence", rcss::PlayMode::PlayOn,
                                            std::move(d)));
  }
  ScriptedAttack attack(Side::Right, attackers, ao, sc.seed + 2);

  std::vector<sim::RefereeMessage> referee;
  eng.take_referee_messages(referee);
  ours.sense(eng, referee);

  EngineScenarioRun run;
  std::vector<assign::MarkingFrame> frames;
  frames.reserve(static_cast<std::size_t>(sc.cycles));
  auto our_kicks = [&] {
    int k = 0;
    for (const auto& p : eng.players())
      if (p.enabled && p.side == Side::Left) k += p.count.kick;
    return k;
  };
  const int kicks_before = our_kicks();
  for (int t = 0; t < sc.cycles && eng.play_mode() == rcss::PlayMode::PlayOn; ++t) {
    assign::MarkingFrame f;
    for (int d = 0; d < sc.defenders; ++d) f.ours.push_back(eng.find_player(Side::Left, 2 + d)->pos);
    // Only attackers in our half are to be marked (TeamAssignmentOptions::mark_half_x).
    for (int a : attackers)
      if (const Vector2D p = eng.find_player(Side::Right, a)->pos; p.x < 0.0) f.opponents.push_back(p);
    f.ball = eng.ball().pos;
    frames.push_back(std::move(f));

    ours.act(eng);
    // Do all our field players compute the same marks (each from its own view)?
    const auto players = ours.players();
    bool any_mark = false, agree = true;
    const auto& first = players[1]->decision().team().plan().mark_of;
    for (std::size_t i = 1; i < players.size(); ++i) {
      const auto& m = players[i]->decision().team().plan().mark_of;
      any_mark = any_mark || std::any_of(m.begin(), m.end(), [](int v) { return v > 0; });
      agree = agree && m == first;
    }
    if (any_mark) {
      ++run.plan_cycles;
      if (agree) ++run.plan_agreed;
    }
    // Winning the ball does not end the attack: the attackers press to win it back until it leaves play.
    if (our_kicks() != kicks_before) run.ball_won = true;
    attack.act(eng);
    eng.step();
    eng.take_referee_messages(referee);
    ours.sense(eng, referee);
  }
  const rcss::PlayMode end = eng.play_mode();
  if (end == rcss::PlayMode::FreeKick_Left || eng.ball_catcher()) run.ball_won = true;  // e.g. our goalie caught it
  run.goal_conceded = eng.score(Side::Right) > 0;
  run.shots = attack.shots();
  run.cycles = static_cast<int>(frames.size());
  run.metrics = assign::compute_marking_metrics(frames, mo);
  if (keep_frames) run.frames = std::move(frames);
  return run;
}

Status EngineObjectiveOptions::validate() const {
  if (auto s = base.validate(); !s.ok()) return s;
  if (!(goal_weight >= 0.0) || !std::isfinite(goal_weight))
    return Error{"EngineObjectiveOptions.goal_weight = " + num(goal_weight) + ": must be finite and >= 0"};
  return ok_status();
}

Result<EngineMarkingEvaluation> evaluate_engine(const assign::MarkWeights& weights,
                                                std::span<const EngineMarkingScenario> scenarios,
                                                const EngineObjectiveOptions& options, assign::MarkingPolicy policy) {
  if (auto s = options.validate(); !s.ok()) return s.error();
  const int n = static_cast<int>(scenarios.size());
  if (n == 0) return Error{"engine marking evaluation: no scenarios"};
  std::vector<Result<EngineScenarioRun>> runs(static_cast<std::size_t>(n), Error{"not run"});
  std::atomic<int> done{0};
  auto work = [&](int t, int stride) {
    for (int i = t; i < n; i += stride) {
      runs[static_cast<std::size_t>(i)] =
          run_engine_marking_scenario(scenarios[static_cast<std::size_t>(i)], policy, weights, options.base.metrics);
      const int k = ++done;
      if (options.progress) options.progress(k, n);
    }
  };
  const int threads = std::min(options.base.threads, n);
  if (threads <= 1) {
    work(0, 1);
  } else {
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) pool.emplace_back(work, t, threads);
    for (auto& th : pool) th.join();
  }
  EngineMarkingEvaluation e;
  e.scenarios = n;
  long plan_cycles = 0, plan_agreed = 0;
  const auto& o = options.base;
  for (int i = 0; i < n; ++i) {
    const auto& r = runs[static_cast<std::size_t>(i)];
    if (!r.ok()) return Error{"engine scenario " + std::to_string(i) + ": " + r.error().message};
    const assign::MarkingMetrics& m = r->metrics;
    e.mean_time_to_mark += m.time_to_mark_most_dangerous;
    e.mean_unmarked_dangerous += m.mean_unmarked_dangerous;
    e.mean_double_marked += m.mean_double_marked;
    e.all_marked_fraction += m.all_marked_fraction;
    e.all_marked_at_end += m.all_marked_at_end ? 1.0 : 0.0;
    e.goals_per_attack += r->goal_conceded ? 1.0 : 0.0;
    e.shots_per_attack += r->shots;
    e.ball_won_fraction += r->ball_won ? 1.0 : 0.0;
    e.mean_cycles += r->cycles;
    plan_cycles += r->plan_cycles;
    plan_agreed += r->plan_agreed;
    e.objective += o.time_weight * m.time_to_mark_most_dangerous / m.cycles +
                   o.unmarked_weight * m.mean_unmarked_dangerous + o.double_weight * m.mean_double_marked +
                   options.goal_weight * (r->goal_conceded ? 1.0 : 0.0);
  }
  for (double* v : {&e.objective, &e.mean_time_to_mark, &e.mean_unmarked_dangerous, &e.mean_double_marked,
                    &e.all_marked_fraction, &e.all_marked_at_end, &e.goals_per_attack, &e.shots_per_attack,
                    &e.ball_won_fraction, &e.mean_cycles})
    *v /= n;
  e.mark_agreement = plan_cycles > 0 ? static_cast<double>(plan_agreed) / static_cast<double>(plan_cycles) : 1.0;
  return e;
}

}  // namespace fs::scenario

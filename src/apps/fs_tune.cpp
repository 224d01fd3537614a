// fs_tune: tunes the marking weights (MarkWeights) by particle swarm optimisation, on random opponent attacks on
// the in-process engine (fs_scenario, default) or on the kinematic marking scenarios (fs_assign), writes them
// atomically and compares PSO weights, hand weights and greedy nearest marking on held-out scenarios.
//   fs_tune --scenarios-kind engine --scenarios 40 --particles 12 --iterations 12 --seed 1
//           (continued) --out formations/mark_weights.json
// With --batch-fds a driver (tools/tune.py) evaluates each generation's particles, each by
// `fs_tune ... --evaluate W1,...,W5`, which prints one particle's training objective.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>

#include "fs/assign/mark_weights.h"
#include "fs/assign/marking_scenario.h"
#include "fs/assign/particle_swarm.h"
#include "fs/assign/pso_pipe.h"
#include "fs/scenario/engine_marking.h"
#include "report_exceptions.h"

namespace {

using namespace fs::assign;
using fs::scenario::EngineMarkingEvaluation;
using fs::scenario::EngineMarkingScenario;

void print_kinematic_row(const char* name, const MarkingEvaluation& e) {
  std::printf("| %-22s | %9.3f | %14.1f%% | %16.1f%% | %13.3f | %14.3f | %15.1f |\n", name, e.objective,
              100.0 * e.all_marked_at_end, 100.0 * e.all_marked_fraction, e.mean_double_marked,
              e.mean_unmarked_dangerous, e.mean_time_to_mark);
}

void print_engine_row(const char* name, const EngineMarkingEvaluation& e) {
  std::printf("| %-14s | %9.3f | %8.1f%% | %8.1f%% | %8.3f | %8.3f | %8.1f | %8.3f | %6.2f | %7.1f%% | %7.1f%% |\n",
              name, e.objective, 100.0 * e.all_marked_at_end, 100.0 * e.all_marked_fraction, e.mean_double_marked,
              e.mean_unmarked_dangerous, e.mean_time_to_mark, e.goals_per_attack, e.shots_per_attack,
              100.0 * e.ball_won_fraction, 100.0 * e.mark_agreement);
}

int run(int argc, char** argv) {
  CLI::App app{"fs_tune: PSO tuning of the marking weights on engine attacks or kinematic marking scenarios"};
  int scenarios = 40, particles = 12, iterations = 12, threads = 0, test_scenarios = 200;
  std::uint64_t seed = 1;
  std::string kind = "engine";
  std::string out = "formations/mark_weights.json";
  app.add_option("--scenarios-kind", kind,
                 "engine: random opponent attacks on the in-process engine with fs_agent defenders; "
                 "kinematic: the point-mass scenarios of fs_assign")
      ->check(CLI::IsMember({"engine", "kinematic"}));
  app.add_option("--scenarios", scenarios, "training scenarios per evaluation")->check(CLI::PositiveNumber);
  app.add_option("--test-scenarios", test_scenarios, "held-out scenarios for the comparison table")
      ->check(CLI::PositiveNumber);
  app.add_option("--particles", particles, "PSO particles")->check(CLI::PositiveNumber);
  app.add_option("--iterations", iterations, "PSO iterations")->check(CLI::NonNegativeNumber);
  app.add_option("--seed", seed, "seed of scenarios and swarm");
  app.add_option("--threads", threads, "parallel objective evaluations (0 = hardware threads)");
  app.add_option("--out", out, "weight file to write (atomically)");
  std::string evaluate_weights, batch_fds;
  app.add_option("--evaluate", evaluate_weights,
                 "print the training objective of the weights W1,...,W5 (agent_to_opponent, opponent_to_goal, "
                 "opponent_to_ball, danger, keep) and exit: one particle, as tools/tune.py runs it");
  app.add_option("--batch-fds", batch_fds,
                 "OUT,IN: hand each generation's particles to a driver on file descriptor OUT and read their "
                 "objectives from IN (tools/tune.py; --threads then only serves the held-out comparison)");
  app.callback([&] {
    if (!evaluate_weights.empty() && !batch_fds.empty())
      throw CLI::ValidationError("--evaluate and --batch-fds exclude each other");
  });
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const bool engine = kind == "engine";
  const std::uint64_t test_seed = seed + 1000003;

  const auto train_k = make_marking_scenarios(engine ? 0 : scenarios, seed);
  const auto train_e = fs::scenario::make_engine_marking_scenarios(engine ? scenarios : 0, seed);
  MarkingObjectiveOptions objective;  // threads = 1 inside: PSO evaluates particles in parallel
  fs::scenario::EngineObjectiveOptions engine_objective;

  const MarkWeights hand{};
  PsoOptions pso;
  pso.particles = particles;
  pso.iterations = iterations;
  pso.seed = seed;
  pso.threads = threads;
  // Bounds: distance terms penalise (<= 0), danger rewards (>= 0); the hand weights seed particle 0.
  pso.lower = {-3.0, -1.0, -1.0, 0.0, 0.0};
  pso.upper = {0.0, 1.0, 1.0, 30.0, 15.0};
  const auto h = hand.to_array();
  pso.initial.assign(h.begin(), h.end());

  auto train_objective = [&](const MarkWeights& w) -> double {
    if (engine) {
      auto e = fs::scenario::evaluate_engine(w, train_e, engine_objective);
      if (!e.ok()) throw std::runtime_error(e.error().message);
      return e->objective;
    }
    auto e = evaluate(w, train_k, objective);
    if (!e.ok()) throw std::runtime_error(e.error().message);
    return e->objective;
  };
  auto f = [&](const std::vector<double>& x) {
    std::array<double, MarkWeights::kSize> a{};
    std::copy(x.begin(), x.end(), a.begin());
    return train_objective(MarkWeights::from_array(a));
  };
  if (!evaluate_weights.empty()) {
    auto w = parse_mark_weight_list(evaluate_weights);
    if (!w.ok()) {
      std::fprintf(stderr, "fs_tune: --evaluate: %s\n", w.error().message.c_str());
      return 2;
    }
    std::printf("%.17g\n", train_objective(*w));
    return 0;
  }
  std::optional<PsoPipe> pipe;
  if (!batch_fds.empty()) {
    const std::string task = "--scenarios-kind " + kind + " --scenarios " + std::to_string(scenarios) + " --seed " +
                             std::to_string(seed) + " --evaluate=";
    auto p = PsoPipe::open(batch_fds, [task](const std::vector<double>& x) {
      std::array<double, MarkWeights::kSize> a{};
      std::copy(x.begin(), x.end(), a.begin());
      return task + to_weight_list(MarkWeights::from_array(a));
    });
    if (!p.ok()) {
      std::fprintf(stderr, "fs_tune: %s\n", p.error().message.c_str());
      return 2;
    }
    pipe.emplace(std::move(*p));
  }
  std::printf("fs_tune: %s scenarios, %d training scenarios, %d particles x %d iterations, %s, seed %llu\n",
              kind.c_str(), scenarios, particles, iterations,
              pipe ? "particles evaluated by the driver" : (std::to_string(threads) + " threads").c_str(),
              static_cast<unsigned long long>(seed));
  std::fflush(stdout);
  const auto show_progress = [](const PsoProgress& p) {
    std::printf("  iteration %3d  evaluations %5d  best objective %.4f  [", p.iteration, p.evaluations,
                p.best_value);
    for (std::size_t d = 0; d < p.best_position->size(); ++d)
      std::printf("%s%.3f", d ? ", " : "", (*p.best_position)[d]);
    std::printf("]\n");
    std::fflush(stdout);
    return true;
  };
  ParticleSwarm swarm(pso);
  auto summary = pipe ? swarm.minimize_batch(std::ref(*pipe), show_progress) : swarm.minimize(f, show_progress);
  if (!summary.ok()) {
    std::fprintf(stderr, "fs_tune: %s\n", summary.error().message.c_str());
    return 1;
  }
  std::array<double, MarkWeights::kSize> best{};
  std::copy(summary->best_position.begin(), summary->best_position.end(), best.begin());
  const MarkWeights tuned = MarkWeights::from_array(best);

  const std::string comment = "fs_tune --scenarios-kind " + kind + " --scenarios " + std::to_string(scenarios) +
                              " --particles " + std::to_string(particles) + " --iterations " +
                              std::to_string(iterations) + " --seed " + std::to_string(seed) +
                              "; training objective " + std::to_string(summary->best_value);
  if (auto s = save_mark_weights(tuned, out, comment); !s.ok()) {
    std::fprintf(stderr, "fs_tune: %s\n", s.error().message.c_str());
    return 1;
  }
  std::printf("wrote %s\n", out.c_str());
  std::printf("training objective: PSO %.4f, hand %.4f\n\n", summary->best_value, train_objective(hand));

  if (engine) {
    const auto test_e = fs::scenario::make_engine_marking_scenarios(test_scenarios, test_seed);
    fs::scenario::EngineObjectiveOptions test_objective;
    test_objective.base.threads = threads;
    std::mutex print;
    test_objective.progress = [&](int done, int total) {
      if (done % std::max(1, total / 4) != 0 && done != total) return;
      std::lock_guard<std::mutex> lock(print);
      std::printf("  held-out: %d / %d scenarios\n", done, total);
      std::fflush(stdout);
    };
    std::printf("Held-out evaluation (PSO, hand, greedy):\n");
    auto e_pso = fs::scenario::evaluate_engine(tuned, test_e, test_objective);
    auto e_hand = fs::scenario::evaluate_engine(hand, test_e, test_objective);
    auto e_greedy = fs::scenario::evaluate_engine(hand, test_e, test_objective, MarkingPolicy::GreedyNearest);
    if (!e_pso.ok() || !e_hand.ok() || !e_greedy.ok()) {
      std::fprintf(stderr, "fs_tune: evaluation failed: %s\n",
                   (!e_pso.ok() ? e_pso : !e_hand.ok() ? e_hand : e_greedy).error().message.c_str());
      return 1;
    }
    std::printf("\nHeld-out comparison (%d engine attacks, seed %llu):\n\n", test_scenarios,
                static_cast<unsigned long long>(test_seed));
    std::printf("| %-14s | %9s | %9s | %9s | %8s | %8s | %8s | %8s | %6s | %8s | %8s |\n", "policy", "objective",
                "all @end", "all cyc.", "double", "unm.dang", "t top", "goals", "shots", "ball won", "agree");
    std::printf("|----------------|-----------|-----------|-----------|----------|----------|----------|----------|--"
                "------|----------|----------|\n");
    print_engine_row("PSO weights", *e_pso);
    print_engine_row("hand weights", *e_hand);
    print_engine_row("greedy nearest", *e_greedy);
    return 0;
  }

  const auto test_k = make_marking_scenarios(test_scenarios, test_seed);
  MarkingObjectiveOptions test_objective;
  test_objective.threads = threads;
  auto e_pso = evaluate(tuned, test_k, test_objective);
  auto e_hand = evaluate(hand, test_k, test_objective);
  auto e_greedy = evaluate(hand, test_k, test_objective, MarkingPolicy::GreedyNearest);
  if (!e_pso.ok() || !e_hand.ok() || !e_greedy.ok()) {
    std::fprintf(stderr, "fs_tune: evaluation failed\n");
    return 1;
  }
  std::printf("Held-out comparison (%d scenarios, seed %llu):\n\n", test_scenarios,
              static_cast<unsigned long long>(test_seed));
  std::printf("| %-22s | %9s | %15s | %17s | %13s | %14s | %15s |\n", "policy", "objective",
              "all marked @end", "all marked cycles", "double/cycle", "unmarked dang.", "t mark top (cy)");
  std::printf("|%s|%s|%s|%s|%s|%s|%s|\n", std::string(24, '-').c_str(), std::string(11, '-').c_str(),
              std::string(17, '-').c_str(), std::string(19, '-').c_str(), std::string(15, '-').c_str(),
              std::string(16, '-').c_str(), std::string(17, '-').c_str());
  print_kinematic_row("PSO weights", *e_pso);
  print_kinematic_row("hand weights", *e_hand);
  print_kinematic_row("greedy nearest", *e_greedy);
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return fs::apps::report_exceptions("fs_tune", run, argc, argv); }

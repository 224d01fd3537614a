// fs_tune: tunes the marking weights (MarkWeights) by particle swarm optimisation on the kinematic marking
// scenarios, writes them atomically and compares PSO weights, hand weights and greedy nearest marking on
// held-out scenarios.
//   fs_tune --scenarios 60 --particles 20 --iterations 30 --seed 1 --out formations/mark_weights.json
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <thread>

#include "fs/assign/mark_weights.h"
#include "fs/assign/marking_scenario.h"
#include "fs/assign/particle_swarm.h"

namespace {

using namespace fs::assign;

void print_row(const char* name, const MarkingEvaluation& e) {
  std::printf("| %-22s | %9.3f | %14.1f%% | %16.1f%% | %13.3f | %14.3f | %15.1f |\n", name, e.objective,
              100.0 * e.all_marked_at_end, 100.0 * e.all_marked_fraction, e.mean_double_marked,
              e.mean_unmarked_dangerous, e.mean_time_to_mark);
}

int run(int argc, char** argv) {
  CLI::App app{"fs_tune: PSO tuning of the marking weights on kinematic marking scenarios"};
  int scenarios = 60, particles = 20, iterations = 30, threads = 0, test_scenarios = 200;
  std::uint64_t seed = 1;
  std::string out = "formations/mark_weights.json";
  app.add_option("--scenarios", scenarios, "training scenarios per evaluation")->check(CLI::PositiveNumber);
  app.add_option("--test-scenarios", test_scenarios, "held-out scenarios for the comparison table")
      ->check(CLI::PositiveNumber);
  app.add_option("--particles", particles, "PSO particles")->check(CLI::PositiveNumber);
  app.add_option("--iterations", iterations, "PSO iterations")->check(CLI::NonNegativeNumber);
  app.add_option("--seed", seed, "seed of scenarios and swarm");
  app.add_option("--threads", threads, "parallel objective evaluations (0 = hardware threads)");
  app.add_option("--out", out, "weight file to write (atomically)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));

  const auto train = make_marking_scenarios(scenarios, seed);
  const auto test = make_marking_scenarios(test_scenarios, seed + 1000003);
  MarkingObjectiveOptions objective;  // threads = 1 inside: PSO evaluates particles in parallel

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

  std::printf("fs_tune: %d training scenarios, %d particles x %d iterations, %d threads, seed %llu\n",
              scenarios, particles, iterations, threads, static_cast<unsigned long long>(seed));
  auto f = [&](const std::vector<double>& x) {
    std::array<double, MarkWeights::kSize> a{};
    std::copy(x.begin(), x.end(), a.begin());
    auto e = evaluate(MarkWeights::from_array(a), train, objective);
    if (!e.ok()) throw std::runtime_error(e.error().message);
    return e->objective;
  };
  ParticleSwarm swarm(pso);
  auto summary = swarm.minimize(f, [](const PsoProgress& p) {
    std::printf("  iteration %3d  evaluations %5d  best objective %.4f  [", p.iteration, p.evaluations,
                p.best_value);
    for (std::size_t d = 0; d < p.best_position->size(); ++d)
      std::printf("%s%.3f", d ? ", " : "", (*p.best_position)[d]);
    std::printf("]\n");
    std::fflush(stdout);
    return true;
  });
  if (!summary.ok()) {
    std::fprintf(stderr, "fs_tune: %s\n", summary.error().message.c_str());
    return 1;
  }
  std::array<double, MarkWeights::kSize> best{};
  std::copy(summary->best_position.begin(), summary->best_position.end(), best.begin());
  const MarkWeights tuned = MarkWeights::from_array(best);

  const std::string comment = "fs_tune --scenarios " + std::to_string(scenarios) + " --particles " +
                              std::to_string(particles) + " --iterations " + std::to_string(iterations) +
                              " --seed " + std::to_string(seed) + "; training objective " +
                              std::to_string(summary->best_value);
  if (auto s = save_mark_weights(tuned, out, comment); !s.ok()) {
    std::fprintf(stderr, "fs_tune: %s\n", s.error().message.c_str());
    return 1;
  }
  std::printf("wrote %s\n", out.c_str());
  auto hand_train = evaluate(hand, train, objective);
  if (hand_train.ok())
    std::printf("training objective: PSO %.4f, hand %.4f\n\n", summary->best_value, hand_train->objective);

  MarkingObjectiveOptions test_objective;
  test_objective.threads = threads;
  auto e_pso = evaluate(tuned, test, test_objective);
  auto e_hand = evaluate(hand, test, test_objective);
  auto e_greedy = evaluate(hand, test, test_objective, MarkingPolicy::GreedyNearest);
  if (!e_pso.ok() || !e_hand.ok() || !e_greedy.ok()) {
    std::fprintf(stderr, "fs_tune: evaluation failed\n");
    return 1;
  }
  std::printf("Held-out comparison (%d scenarios, seed %llu):\n\n", test_scenarios,
              static_cast<unsigned long long>(seed + 1000003));
  std::printf("| %-22s | %9s | %15s | %17s | %13s | %14s | %15s |\n", "policy", "objective",
              "all marked @end", "all marked cycles", "double/cycle", "unmarked dang.", "t mark top (cy)");
  std::printf("|%s|%s|%s|%s|%s|%s|%s|\n", std::string(24, '-').c_str(), std::string(11, '-').c_str(),
              std::string(17, '-').c_str(), std::string(19, '-').c_str(), std::string(15, '-').c_str(),
              std::string(16, '-').c_str(), std::string(17, '-').c_str());
  print_row("PSO weights", *e_pso);
  print_row("hand weights", *e_hand);
  print_row("greedy nearest", *e_greedy);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fs_tune: %s\n", e.what());
    return 1;
  }
}

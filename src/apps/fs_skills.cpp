// fs_skills: the ball skills on engine scenarios (fs_sim physics and noise): interception prediction against
// what happened, the smart kick (1-3 touches) against a one-kick baseline, and build-ups under pressure with
// the planner's margins as options.
//   fs_skills --intercept 1000 --kick 1000 --planner 1000 --seed 1
//   fs_skills --intercept 0 --kick 0 --build-up 300 --own-third-margin 2
//   fs_skills --intercept 0 --kick 0 --goalie-shots 600 --after-pass --shot-aim reach
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <exception>
#include <map>
#include <string>

#include "fs/scenario/build_up.h"
#include "fs/scenario/goalie_shots.h"
#include "fs/scenario/skill_scenarios.h"
#include "report_exceptions.h"

namespace {

int run(int argc, char** argv) {
  CLI::App app{"fs_skills: interception and kick figures on engine scenarios"};
  int intercept = 1000, kick = 1000, planner = 0;
  std::uint64_t seed = 1;
  app.add_option("--intercept", intercept, "interception scenarios (0 = skip)")->check(CLI::NonNegativeNumber);
  app.add_option("--kick", kick, "kick scenarios, each for the smart kick and the baseline (0 = skip)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--planner", planner, "random 11 vs 11 states timed through the action planner (0 = skip)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--seed", seed, "scenario seed");
  int build_up = 0;
  fs::scenario::BuildUpOptions bo;
  auto& po = bo.decision.planner;
  app.add_option("--build-up", build_up, "build-ups from our third under pressure (0 = skip)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--opponents", bo.opponents, "build-up: scripted pressing attackers")->check(CLI::Range(1, 10));
  app.add_option("--own-third-margin", po.own_third_extra_margin,
                 "build-up: extra cycles of margin a pass from our third needs");
  app.add_option("--pass-margin", po.safety_margin, "build-up: cycles of margin every pass needs");
  app.add_option("--clear-dist", po.clear_opp_dist, "build-up: clear when nothing is safe and an opponent is this close (m)");
  app.add_option("--hold-dist", po.hold_opp_dist, "build-up: hold only with no opponent this close (m)");
  app.add_option("--pressed-dist", bo.decision.pressed_dist, "build-up: one-touch kicks with an opponent this close (m)");
  int goalie_shots = 0;
  fs::scenario::GoalieShotOptions go;
  app.add_option("--goalie-shots", goalie_shots, "shots at our goalie (0 = skip)")->check(CLI::NonNegativeNumber);
  app.add_flag("--after-pass", go.after_pass, "goalie: close shots one cycle after a pass (as in matches)");
  app.add_option("--shot-aim", go.aim, "goalie, after a pass: where the shooter aims (open-corner or reach)")
      ->transform(CLI::CheckedTransformer(
          std::map<std::string, fs::scenario::ShotAim>{{"open-corner", fs::scenario::ShotAim::OpenCorner},
                                                        {"reach", fs::scenario::ShotAim::Reach}}));
  CLI11_PARSE(app, argc, argv);
  using clock = std::chrono::steady_clock;
  if (intercept > 0) {
    const auto t0 = clock::now();
    const auto f = fs::scenario::run_intercept_scenarios(intercept, seed);
    std::printf("%s  [%.1f s]\n", f.summary().c_str(), std::chrono::duration<double>(clock::now() - t0).count());
  }
  if (kick > 0) {
    const auto s = fs::scenario::run_kick_scenarios(kick, seed, true);
    std::printf("smart %s\n", s.summary().c_str());
    const auto b = fs::scenario::run_kick_scenarios(kick, seed, false);
    std::printf("one-kick baseline %s\n", b.summary().c_str());
  }
  if (build_up > 0) {
    bo.trials = build_up;
    bo.seed = seed;
    const auto r = fs::scenario::run_build_up(bo);
    if (!r.ok()) {
      std::fprintf(stderr, "fs_skills: %s\n", r.error().message.c_str());
      return 2;
    }
    std::printf("%s\n", r->summary().c_str());
  }
  if (goalie_shots > 0) {
    go.shots = goalie_shots;
    go.seed = seed;
    const auto r = fs::scenario::run_goalie_shots(go);
    if (!r.ok()) {
      std::fprintf(stderr, "fs_skills: %s\n", r.error().message.c_str());
      return 2;
    }
    const char* kind = !go.after_pass ? "settled"
                       : go.aim == fs::scenario::ShotAim::Reach ? "after a pass, aimed by reach"
                                                                : "after a pass, open corner";
    std::printf("goalie shots (%d %s, seed %llu): saved %.1f %% (caught %d, goals %d, back passes %d, %d drawn "
                "again)\n",
                r->shots, kind, static_cast<unsigned long long>(seed), 100.0 * r->saved_share(), r->caught, r->goals,
                r->back_passes, r->discarded);
  }
  if (planner > 0) std::printf("%s\n", fs::scenario::run_planner_scenarios(planner, seed).summary().c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return fs::apps::report_exceptions("fs_skills", run, argc, argv); }

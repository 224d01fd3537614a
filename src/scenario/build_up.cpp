#include "fs/scenario/build_up.h"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <random>
#include <vector>

#include "fs/agent/formation.h"
#include "fs/scenario/scripted_attack.h"
#include "fs/scenario/seeing_player.h"
#include "fs/sim/engine.h"

namespace fs::scenario {

namespace {

using sim::Side;
constexpr double kOwnThirdX = -17.5;
constexpr int kField = 7;  // our field players 2..8

// Sum of the opponents' kicks and of their tackles with the ball within reach (the engine counts every tackle
// command).
double nearest_of(const sim::Engine& eng, Side side, Vector2D at) {
  double best = 1e9;
  for (const auto& p : eng.players())
    if (p.enabled && p.side == side) best = std::min(best, p.pos.dist(at));
  return best;
}

int opponent_touches(const sim::Engine& eng) {
  int n = 0;
  for (const auto& p : eng.players()) {
    if (!p.enabled || p.side != Side::Right) continue;
    n += p.count.kick;
    if (p.pos.dist(eng.ball().pos) < 2.5) n += p.count.tackle;
  }
  return n;
}

}  // namespace

std::string BuildUpResult::summary() const {
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "build-up (%d trials): escaped %.1f %% (mean %.1f cycles), lost in our third %.1f %% (%.1f %% at "
                "our feet; goals after a loss %d), out %.1f %%, undecided %.1f %%",
                trials, 100.0 * share(escaped), mean_cycles_to_escape, 100.0 * share(lost),
                100.0 * share(lost_at_feet), goals_after_loss,
                100.0 * share(out), 100.0 * share(undecided));
  return buf;
}

Result<BuildUpResult> run_build_up(const BuildUpOptions& o) {
  if (o.opponents < 1 || o.opponents > 10)
    return Error{"BuildUpOptions.opponents = " + std::to_string(o.opponents) + ": must be in 1..10"};
  BuildUpResult res;
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
  long escape_cycles = 0;
  for (int trial = 0; trial < o.trials; ++trial) {
    rcss::ServerParam sp;
    sp.use_offside = false;  // the scripted opponents ignore it
    sim::EngineOptions eo;
    eo.seed = o.seed * 6151 + static_cast<std::uint64_t>(trial);
    sim::Engine eng(sp, eo);
    eng.set_team_name(Side::Left, "Build");
    eng.set_team_name(Side::Right, "Press");
    if (auto r = eng.add_player(Side::Left, true, 1); !r.ok()) return r.error();
    for (int u = 2; u <= kField + 1; ++u)
      if (auto r = eng.add_player(Side::Left, false, u); !r.ok()) return r.error();
    std::vector<int> opponents;
    for (int k = 0; k < o.opponents; ++k) {
      if (auto r = eng.add_player(Side::Right, false, 2 + k); !r.ok()) return r.error();
      opponents.push_back(2 + k);
    }

    // A back four at x -38..-30 and three midfielders at -25..-15 across the pitch; one of the four has the ball
    // somewhere in our third.
    const double back_y[4][2] = {{-20, -12}, {-8, -2}, {2, 8}, {12, 20}};
    const double mid_y[3][2] = {{-15, -5}, {-3, 3}, {5, 15}};
    (void)eng.place_player(Side::Left, 1, {-50.0, uniform(-2.0, 2.0)}, 0.0);
    for (int i = 0; i < 4; ++i)
      (void)eng.place_player(Side::Left, 2 + i, {uniform(-38.0, -30.0), uniform(back_y[i][0], back_y[i][1])}, 0.0);
    for (int i = 0; i < 3; ++i)
      (void)eng.place_player(Side::Left, 6 + i, {uniform(-25.0, -15.0), uniform(mid_y[i][0], mid_y[i][1])}, 0.0);
    const int carrier = 2 + static_cast<int>(unit(rng) * 4.0) % 4;
    const Vector2D at{uniform(-42.0, -25.0), eng.find_player(Side::Left, carrier)->pos.y};
    (void)eng.place_player(Side::Left, carrier, at, uniform(-90.0, 90.0));
    const Vector2D ball = at + Vector2D{0.5, 0.0};
    eng.place_ball(ball);

    ScriptedAttackOptions ao;
    for (int u : opponents) {
      Vector2D p = ball + Vector2D::polar(uniform(4.0, 15.0), uniform(-80.0, 80.0));
      p = {std::clamp(p.x, -50.0, 50.0), std::clamp(p.y, -32.0, 32.0)};
      (void)eng.place_player(Side::Right, u, p, 180.0);
      ao.spots.push_back({uniform(-47.0, -35.0), uniform(-15.0, 15.0)});
    }
    eng.change_play_mode(rcss::PlayMode::PlayOn);

    SeeingTeam ours(eo.seed + 1);
    for (int u = 1; u <= kField + 1; ++u) {
      agent::DecisionOptions dopt = o.decision;
      ours.add(std::make_unique<SeeingPlayer>(
          sp, Side::Left, u, u == 1, "Build", rcss::PlayMode::PlayOn,
          std::make_unique<agent::Decision>(std::make_unique<agent::StaticFormation>(), dopt)));
    }
    ScriptedAttack press(Side::Right, opponents, ao, eo.seed + 2);
    std::vector<sim::RefereeMessage> referee;
    eng.take_referee_messages(referee);
    ours.sense(eng, referee);

    ++res.trials;
    int lost_at = -1;
    bool decided = false;
    for (int t = 0; t < o.cycles + o.attack_cycles; ++t) {
      const int touches_before = opponent_touches(eng);
      const Vector2D ball_before = eng.ball().pos;
      const double ours_before = nearest_of(eng, Side::Left, ball_before);
      ours.act(eng);
      press.act(eng);
      eng.step();
      eng.take_referee_messages(referee);
      ours.sense(eng, referee);
      const bool goal = eng.score(Side::Right) > 0;
      if (lost_at >= 0) {
        if (goal) ++res.goals_after_loss;
        if (goal || eng.play_mode() != rcss::PlayMode::PlayOn || t - lost_at >= o.attack_cycles) break;
        continue;
      }
      if (opponent_touches(eng) > touches_before && ball_before.x < kOwnThirdX) {
        ++res.lost;
        if (ours_before < 2.0) ++res.lost_at_feet;
        lost_at = t;
        decided = true;
        if (goal) {
          ++res.goals_after_loss;
          break;
        }
      } else if (eng.ball().pos.x > kOwnThirdX) {
        ++res.escaped;
        escape_cycles += t + 1;
        decided = true;
        break;
      } else if (eng.play_mode() != rcss::PlayMode::PlayOn) {
        ++res.out;
        decided = true;
        break;
      } else if (t + 1 >= o.cycles) {
        break;
      }
    }
    if (!decided) ++res.undecided;
  }
  res.mean_cycles_to_escape = res.escaped > 0 ? static_cast<double>(escape_cycles) / res.escaped : 0.0;
  return res;
}

}  // namespace fs::scenario

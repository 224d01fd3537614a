#include "fs/scenario/goalie_shots.h"

#include <cmath>
#include <initializer_list>
#include <random>
#include <utility>

#include "fs/scenario/seeing_player.h"
#include "fs/sim/engine.h"

namespace fs::scenario {

using sim::Side;

namespace {

// Uniform draws in [lo, hi) from one seeded generator.
class Uniform {
 public:
  explicit Uniform(std::uint64_t seed) : rng_(seed) {}
  double operator()(double lo, double hi) { return lo + (hi - lo) * unit_(rng_); }

 private:
  std::mt19937_64 rng_;
  std::uniform_real_distribution<double> unit_{0.0, 1.0};
};

// Names the teams "Keep" (ours, left) and `theirs`, and adds our goalie 1 and the field players `others`.
Status add_players(sim::Engine& eng, const char* theirs, std::initializer_list<std::pair<Side, int>> others) {
  eng.set_team_name(Side::Left, "Keep");
  eng.set_team_name(Side::Right, theirs);
  if (auto r = eng.add_player(Side::Left, true, 1); !r.ok()) return r.error();
  for (const auto& [side, unum] : others)
    if (auto r = eng.add_player(side, false, unum); !r.ok()) return r.error();
  return ok_status();
}

// Play on, and our goalie "Keep" 1 (the static formation's decision with `goalie`) joins `ours` and senses
// the engine as set up.
void play_on_with_our_goalie(SeeingTeam& ours, const rcss::ServerParam& sp, sim::Engine& eng,
                             const agent::GoalieOptions& goalie, std::vector<sim::RefereeMessage>& referee) {
  eng.change_play_mode(rcss::PlayMode::PlayOn);
  agent::DecisionOptions dopt;
  dopt.goalie = goalie;
  ours.add(std::make_unique<SeeingPlayer>(sp, Side::Left, 1, true, "Keep", rcss::PlayMode::PlayOn,
                                          std::make_unique<agent::Decision>(
                                              std::make_unique<agent::StaticFormation>(), dopt)));
  eng.take_referee_messages(referee);
  ours.sense(eng, referee);
}

}  // namespace

Result<GoalieShotResult> run_goalie_shots(const GoalieShotOptions& o) {
  GoalieShotResult res;
  Uniform uniform(o.seed);
  rcss::ServerParam sp;
  for (int s = 0; s < o.shots; ++s) {
    // Shot origin: 10..30 m from the goal centre, in front of the goal line (angle within +-70 deg).
    const double dist = uniform(10.0, 30.0), ang = uniform(-70.0, 70.0);
    const Vector2D from = Vector2D{-52.5, 0.0} + Vector2D::polar(dist, ang);
    const Vector2D aim{-52.5, uniform(-sp.goal_width * 0.5 + 0.3, sp.goal_width * 0.5 - 0.3)};
    const double speed = uniform(2.0, 3.0);

    sim::EngineOptions eo;
    eo.seed = o.seed * 7919 + static_cast<std::uint64_t>(s);
    sim::Engine eng(sp, eo);
    if (auto st = add_players(eng, "Shoot", {{Side::Right, 9}}); !st.ok()) return st.error();
    (void)eng.place_player(Side::Left, 1, {-50.0 + uniform(-1.0, 1.0), uniform(-3.0, 3.0)}, uniform(-180.0, 180.0));
    const Vector2D shooter = from + (from - aim).with_length(0.7);
    (void)eng.place_player(Side::Right, 9, shooter, (aim - from).dir_deg());
    eng.place_ball(from);
    SeeingTeam ours(eo.seed + 1);
    std::vector<sim::RefereeMessage> referee;
    play_on_with_our_goalie(ours, sp, eng, o.goalie, referee);
    bool shot = false;
    int after = 0;
    for (int t = 0; t < o.settle_cycles + o.max_cycles; ++t) {
      if (!shot && t < o.settle_cycles) {
        eng.place_ball(from);  // the shooter holds it
        (void)eng.place_player(Side::Right, 9, shooter, (aim - from).dir_deg());
      } else if (!shot) {
        // The shooter kicks: the kick is the opponent's touch (the engine's referee records it).
        // The shooter 0.7 m behind the ball kicks (so the referee records an opponent's kick); the ball
        // velocity is then set to the drawn shot exactly.
        const Vector2D want = (aim - from).with_length(speed);
        eng.queue(Side::Right, 9, sim::cmd::Kick{100.0, 0.0});
        shot = true;
        ours.act(eng);
        eng.step();
        eng.place_ball(eng.ball().pos, want);
        eng.take_referee_messages(referee);
        ours.sense(eng, referee);
        continue;
      }
      ours.act(eng);
      eng.step();
      eng.take_referee_messages(referee);
      ours.sense(eng, referee);
      if (shot) ++after;
      const rcss::PlayMode pm = eng.play_mode();
      if (pm != rcss::PlayMode::PlayOn) break;
      if (shot && eng.ball().vel.length() < 0.3 && after > 5) break;
    }
    ++res.shots;
    const rcss::PlayMode pm = eng.play_mode();
    if (eng.score(Side::Right) > 0 || pm == rcss::PlayMode::AfterGoal_Right) ++res.goals;
    if (pm == rcss::PlayMode::FreeKick_Left || eng.ball_catcher()) ++res.caught;
    if (pm == rcss::PlayMode::Back_Pass_Left) ++res.back_passes;
  }
  return res;
}

Result<GoalieShotResult> run_back_passes(const GoalieShotOptions& o) {
  GoalieShotResult res;
  Uniform uniform(o.seed);
  rcss::ServerParam sp;
  for (int s = 0; s < o.shots; ++s) {
    const Vector2D from = Vector2D{-52.5, 0.0} + Vector2D::polar(uniform(12.0, 25.0), uniform(-50.0, 50.0));
    const Vector2D keeper{-50.0 + uniform(-1.0, 1.0), uniform(-3.0, 3.0)};
    const double speed = uniform(1.2, 2.2);

    sim::EngineOptions eo;
    eo.seed = o.seed * 104729 + static_cast<std::uint64_t>(s);
    sim::Engine eng(sp, eo);
    if (auto st = add_players(eng, "Other", {{Side::Left, 4}, {Side::Right, 9}}); !st.ok()) return st.error();
    (void)eng.place_player(Side::Left, 1, keeper, 0.0);
    const Vector2D dir = (keeper - from).with_length(1.0);
    const Vector2D passer = from - dir * 0.7;
    (void)eng.place_player(Side::Left, 4, passer, dir.dir_deg());
    (void)eng.place_player(Side::Right, 9, {0.0, 20.0}, 180.0);  // far away: nobody of theirs touches it
    eng.place_ball(from);
    SeeingTeam ours(eo.seed + 1);
    std::vector<sim::RefereeMessage> referee;
    play_on_with_our_goalie(ours, sp, eng, o.goalie, referee);
    bool back_pass = false;
    for (int t = 0; t < o.settle_cycles + 40; ++t) {
      if (t < o.settle_cycles) {
        eng.place_ball(from);
        (void)eng.place_player(Side::Left, 4, passer, dir.dir_deg());
      } else if (t == o.settle_cycles) {
        eng.queue(Side::Left, 4, sim::cmd::Kick{100.0, 0.0});  // the teammate's deliberate kick
      }
      ours.act(eng);
      eng.step();
      if (t == o.settle_cycles) eng.place_ball(eng.ball().pos, dir * speed);
      eng.take_referee_messages(referee);
      for (const auto& m : referee) back_pass = back_pass || m.text == "back_pass_l";
      ours.sense(eng, referee);
      if (back_pass) break;
      const rcss::PlayMode pm = eng.play_mode();
      if (pm != rcss::PlayMode::PlayOn && pm != rcss::PlayMode::Back_Pass_Left) break;
    }
    ++res.shots;
    if (back_pass) ++res.back_passes;
    if (eng.score(Side::Right) > 0) ++res.goals;
    if (eng.ball_catcher()) ++res.caught;
  }
  return res;
}

}  // namespace fs::scenario

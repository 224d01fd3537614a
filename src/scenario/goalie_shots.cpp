#include "fs/scenario/goalie_shots.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <random>
#include <utility>

#include "fs/agent/keeper_reach.h"
#include "fs/scenario/seeing_player.h"
#include "fs/world/rcss_adapter.h"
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

namespace {

// Steps the engine (our goalie acting) until the shot is over; counts it in `res`.
void judge_shot(sim::Engine& eng, SeeingTeam& ours, std::vector<sim::RefereeMessage>& referee, int max_cycles,
                GoalieShotResult& res) {
  for (int after = 1; after <= max_cycles; ++after) {
    ours.act(eng);
    eng.step();
    eng.take_referee_messages(referee);
    ours.sense(eng, referee);
    if (eng.play_mode() != rcss::PlayMode::PlayOn) break;
    if (eng.ball().vel.length() < 0.3 && after > 5) break;
  }
  ++res.shots;
  const rcss::PlayMode pm = eng.play_mode();
  if (eng.score(Side::Right) > 0 || pm == rcss::PlayMode::AfterGoal_Right) ++res.goals;
  if (pm == rcss::PlayMode::FreeKick_Left || eng.ball_catcher()) ++res.caught;
  if (pm == rcss::PlayMode::Back_Pass_Left) ++res.back_passes;
}

// Player `unum` of theirs, 0.7 m behind `ball` against `vel`, kicks; the ball then has velocity `vel` exactly
// (the kick makes the referee record their touch).
void kick_exactly(sim::Engine& eng, SeeingTeam& ours, std::vector<sim::RefereeMessage>& referee, int unum,
                  Vector2D ball, Vector2D vel) {
  eng.place_ball(ball);
  (void)eng.place_player(Side::Right, unum, ball - vel.with_length(0.7), vel.dir_deg());
  eng.queue(Side::Right, unum, sim::cmd::Kick{100.0, 0.0});
  ours.act(eng);
  eng.step();
  eng.place_ball(eng.ball().pos, vel);
  eng.take_referee_messages(referee);
  ours.sense(eng, referee);
}

// The goal-mouth point (9 candidates) whose straight path from `from` passes farthest from `keeper`.
Vector2D open_corner(Vector2D from, Vector2D keeper, const rcss::ServerParam& sp) {
  Vector2D best{-52.5, 0.0};
  double best_gap = -1.0;
  for (int i = 0; i < 9; ++i) {
    const Vector2D aim{-52.5, -sp.goal_width * 0.5 + 0.4 + i * (sp.goal_width - 0.8) / 8.0};
    const Vector2D d = (aim - from).with_length(1.0);
    const Vector2D r = keeper - from;
    const double along = std::max(0.0, r.dot(d));
    const double gap = (from + d * along).dist(keeper);
    if (gap > best_gap) {
      best_gap = gap;
      best = aim;
    }
  }
  return best;
}

}  // namespace

Result<GoalieShotResult> run_goalie_shots(const GoalieShotOptions& o) {
  GoalieShotResult res;
  Uniform uniform(o.seed);
  rcss::ServerParam sp;
  // The goalie is our only defender, so the receiver of the pass would always be offside (in matches our back
  // line keeps the shooter onside): the referee's call would count as a save.
  sp.use_offside = false;
  for (int s = 0; res.shots < o.shots && s < 2 * o.shots; ++s) {
    sim::EngineOptions eo;
    eo.seed = o.seed * 7919 + static_cast<std::uint64_t>(s);
    sim::Engine eng(sp, eo);
    if (auto st = add_players(eng, "Shoot", {{Side::Right, 9}, {Side::Right, 10}}); !st.ok()) return st.error();
    (void)eng.place_player(Side::Left, 1, {-50.0 + uniform(-1.0, 1.0), uniform(-3.0, 3.0)}, uniform(-180.0, 180.0));
    (void)eng.place_player(Side::Right, 10, {0.0, -30.0}, 0.0);
    SeeingTeam ours(eo.seed + 1);
    std::vector<sim::RefereeMessage> referee;
    if (!o.after_pass) {
      // Shot origin: 10..30 m from the goal centre, in front of the goal line (angle within +-70 deg).
      const double dist = uniform(10.0, 30.0), ang = uniform(-70.0, 70.0);
      const Vector2D from = Vector2D{-52.5, 0.0} + Vector2D::polar(dist, ang);
      const Vector2D aim{-52.5, uniform(-sp.goal_width * 0.5 + 0.3, sp.goal_width * 0.5 - 0.3)};
      const Vector2D vel = (aim - from).with_length(uniform(2.0, 3.0));
      eng.place_ball(from);
      (void)eng.place_player(Side::Right, 9, from - vel.with_length(0.7), vel.dir_deg());
      play_on_with_our_goalie(ours, sp, eng, o.goalie, referee);
      for (int t = 0; t < o.settle_cycles; ++t) {  // the shooter holds the ball while the goalie positions
        eng.place_ball(from);
        (void)eng.place_player(Side::Right, 9, from - vel.with_length(0.7), vel.dir_deg());
        ours.act(eng);
        eng.step();
        eng.take_referee_messages(referee);
        ours.sense(eng, referee);
      }
      kick_exactly(eng, ours, referee, 9, from, vel);
      judge_shot(eng, ours, referee, o.max_cycles, res);
      continue;
    }
    // After a pass: shot point 6..16 m out (within +-60 deg), pass origin 8..18 m from it, on the pitch.
    const Vector2D shot_at = Vector2D{-52.5, 0.0} + Vector2D::polar(uniform(6.0, 16.0), uniform(-60.0, 60.0));
    Vector2D origin = shot_at + Vector2D::polar(uniform(8.0, 18.0), uniform(-180.0, 180.0));
    origin = {std::clamp(origin.x, -51.0, -25.0), std::clamp(origin.y, -32.0, 32.0)};
    const int pass_cycles = static_cast<int>(uniform(5.0, 10.0));
    const double pass_speed = origin.dist(shot_at) * (1.0 - sp.ball_decay) / (1.0 - std::pow(sp.ball_decay, pass_cycles));
    // The receiver waits 1.5 m beside the shot point, off the ball's path.
    const Vector2D side = (shot_at - origin).rotated(90.0).with_length(1.5);
    (void)eng.place_player(Side::Right, 9, shot_at + side, (origin - shot_at).dir_deg());
    eng.place_ball(origin);
    play_on_with_our_goalie(ours, sp, eng, o.goalie, referee);
    const Vector2D pass = (shot_at - origin).with_length(pass_speed);
    for (int t = 0; t < o.settle_cycles; ++t) {
      eng.place_ball(origin);
      (void)eng.place_player(Side::Right, 10, origin - pass.with_length(0.7), pass.dir_deg());
      ours.act(eng);
      eng.step();
      eng.take_referee_messages(referee);
      ours.sense(eng, referee);
    }
    if (eng.play_mode() != rcss::PlayMode::PlayOn) {
      // The goalie came out and caught the ball the passer was holding still: no pass, no shot.
      ++res.discarded;
      continue;
    }
    kick_exactly(eng, ours, referee, 10, origin, pass);
    for (int t = 1; t < pass_cycles && eng.play_mode() == rcss::PlayMode::PlayOn && !eng.ball_catcher(); ++t) {
      ours.act(eng);
      eng.step();
      eng.take_referee_messages(referee);
      ours.sense(eng, referee);
    }
    if (eng.play_mode() != rcss::PlayMode::PlayOn || eng.ball().pos.dist(shot_at) > 1.5) {
      // The goalie took the pass (or the ball left play): a save.
      ++res.shots;
      if (eng.play_mode() == rcss::PlayMode::FreeKick_Left || eng.ball_catcher()) ++res.caught;
      continue;
    }
    const sim::PlayerState* keeper = eng.find_player(Side::Left, 1);
    const double speed = uniform(2.3, 3.0);
    Vector2D aim = open_corner(shot_at, keeper->pos, sp);
    if (o.aim == ShotAim::Reach) {
      const agent::KeeperBody k{keeper->pos, keeper->vel, keeper->body, keeper->effort};
      aim = agent::worst_shot(k, shot_at, speed, 1, sp.catchable_area_l, sp,
                               world::to_params(eng.player_types().at(keeper->type))).aim;
    }
    kick_exactly(eng, ours, referee, 9, shot_at, (aim - shot_at).with_length(speed));
    judge_shot(eng, ours, referee, o.max_cycles, res);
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

#include "fs/scenario/seeing_match.h"

#include <algorithm>
#include <filesystem>
#include <memory>
#include <vector>

#include "fs/agent/context_source.h"
#include "fs/agent/decision.h"
#include "fs/agent/formation.h"
#include "fs/scenario/scripted_attack.h"
#include "fs/scenario/seeing_player.h"
#include <random>
#include "fs/sim/engine.h"

namespace fs::scenario {

namespace {
using sim::Side;

AgreementCounts& at(std::map<std::string, AgreementCounts>& m, const std::string& k) { return m[k]; }

Result<std::unique_ptr<agent::Decision>> make_decision(const SeeingTeamConfig& c) {
  auto formation = agent::make_formation(c.formation, c.formations_dir);
  if (!formation) return formation.error();
  agent::ContextSource contexts;
  std::optional<assign::MarkWeights> weights = c.mark_weights;
  // As fs_player: --contexts FILE, else DIR/contexts.json when present.
  std::string contexts_file = c.contexts_file;
  if (contexts_file.empty() && !c.formations_dir.empty() &&
      std::filesystem::exists(std::filesystem::path(c.formations_dir) / "contexts.json"))
    contexts_file = (std::filesystem::path(c.formations_dir) / "contexts.json").string();
  if (!contexts_file.empty()) {
    auto loaded = agent::ContextSource::load(contexts_file);
    if (!loaded) return loaded.error();
    contexts = std::move(*loaded);
  }
  if (!c.formations_dir.empty()) {
    const auto dir = std::filesystem::path(c.formations_dir);
    if (!weights && std::filesystem::exists(dir / "mark_weights.json")) {
      auto w = assign::load_mark_weights((dir / "mark_weights.json").string());
      if (!w) return w.error();
      weights = *w;
    }
  }
  agent::DecisionOptions o;
  o.team = c.team;
  auto d = std::make_unique<agent::Decision>(std::move(*formation), o, std::move(contexts));
  d->set_mark_weights(weights);
  return d;
}

// One team's agreement this cycle (play on, every field player localised).
void count_agreement(const SeeingTeam& team, Side side, const sim::Engine& eng, SeeingMatchResult& r) {
  std::vector<const SeeingPlayer*> field;
  for (const auto& p : team.players())
    if (p->side() == side && p->unum() != 1) field.push_back(p.get());
  std::map<std::string, int> votes;
  for (const SeeingPlayer* p : field) {
    if (!p->world().self().pos) return;
    ++votes[p->decision().trace().context];
  }
  if (field.empty()) return;
  for (const auto& [k, v] : votes) r.context_cycles_l[k] += v;
  const std::string context =
      std::max_element(votes.begin(), votes.end(), [](auto& a, auto& b) { return a.second < b.second; })->first;
  AgreementCounts& c = at(r.agreement_l, context);
  ++c.cycles;
  const auto& first = field.front()->decision().team().plan();
  bool roles_same = true, marks_same = true, any_mark = false;
  std::array<int, 12> role_taken{}, mark_taken{};
  bool roles_distinct = true, marks_distinct = true;
  for (const SeeingPlayer* p : field) {
    const auto& plan = p->decision().team().plan();
    roles_same = roles_same && plan.role_of == first.role_of;
    marks_same = marks_same && plan.mark_of == first.mark_of;
    // the role the player takes: none while at the ball (intercept, kick) or excluded from its own plan
    const agent::Intent intent = p->decision().intent();
    const bool at_ball = intent == agent::Intent::Intercept || intent == agent::Intent::Kick;
    const int role =
        plan.role_of[static_cast<std::size_t>(p->unum())] > 0 && !at_ball ? p->decision().team().self_role() : 0;
    if (role >= 1 && role <= 11 && role_taken[static_cast<std::size_t>(role)]++) roles_distinct = false;
    const int mark = plan.mark_of[static_cast<std::size_t>(p->unum())];
    if (std::any_of(plan.mark_of.begin(), plan.mark_of.end(), [](int m) { return m > 0; })) any_mark = true;
    if (mark > 0) {
      ++r.mark_rows_l;
      if (mark_taken[static_cast<std::size_t>(mark)]++) marks_distinct = false;
    }
  }
  (void)eng;
  c.roles_identical += roles_same;
  c.roles_distinct += roles_distinct;
  if (any_mark) {
    ++c.mark_cycles;
    c.marks_identical += marks_same;
    c.marks_distinct += marks_distinct;
  }
}
}  // namespace

AgreementCounts& AgreementCounts::operator+=(const AgreementCounts& o) {
  cycles += o.cycles;
  roles_identical += o.roles_identical;
  roles_distinct += o.roles_distinct;
  mark_cycles += o.mark_cycles;
  marks_identical += o.marks_identical;
  marks_distinct += o.marks_distinct;
  return *this;
}

Result<SeeingMatchResult> play_seeing_match(const SeeingMatchOptions& o) {
  rcss::ServerParam sp;
  sp.half_time = o.half_time_s;
  sp.nr_normal_halfs = 2;
  sim::EngineOptions eo;
  eo.seed = o.seed;
  eo.auto_kick_off_wait = 10;
  sim::Engine eng(sp, eo);
  eng.set_team_name(Side::Left, "Left");
  eng.set_team_name(Side::Right, "Right");
  SeeingTeam team(o.seed + 1);
  for (Side side : {Side::Left, Side::Right}) {
    for (int u = 1; u <= 11; ++u) {
      if (auto r = eng.add_player(side, u == 1, u); !r.ok()) return r.error();
      if (side == Side::Right && o.right_scripted_attack) continue;
      auto d = make_decision(side == Side::Left ? o.left : o.right);
      if (!d) return d.error();
      team.add(std::make_unique<SeeingPlayer>(sp, side, u, u == 1, side == Side::Left ? "Left" : "Right",
                                              rcss::PlayMode::BeforeKickOff, std::move(*d)));
    }
  }
  std::unique_ptr<ScriptedAttack> attack;
  if (o.right_scripted_attack) {
    std::mt19937_64 rng(o.seed);
    std::uniform_real_distribution<double> x(-47.0, -30.0), y(-20.0, 20.0);
    ScriptedAttackOptions ao;
    std::vector<int> unums;
    for (int u = 2; u <= 11; ++u) {
      unums.push_back(u);
      ao.spots.push_back({x(rng), y(rng)});
    }
    attack = std::make_unique<ScriptedAttack>(Side::Right, unums, ao, o.seed + 2);
  }
  SeeingMatchResult r;
  std::vector<sim::RefereeMessage> referee;
  eng.take_referee_messages(referee);
  team.sense(eng, referee);
  const long limit = 2L * o.half_time_s * 10 * 3;
  for (r.cycles = 0; r.cycles < limit && eng.play_mode() != rcss::PlayMode::TimeOver; ++r.cycles) {
    team.act(eng);
    if (attack) attack->act(eng);
    if (eng.play_mode() == rcss::PlayMode::PlayOn) count_agreement(team, Side::Left, eng, r);
    eng.step();
    eng.take_referee_messages(referee);
    team.sense(eng, referee);
  }
  r.time_over = eng.play_mode() == rcss::PlayMode::TimeOver;
  r.goals_l = eng.score(Side::Left);
  r.goals_r = eng.score(Side::Right);
  return r;
}

}  // namespace fs::scenario

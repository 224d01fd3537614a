#include "fs/scenario/seeing_player.h"

#include "fs/world/rcss_adapter.h"

namespace fs::scenario {

void apply_commands(sim::Engine& eng, sim::Side side, int unum, const agent::CycleCommands& c) {
  using Kind = agent::BodyCommand::Kind;
  const auto& b = c.body;
  switch (b.kind) {
    case Kind::Turn: eng.queue(side, unum, sim::cmd::Turn{b.a}); break;
    case Kind::Dash: eng.queue(side, unum, sim::cmd::Dash{b.a, b.b}); break;
    case Kind::Kick: eng.queue(side, unum, sim::cmd::Kick{b.a, b.b}); break;
    case Kind::Move: eng.queue(side, unum, sim::cmd::Move{b.a, b.b}); break;
    case Kind::Catch: eng.queue(side, unum, sim::cmd::Catch{b.a}); break;
    case Kind::Tackle: eng.queue(side, unum, sim::cmd::Tackle{b.a, false}); break;
    case Kind::None: break;
  }
  if (c.turn_neck) eng.queue(side, unum, sim::cmd::TurnNeck{*c.turn_neck});
  if (c.change_view) {
    sim::cmd::ChangeView v;
    v.width = *c.change_view == "narrow" ? sim::ViewWidth::Narrow
              : *c.change_view == "wide" ? sim::ViewWidth::Wide : sim::ViewWidth::Normal;
    eng.queue(side, unum, v);
  }
}

SeeingPlayer::SeeingPlayer(const rcss::ServerParam& sp, sim::Side side, int unum, bool goalie,
                           const std::string& team, rcss::PlayMode mode, std::unique_ptr<agent::Decision> decision)
    : side_(side), unum_(unum), wm_(world::WorldModelOptions{true, 60}), decision_(std::move(decision)) {
  wm_.set_server_param(sp);
  wm_.on_init(world::to_side(side), unum, mode, team, goalie);
}

void SeeingPlayer::perceive(const rcss::SenseBody& body, const rcss::See* see,
                            std::span<const sim::RefereeMessage> referee) {
  wm_.update_body(world::to_percept(body));
  if (see) wm_.update_see(world::to_percept(*see));
  for (const auto& r : referee) wm_.update_referee(r.time, r.text);
}

void SeeingPlayer::act(sim::Engine& engine) {
  const agent::CycleCommands c = decision_->decide(wm_);
  switch (c.body.kind) {
    case agent::BodyCommand::Kind::Turn: wm_.note_turn(c.body.a); break;
    case agent::BodyCommand::Kind::Move: wm_.note_move({c.body.a, c.body.b}); break;
    case agent::BodyCommand::Kind::Kick: wm_.note_kick(c.body.a, c.body.b); break;
    default: break;
  }
  apply_commands(engine, side_, unum_, c);
}

void SeeingTeam::sense(const sim::Engine& engine, std::span<const sim::RefereeMessage> referee) {
  for (auto& p : players_) {
    const sim::PlayerState* s = engine.find_player(p->side(), p->unum());
    if (!s || !s->enabled) continue;
    const bool see = sensors_.see_due(*s);
    if (see) sensors_.see(engine, p->side(), p->unum(), see_);
    p->perceive(sensors_.sense_body(engine, p->side(), p->unum()), see ? &see_ : nullptr, referee);
  }
}

void SeeingTeam::act(sim::Engine& engine) {
  for (auto& p : players_) p->act(engine);
}

}  // namespace fs::scenario

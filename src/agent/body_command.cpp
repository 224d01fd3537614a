#include "fs/agent/body_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "fs/rcss/player_command.h"

namespace fs::agent {

namespace {

// The typed fs_rcss command for a body command (values clamped to the server's ranges first).
std::optional<rcss::PlayerCommand> to_rcss(const BodyCommand& c) {
  using K = BodyCommand::Kind;
  auto fin = [](double v) { return std::isfinite(v) ? v : 0.0; };
  switch (c.kind) {
    case K::None: return std::nullopt;
    case K::Turn: return rcss::TurnCommand{std::clamp(fin(c.a), -180.0, 180.0)};
    case K::Dash: return rcss::DashCommand{std::clamp(fin(c.a), 0.0, 100.0), normalize_deg(fin(c.b))};
    case K::Kick: return rcss::KickCommand{std::clamp(fin(c.a), 0.0, 100.0), normalize_deg(fin(c.b))};
    case K::Move: return rcss::MoveCommand{fin(c.a), fin(c.b)};
    case K::Catch: return rcss::CatchCommand{std::clamp(normalize_deg(fin(c.a)), -90.0, 90.0)};
    case K::Tackle: return rcss::TackleCommand{normalize_deg(fin(c.a)), std::nullopt};
  }
  return std::nullopt;
}

}  // namespace

std::string BodyCommand::to_string() const {
  auto c = to_rcss(*this);
  return c ? rcss::to_string(*c) : std::string{};
}

std::string_view BodyCommand::name() const {
  auto c = to_rcss(*this);
  return c ? rcss::command_name(*c) : std::string_view{};
}

std::string CycleCommands::to_string() const {
  std::vector<rcss::PlayerCommand> cmds;
  if (auto b = to_rcss(body)) cmds.push_back(*b);
  if (turn_neck) cmds.push_back(rcss::TurnNeckCommand{std::clamp(*turn_neck, -180.0, 180.0)});
  if (change_view) {
    if (auto w = rcss::view_width_from_string(*change_view)) cmds.push_back(rcss::ChangeViewCommand{*w, std::nullopt});
  }
  if (say) cmds.push_back(rcss::SayCommand{*say, true});
  if (done) cmds.push_back(rcss::DoneCommand{});
  return rcss::to_string(cmds);
}

}  // namespace fs::agent

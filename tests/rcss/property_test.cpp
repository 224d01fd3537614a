// Property tests (rapidcheck): random commands and messages survive format -> parse unchanged.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <cstdlib>

#include "fs/rcss/player_command.h"
#include "fs/rcss/server_message.h"
#include "fs/rcss/wire_format.h"

namespace fs::rcss {
namespace {

// A fixed seed unless the caller sets RC_PARAMS (reproducible runs, as for every test of the project).
const bool kSeeded = [] { return setenv("RC_PARAMS", "seed=20261214 max_success=300", 0) == 0; }();

// A number as the wire carries it: <= 6 significant digits.
rc::Gen<double> wire_number(int lo, int hi, int decimals) {
  return rc::gen::map(rc::gen::inRange(lo, hi + 1), [decimals](int v) {
    double x = v;
    for (int i = 0; i < decimals; ++i) x /= 10.0;
    return *sexp::parse_double(format_number(x));
  });
}

template <class T>
rc::Gen<std::optional<T>> opt(rc::Gen<T> g) {
  return rc::gen::map(rc::gen::tuple(rc::gen::arbitrary<bool>(), std::move(g)),
                      [](std::tuple<bool, T> t) { return std::get<0>(t) ? std::optional<T>(std::get<1>(t)) : std::nullopt; });
}

rc::Gen<std::string> word(const std::string& alphabet, int min_len, int max_len) {
  return rc::gen::mapcat(rc::gen::inRange(min_len, max_len + 1), [alphabet](int n) {
    return rc::gen::container<std::string>(static_cast<std::size_t>(n), rc::gen::elementOf(alphabet));
  });
}

const std::string kTeamChars = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_+";
const std::string kSayChars = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789 ().+*/?<>_-";

rc::Gen<std::string> team_name() {
  return rc::gen::suchThat(word(kTeamChars, 1, 15), [](const std::string& s) {
    return s != "our" && s != "opp" && s != "l" && s != "r" && s != "off" && s != "partial" && s != "complete" &&
           !sexp::parse_double(s) && s[0] != '+';
  });
}

rc::Gen<PlayerCommand> player_command() {
  const auto power = wire_number(-1000, 1000, 1);
  const auto angle = wire_number(-1800, 1800, 1);
  return rc::gen::oneOf(
      rc::gen::map(rc::gen::tuple(power, opt(angle)),
                   [](auto t) { return PlayerCommand(DashCommand{std::get<0>(t), std::get<1>(t)}); }),
      rc::gen::map(rc::gen::tuple(power, angle, power, angle),
                   [](auto t) {
                     return PlayerCommand(LegDashCommand{std::get<0>(t), std::get<1>(t), std::get<2>(t), std::get<3>(t)});
                   }),
      rc::gen::map(angle, [](double a) { return PlayerCommand(TurnCommand{a}); }),
      rc::gen::map(angle, [](double a) { return PlayerCommand(TurnNeckCommand{a}); }),
      rc::gen::map(rc::gen::tuple(power, angle),
                   [](auto t) { return PlayerCommand(KickCommand{std::get<0>(t), std::get<1>(t)}); }),
      rc::gen::map(rc::gen::tuple(angle, opt(rc::gen::arbitrary<bool>())),
                   [](auto t) { return PlayerCommand(TackleCommand{std::get<0>(t), std::get<1>(t)}); }),
      rc::gen::map(angle, [](double a) { return PlayerCommand(CatchCommand{a}); }),
      rc::gen::map(rc::gen::tuple(wire_number(-600, 600, 1), wire_number(-400, 400, 1)),
                   [](auto t) { return PlayerCommand(MoveCommand{std::get<0>(t), std::get<1>(t)}); }),
      rc::gen::map(rc::gen::tuple(rc::gen::element(ViewWidth::Narrow, ViewWidth::Normal, ViewWidth::Wide),
                                  opt(rc::gen::element(ViewQuality::Low, ViewQuality::High))),
                   [](auto t) { return PlayerCommand(ChangeViewCommand{std::get<0>(t), std::get<1>(t)}); }),
      rc::gen::map(word(kSayChars, 0, 10), [](std::string s) { return PlayerCommand(SayCommand{s, true}); }),
      rc::gen::map(team_name(), [](std::string s) { return PlayerCommand(SayCommand{s, false}); }),
      rc::gen::map(opt(rc::gen::tuple(wire_number(0, 500, 1), angle)),
                   [](auto t) {
                     PointToCommand c;
                     if (t) c.dist = std::get<0>(*t), c.dir = std::get<1>(*t);
                     else c.off = true;
                     return PlayerCommand(c);
                   }),
      rc::gen::map(rc::gen::tuple(rc::gen::inRange(0, 6), team_name(), rc::gen::inRange(1, 12)),
                   [](auto t) {
                     AttentionToCommand c;
                     const int k = std::get<0>(t);
                     if (k == 5) {
                       c.off = true;
                     } else {
                       c.team = static_cast<AttentionToCommand::Team>(k);
                       if (c.team == AttentionToCommand::Team::Named) c.team_name = std::get<1>(t);
                       c.unum = std::get<2>(t);
                     }
                     return PlayerCommand(c);
                   }),
      rc::gen::map(rc::gen::tuple(wire_number(-400, 400, 1), angle),
                   [](auto t) { return PlayerCommand(ChangeFocusCommand{std::get<0>(t), std::get<1>(t)}); }),
      rc::gen::map(rc::gen::tuple(rc::gen::arbitrary<bool>(), rc::gen::inRange(0, 6), team_name(), rc::gen::inRange(0, 3)),
                   [](auto t) {
                     EarCommand c;
                     c.on = std::get<0>(t);
                     c.team = static_cast<EarCommand::Team>(std::get<1>(t));
                     if (c.team == EarCommand::Team::Named) c.team_name = std::get<2>(t);
                     c.mode = static_cast<EarCommand::Mode>(std::get<3>(t));
                     return PlayerCommand(c);
                   }),
      rc::gen::map(rc::gen::tuple(rc::gen::inRange(1, 20), rc::gen::inRange(1, 20)),
                   [](auto t) { return PlayerCommand(ClangCommand{std::get<0>(t), std::get<1>(t)}); }),
      rc::gen::map(rc::gen::inRange(0, 10), [](int l) { return PlayerCommand(CompressionCommand{l}); }),
      rc::gen::map(rc::gen::tuple(team_name(), opt(wire_number(1, 19, 0)), rc::gen::arbitrary<bool>()),
                   [](auto t) { return PlayerCommand(InitCommand{std::get<0>(t), std::get<1>(t), std::get<2>(t)}); }),
      rc::gen::map(rc::gen::tuple(team_name(), rc::gen::inRange(1, 12)),
                   [](auto t) { return PlayerCommand(ReconnectCommand{std::get<0>(t), std::get<1>(t)}); }),
      rc::gen::element(PlayerCommand(ByeCommand{}), PlayerCommand(ScoreCommand{}), PlayerCommand(SenseBodyCommand{}),
                       PlayerCommand(SynchSeeCommand{}), PlayerCommand(GaussianSeeCommand{}),
                       PlayerCommand(DoneCommand{})));
}

RC_GTEST_PROP(RcssProperties, PlayerCommandRoundTrips, ()) {
  const auto commands = *rc::gen::container<std::vector<PlayerCommand>>(player_command());
  const std::string datagram = to_string(commands);
  const auto parsed = parse_commands(datagram);
  RC_ASSERT(parsed.size() == commands.size());
  for (std::size_t i = 0; i < commands.size(); ++i) {
    RC_ASSERT(parsed[i].command.ok());
    RC_ASSERT(*parsed[i].command == commands[i]);
  }
}

rc::Gen<SeenObject> seen_object() {
  return rc::gen::mapcat(rc::gen::inRange(0, 9), [](int kind) {
    return rc::gen::map(
        rc::gen::tuple(rc::gen::inRange(0, 55), team_name(), rc::gen::inRange(0, 12), rc::gen::arbitrary<bool>(),
                       rc::gen::inRange(0, 7), wire_number(0, 1500, 1), wire_number(-180, 180, 0),
                       wire_number(-100, 100, 2), rc::gen::inRange(0, 3)),
        [kind](auto t) {
          SeenObject o;
          const int lm = std::get<0>(t);
          switch (kind) {
            case 0: o.name.type = ObjectType::Ball; break;
            case 1:
            case 2:
              o.name.type = ObjectType::Player;
              if (std::get<2>(t) > 0) o.name.team = std::get<1>(t);
              if (std::get<2>(t) > 1) o.name.unum = std::get<2>(t);
              o.name.goalie = o.name.unum && std::get<3>(t);
              break;
            case 3:
              o.name.type = kLandmarks[lm].name[0] == 'g' ? ObjectType::Goal : ObjectType::Flag;
              o.name.landmark = lm;
              break;
            case 4: o.name.type = ObjectType::Line; o.name.line = static_cast<LineId>(lm % 4); break;
            default:
              o.name.close = true;
              o.name.type = static_cast<ObjectType>(kind - 5);
              break;
          }
          const bool player = o.name.type == ObjectType::Player;
          const int layout = std::get<4>(t);  // 0 dir, 1 dist dir, 2 +chg, 3 players: +point, 4 +body/head, 5 +point
          o.dir = std::get<6>(t);
          if (layout >= 1) o.dist = std::get<5>(t);
          if (layout == 2 || layout >= 4) o.dist_chg = std::get<7>(t), o.dir_chg = std::get<7>(t) * 2;
          if (player && layout == 3) o.point_dir = std::get<6>(t) / 2;
          if (player && layout >= 4) o.body_dir = std::get<6>(t), o.head_dir = -std::get<6>(t);
          if (player && layout == 5) o.point_dir = 12;
          if (player) o.action = static_cast<ActionFlag>(std::get<8>(t));
          return o;
        });
  });
}

RC_GTEST_PROP(RcssProperties, SeeRoundTrips, ()) {
  See see;
  see.time = *rc::gen::inRange(0, 6000);
  see.objects = *rc::gen::container<std::vector<SeenObject>>(seen_object());
  const std::string text = see.to_string();
  auto parsed = parse_server_message(text);
  RC_ASSERT(parsed.ok());
  RC_ASSERT(std::holds_alternative<See>(*parsed));
  RC_ASSERT(std::get<See>(*parsed) == see);
  RC_ASSERT(to_string(*parsed) == text);
}

RC_GTEST_PROP(RcssProperties, SenseBodyRoundTrips, ()) {
  SenseBody b;
  b.time = *rc::gen::inRange(0, 6000);
  b.stamina = *wire_number(0, 80000, 1);
  b.effort = *wire_number(0, 1000, 3);
  b.stamina_capacity = *opt(wire_number(0, 130600, 0));
  b.speed_amount = *wire_number(0, 300, 2);
  b.speed_dir = *wire_number(-180, 180, 0);
  b.head_angle = *wire_number(-90, 90, 0);
  b.kick = *rc::gen::inRange(0, 10000);
  b.change_focus = *opt(rc::gen::inRange(0, 100));
  if (*rc::gen::arbitrary<bool>()) b.arm = SenseBody::Arm{1, 2, *wire_number(0, 500, 1), *wire_number(-180, 180, 0), 3};
  if (*rc::gen::arbitrary<bool>()) b.focus = SenseBody::Focus{Side::Right, *rc::gen::inRange(1, 12), 4};
  if (*rc::gen::arbitrary<bool>()) b.collision = SenseBody::Collision{*rc::gen::arbitrary<bool>(), true, false};
  if (*rc::gen::arbitrary<bool>()) b.foul = SenseBody::Foul{*rc::gen::inRange(0, 10), Card::Red};
  const auto parsed = SenseBody::parse(b.to_string());
  RC_ASSERT(parsed.ok());
  RC_ASSERT(*parsed == b);
}

}  // namespace
}  // namespace fs::rcss

#include "fs/rcss/player_command.h"

#include <gtest/gtest.h>

#include "fs/rcss/coach_command.h"

namespace fs::rcss {
namespace {

template <class T>
T cmd(std::string_view text) {
  auto c = parse_player_command(text);
  EXPECT_TRUE(c.ok()) << text << ": " << (c.ok() ? "" : c.error().to_string());
  if (!c.ok() || !std::holds_alternative<T>(*c)) {
    ADD_FAILURE() << "unexpected command type for " << text;
    return T{};
  }
  // Every accepted command re-formats to text that parses to the same value.
  auto again = parse_player_command(to_string(*c));
  EXPECT_TRUE(again.ok() && *again == *c) << text << " -> " << to_string(*c);
  return std::get<T>(*c);
}

TEST(PlayerCommands, EveryFormOfTheProtocolFacts) {
  const auto init = cmd<InitCommand>("(init TestTeam (version 19) (goalie))");
  EXPECT_EQ(init.team, "TestTeam");
  EXPECT_EQ(init.version, 19.0);
  EXPECT_TRUE(init.goalie);
  EXPECT_FALSE(cmd<InitCommand>("(init TestTeam)").version.has_value());
  EXPECT_EQ(cmd<InitCommand>("(init T (version 7.0))").version, 7.0);
  const auto rc = cmd<ReconnectCommand>("(reconnect TestTeam 2)");
  EXPECT_EQ(rc.team, "TestTeam");
  EXPECT_EQ(rc.unum, 2);
  cmd<ByeCommand>("(bye)");

  EXPECT_EQ(cmd<DashCommand>("(dash 100)").power, 100);
  EXPECT_FALSE(cmd<DashCommand>("(dash 100)").dir.has_value());
  EXPECT_EQ(cmd<DashCommand>("(dash 100 90)").dir, 90);
  EXPECT_EQ(cmd<DashCommand>("(dash -50.5 -180.)").power, -50.5);
  const auto leg = cmd<LegDashCommand>("(dash (l 100 0) (r 80 -10))");
  EXPECT_EQ(leg.right_power, 80);
  EXPECT_EQ(leg.right_dir, -10);
  EXPECT_EQ(cmd<TurnCommand>("(turn 30)").moment, 30);
  EXPECT_EQ(cmd<TurnCommand>("(turn -1.5e1)").moment, -15);
  EXPECT_EQ(cmd<TurnNeckCommand>("(turn_neck 45)").angle, 45);
  const auto kick = cmd<KickCommand>("(kick 100 0)");
  EXPECT_EQ(kick.power, 100);
  EXPECT_EQ(kick.dir, 0);
  EXPECT_EQ(cmd<TackleCommand>("(tackle 50)").dir, 50);
  EXPECT_FALSE(cmd<TackleCommand>("(tackle 50)").foul.has_value());
  EXPECT_EQ(cmd<TackleCommand>("(tackle -30 on)").foul, true);
  EXPECT_EQ(cmd<TackleCommand>("(tackle -30 off)").foul, false);
  EXPECT_EQ(cmd<TackleCommand>("(tackle 0 true)").foul, true);
  EXPECT_EQ(cmd<CatchCommand>("(catch -45)").dir, -45);
  const auto move = cmd<MoveCommand>("(move -10 3)");
  EXPECT_EQ(move.x, -10);
  EXPECT_EQ(move.y, 3);
  const auto cv = cmd<ChangeViewCommand>("(change_view narrow)");
  EXPECT_EQ(cv.width, ViewWidth::Narrow);
  EXPECT_FALSE(cv.quality.has_value());
  EXPECT_EQ(cmd<ChangeViewCommand>("(change_view wide low)").quality, ViewQuality::Low);
  const auto say1 = cmd<SayCommand>("(say hello)");
  EXPECT_EQ(say1.message, "hello");
  EXPECT_FALSE(say1.quoted);
  const auto say2 = cmd<SayCommand>("(say \"hi there (x)\")");
  EXPECT_EQ(say2.message, "hi there (x)");
  EXPECT_TRUE(say2.quoted);
  const auto pt = cmd<PointToCommand>("(pointto 10 20)");
  EXPECT_FALSE(pt.off);
  EXPECT_EQ(pt.dist, 10);
  EXPECT_EQ(pt.dir, 20);
  EXPECT_TRUE(cmd<PointToCommand>("(pointto off)").off);
  const auto at = cmd<AttentionToCommand>("(attentionto our 1)");
  EXPECT_EQ(at.team, AttentionToCommand::Team::Our);
  EXPECT_EQ(at.unum, 1);
  EXPECT_EQ(cmd<AttentionToCommand>("(attentionto opp 11)").team, AttentionToCommand::Team::Opp);
  EXPECT_EQ(cmd<AttentionToCommand>("(attentionto l 3)").team, AttentionToCommand::Team::Left);
  EXPECT_EQ(cmd<AttentionToCommand>("(attentionto r 3)").team, AttentionToCommand::Team::Right);
  const auto named = cmd<AttentionToCommand>("(attentionto OtherTeam 4)");
  EXPECT_EQ(named.team, AttentionToCommand::Team::Named);
  EXPECT_EQ(named.team_name, "OtherTeam");
  EXPECT_TRUE(cmd<AttentionToCommand>("(attentionto off)").off);
  const auto cf = cmd<ChangeFocusCommand>("(change_focus 5 -10)");
  EXPECT_EQ(cf.dist, 5);
  EXPECT_EQ(cf.dir, -10);
  cmd<ScoreCommand>("(score)");
  cmd<SenseBodyCommand>("(sense_body)");
  cmd<SynchSeeCommand>("(synch_see)");
  cmd<GaussianSeeCommand>("(gaussian_see)");
  cmd<DoneCommand>("(done)");
  const auto ear = cmd<EarCommand>("(ear (off our partial))");
  EXPECT_FALSE(ear.on);
  EXPECT_EQ(ear.team, EarCommand::Team::Our);
  EXPECT_EQ(ear.mode, EarCommand::Mode::Partial);
  EXPECT_EQ(cmd<EarCommand>("(ear (on))").team, EarCommand::Team::All);
  EXPECT_EQ(cmd<EarCommand>("(ear (on complete))").mode, EarCommand::Mode::Complete);
  EXPECT_EQ(cmd<EarCommand>("(ear (on Foo))").team_name, "Foo");
  const auto clang = cmd<ClangCommand>("(clang (ver 7 8))");
  EXPECT_EQ(clang.min, 7);
  EXPECT_EQ(clang.max, 8);
  EXPECT_EQ(cmd<CompressionCommand>("(compression 9)").level, 9);
}

TEST(PlayerCommands, FormatsLikeLibrcscClients) {
  EXPECT_EQ(to_string(PlayerCommand(DashCommand{100, std::nullopt})), "(dash 100)");
  EXPECT_EQ(to_string(PlayerCommand(DashCommand{80.5, 90})), "(dash 80.5 90)");
  EXPECT_EQ(to_string(PlayerCommand(TurnCommand{-32.2745})), "(turn -32.2745)");
  EXPECT_EQ(to_string(PlayerCommand(SayCommand{"abc", true})), "(say \"abc\")");
  EXPECT_EQ(to_string(PlayerCommand(InitCommand{"Team", 19, true})), "(init Team (version 19) (goalie))");
  EXPECT_EQ(to_string(PlayerCommand(ChangeViewCommand{ViewWidth::Wide, ViewQuality::High})),
            "(change_view wide high)");
  EXPECT_EQ(to_string(PlayerCommand(AttentionToCommand{true, {}, {}, 0})), "(attentionto off)");
  EXPECT_EQ(to_string(PlayerCommand(ClangCommand{8, 8})), "(clang (ver 8 8))");
  EXPECT_EQ(to_string(std::vector<PlayerCommand>{TurnCommand{0}, DoneCommand{}}), "(turn 0)(done)");
}

TEST(PlayerCommands, BodyCommandsAreClassified) {
  EXPECT_TRUE(is_body_command(*parse_player_command("(dash 1)")));
  EXPECT_TRUE(is_body_command(*parse_player_command("(move 1 2)")));
  EXPECT_TRUE(is_body_command(*parse_player_command("(catch 1)")));
  EXPECT_FALSE(is_body_command(*parse_player_command("(turn_neck 1)")));
  EXPECT_FALSE(is_body_command(*parse_player_command("(say x)")));
  EXPECT_EQ(command_name(*parse_player_command("(turn_neck 1)")), "turn_neck");
}

TEST(PlayerCommands, MalformedCommandsAreErrors) {
  for (const char* bad : {"(bogus_cmd 1)", "(dash)", "(dash 1 2 3)", "(dash abc)", "(dash 1e)", "(turn)",
                          "(turn 1 2)", "(kick 100)", "(move 1)", "(change_view huge)", "(change_view normal mid)",
                          "(say)", "(say a b)", "(pointto 10)", "(pointto on)", "(attentionto our)",
                          "(attentionto our x)", "(tackle 1 maybe)", "(clang (ver 8))", "(clang 8 8)",
                          "(compression 1.5)", "(ear on)", "(ear (maybe))", "(ear (on our partial x))", "(score 1)",
                          "(done now)", "(init)", "(init T (version x))", "(init T (bogus))", "(reconnect T)",
                          "(dash (l 1 2))", "(dash (l 1 2) (x 1 2))", "(dash nan)", "(turn inf)", "()", "dash 1",
                          "(dash 1", ""}) {
    auto c = parse_player_command(bad);
    EXPECT_FALSE(c.ok()) << bad;
    if (!c.ok()) {
      EXPECT_FALSE(c.error().message.empty()) << bad;
    }
  }
  auto e = parse_player_command("(dash 100 abc)");
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.error().offset, 10);
  EXPECT_NE(e.error().message.find("dash dir"), std::string::npos);
}

TEST(ParseCommands, SplitsADatagramIntoCommands) {
  const std::string d("(turn 0)(done)\0", 15);
  const auto cs = parse_commands(d);
  ASSERT_EQ(cs.size(), 2u);
  ASSERT_TRUE(cs[0].command.ok());
  EXPECT_TRUE(std::holds_alternative<TurnCommand>(*cs[0].command));
  EXPECT_EQ(cs[0].text, "(turn 0)");
  EXPECT_TRUE(std::holds_alternative<DoneCommand>(*cs[1].command));
  const auto three = parse_commands("(turn_neck 30) (turn_neck 30)\n(say hi_from_1)");
  ASSERT_EQ(three.size(), 3u);
  for (const auto& c : three) EXPECT_TRUE(c.command.ok());
}

TEST(ParseCommands, ReportsBadCommandsIndividually) {
  const auto cs = parse_commands("(dash 100)(bogus_cmd 1)(say \"a)b\") junk (turn 10)(kick 1");
  ASSERT_EQ(cs.size(), 6u);
  EXPECT_TRUE(cs[0].command.ok());
  ASSERT_FALSE(cs[1].command.ok());
  EXPECT_EQ(cs[1].command.error().offset, 11);
  EXPECT_NE(cs[1].command.error().message.find("unknown command 'bogus_cmd'"), std::string::npos);
  ASSERT_TRUE(cs[2].command.ok());
  EXPECT_EQ(std::get<SayCommand>(*cs[2].command).message, "a)b");
  ASSERT_FALSE(cs[3].command.ok());
  EXPECT_EQ(cs[3].text, "junk ");
  EXPECT_EQ(cs[3].command.error().message, "garbage outside a command");
  EXPECT_TRUE(cs[4].command.ok());
  ASSERT_FALSE(cs[5].command.ok());
  EXPECT_EQ(cs[5].command.error().message, "unbalanced parentheses");
  EXPECT_EQ(cs[5].command.error().offset, 49);
}

TEST(ParseCommands, NeverCrashesOnHostileInput) {
  EXPECT_TRUE(parse_commands("").empty());
  EXPECT_TRUE(parse_commands(std::string(5, '\0')).empty());
  const auto deep = parse_commands(std::string(100000, '('));
  ASSERT_EQ(deep.size(), 1u);
  EXPECT_FALSE(deep[0].command.ok());
  const auto closed = parse_commands(std::string(100000, '(') + std::string(100000, ')'));
  ASSERT_EQ(closed.size(), 1u);
  EXPECT_FALSE(closed[0].command.ok());
  const auto after_nul = parse_commands(std::string("(done)\0(dash 1)", 15));
  ASSERT_EQ(after_nul.size(), 2u);
  EXPECT_TRUE(after_nul[0].command.ok());
  EXPECT_FALSE(after_nul[1].command.ok());
  const auto stray = parse_commands(")))(done)");
  ASSERT_EQ(stray.size(), 2u);
  EXPECT_FALSE(stray[0].command.ok());
  EXPECT_TRUE(stray[1].command.ok());
}

template <class T>
T coach(std::string_view text) {
  auto c = parse_coach_command(text);
  EXPECT_TRUE(c.ok()) << text << ": " << (c.ok() ? "" : c.error().to_string());
  if (!c.ok() || !std::holds_alternative<T>(*c)) {
    ADD_FAILURE() << "unexpected coach command type for " << text;
    return T{};
  }
  auto again = parse_coach_command(to_string(*c));
  EXPECT_TRUE(again.ok() && *again == *c) << text << " -> " << to_string(*c);
  return std::get<T>(*c);
}

TEST(CoachCommands, Forms) {
  const auto online = coach<CoachInitCommand>("(init TestTeam (version 19))");
  EXPECT_EQ(online.team, "TestTeam");
  EXPECT_EQ(online.version, 19);
  const auto trainer = coach<CoachInitCommand>("(init (version 19))");
  EXPECT_FALSE(trainer.team.has_value());
  EXPECT_TRUE(coach<EyeCommand>("(eye on)").on);
  EXPECT_FALSE(coach<EyeCommand>("(eye off)").on);
  coach<LookCommand>("(look)");
  coach<TeamNamesCommand>("(team_names)");
  coach<DoneCommand>("(done)");
  EXPECT_EQ(coach<CoachSayCommand>("(say \"hello\")").form, CoachSayCommand::Form::Quoted);
  const auto clang = coach<CoachSayCommand>("(say (freeform \"x\"))");
  EXPECT_EQ(clang.form, CoachSayCommand::Form::List);
  EXPECT_EQ(clang.message, "(freeform \"x\")");
  const auto cpt = coach<CoachChangePlayerTypeCommand>("(change_player_type 3 5)");
  EXPECT_EQ(cpt.unum, 3);
  EXPECT_EQ(cpt.type, 5);
  EXPECT_EQ(coach<CoachChangePlayerTypeCommand>("(change_player_type Foo 3 5)").team, "Foo");
  EXPECT_EQ(coach<EarCommand>("(ear (on))").on, true);
  for (const char* bad : {"(eye)", "(eye maybe)", "(look 1)", "(change_player_type 3)", "(say)", "(init (x 1))",
                          "(dash 100)", "(done 1)"})
    EXPECT_FALSE(parse_coach_command(bad).ok()) << bad;
  const auto cs = parse_coach_commands("(eye on)(bogus)(done)");
  ASSERT_EQ(cs.size(), 3u);
  EXPECT_TRUE(cs[0].command.ok());
  EXPECT_FALSE(cs[1].command.ok());
  EXPECT_TRUE(cs[2].command.ok());
}

}  // namespace
}  // namespace fs::rcss

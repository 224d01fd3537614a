#include "fs/context/context_config.h"

#include <gtest/gtest.h>

namespace fs::context {
namespace {

// A valid two-context model with one transition; tests break one piece at a time.
std::string config_text(const std::string& contexts_extra = "", const std::string& transitions = "",
                  const std::string& initial = "\"initial\": \"normal\",") {
  return R"({"format": "fs-contexts", "version": 1, )" + initial + R"(
    "contexts": [
      {"name": "normal", "scheme": "schemes/modular.json", "weights": "weights/normal.fsw"},
      {"name": "attack", "scheme": "schemes/attack.json", "weights": "weights/attack.fsw"})" +
         contexts_extra + R"(],
    "transitions": [
      {"from": "normal", "to": "attack", "when": {"ball_x": {"gt": 0}}})" +
         transitions + "]}";
}

std::string config_error(const std::string& text) {
  auto r = parse_context_config(text, "contexts.json");
  return r.ok() ? "ok" : r.error().message;
}

TEST(ContextConfig, ValidModelAndDefaults) {
  auto r = parse_context_config(config_text(), "contexts.json");
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r->contexts.size(), 2u);
  EXPECT_EQ(r->contexts[1].scheme, "schemes/attack.json");
  ASSERT_EQ(r->transitions.size(), 1u);
  EXPECT_EQ(r->transitions[0].min_cycles, 3);  // the global default
  EXPECT_FALSE(r->transitions[0].immediate);
  EXPECT_EQ(r->transitions[0].label, "transitions[0] (normal -> attack)");
  // attack is reachable, normal is the initial: no warning.
  EXPECT_TRUE(r->warnings.empty());
}

TEST(ContextConfig, UnknownContextsAreNamed) {
  EXPECT_EQ(config_error(config_text("", R"(, {"from": "normal", "to": "attak", "when": true})")),
            "contexts.json: transitions[1] (normal -> attak): field 'to': unknown context 'attak'");
  EXPECT_EQ(
      config_error(config_text("", R"(, {"from": ["attack", "nromal"], "to": "normal", "when": true})")),
      "contexts.json: transitions[1] ([attack,nromal] -> normal): field 'from': unknown context 'nromal'");
  EXPECT_EQ(config_error(config_text("", "", "\"initial\": \"kickoff\",")),
            "contexts.json: field 'initial': unknown context 'kickoff'");
}

TEST(ContextConfig, NoInitialContext) {
  EXPECT_EQ(config_error(config_text("", "", "")), "contexts.json: no initial context (field 'initial' is missing)");
}

TEST(ContextConfig, UnknownPlayModeNamesTheTransitionAndField) {
  EXPECT_EQ(config_error(config_text("", R"(, {"from": "*", "to": "normal",
                               "when": {"all": [{"playmode": ["play_on", "kick_in_mine"]}]}})")),
            "contexts.json: transitions[1] (* -> normal): when.all[0].playmode[1]: unknown play mode "
            "'kick_in_mine' "
            "(an rcssserver name such as play_on or kick_in_l, or one with _ours/_theirs for _l/_r)");
}

TEST(ContextConfig, FieldErrors) {
  EXPECT_EQ(config_error(config_text(R"(, {"name": "mark", "weights": "weights/mark.fsw"})")),
            "contexts.json: contexts[2] (mark): field 'scheme' must be a non-empty string (a file name)");
  EXPECT_EQ(config_error(config_text(R"(, {"name": "attack", "scheme": "a", "weights": "b"})")),
            "contexts.json: contexts[2] (attack): duplicate context name 'attack'");
  EXPECT_EQ(config_error(config_text(R"(, {"name": "mark", "scheme": "a", "weights": "b", "colour": "red"})")),
            "contexts.json: contexts[2] (mark): unknown field 'colour'");
  EXPECT_EQ(config_error(config_text("", R"(, {"from": "attack", "to": "normal", "when": true, "min_cycles": 0})")),
            "contexts.json: transitions[1] (attack -> normal): field 'min_cycles' must be >= 1");
  EXPECT_EQ(config_error(config_text("", R"(, {"from": "attack", "to": "normal", "when": true, "priority": "high"})")),
            "contexts.json: transitions[1] (attack -> normal): field 'priority' must be an integer");
  EXPECT_EQ(config_error(config_text("", R"(, {"from": "attack", "to": "normal"})")),
            "contexts.json: transitions[1] (attack -> normal): field 'when' (the condition) is missing");
  EXPECT_EQ(config_error(config_text("", R"(, {"to": "normal", "when": true})")),
            "contexts.json: transitions[1] (? -> normal): field 'from' is missing (a context name, a list, "
            "or \"*\")");
  EXPECT_EQ(config_error(R"({"format": "fs-contexts", "version": 1, "initial": "a", "contexts": []})"),
            "contexts.json: field 'contexts' must be a non-empty array");
  EXPECT_EQ(config_error(R"({"format": "fs-contexts", "version": 2})"),
            "contexts.json: field 'version' must be 1");
  EXPECT_EQ(config_error(R"({"format": "fs-contexts", "version": 1, "contxts": []})"),
            "contexts.json: unknown field 'contxts'");
  EXPECT_EQ(config_error("{\"format\": ").rfind("contexts.json: not valid JSON", 0), 0u);
  auto missing = load_context_config("/nonexistent/contexts.json");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().message, "/nonexistent/contexts.json: cannot open: No such file or directory");
}

TEST(ContextConfig, UnreachableContextIsAWarning) {
  auto r =
      parse_context_config(config_text(R"(, {"name": "mark", "scheme": "a", "weights": "b"})"), "contexts.json");
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r->warnings.size(), 1u);
  EXPECT_EQ(r->warnings[0], "contexts.json: context 'mark' is unreachable from the initial context 'normal'");
}

TEST(ContextConfig, ImmediateDefaultsForDeadBallContexts) {
  auto r = parse_context_config(
      config_text(R"(, {"name": "corner_ours", "scheme": "a", "weights": "b", "dead_ball": true})",
            R"(, {"from": "*", "to": "corner_ours", "when": {"playmode": ["corner_kick_ours"]}},
               {"from": "corner_ours", "to": "normal", "when": {"playmode": ["play_on"]}},
               {"from": ["normal", "corner_ours"], "to": "attack", "when": true},
               {"from": "*", "to": "corner_ours", "when": true, "immediate": false})"),
      "contexts.json");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_TRUE(r->transitions[1].immediate);   // into a dead-ball context
  EXPECT_TRUE(r->transitions[2].immediate);   // out of dead-ball contexts only
  EXPECT_FALSE(r->transitions[3].immediate);  // from a mix
  EXPECT_FALSE(r->transitions[4].immediate);  // explicit
  EXPECT_TRUE(r->transitions[1].when.mentions_play_mode());
}

}  // namespace
}  // namespace fs::context

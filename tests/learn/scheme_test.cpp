#include "fs/learn/scheme.h"

#include <gtest/gtest.h>

#include "fs/learn/atomic_file.h"
#include "test_util.h"

namespace fs::learn {
namespace {

TEST(Scheme, PaperModularSchemeLearnsInThePapersOrder) {
  auto s = Scheme::builtin("modular");
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_EQ(s->order(), (std::vector<int>{1, 4, 5, 3, 2, 7, 6, 8, 10, 9, 11}));
  EXPECT_EQ(s->levels()[4 - 1], 0);
  EXPECT_EQ(s->levels()[5 - 1], 1);
  EXPECT_EQ(s->leaders(), (std::vector<int>{4, 7, 10}));
}

TEST(Scheme, OrderPutsSourcesFirstWhateverTheFileOrder) {
  // Followers listed before their leaders, and a two-level chain 2 <- 3 <- 4.
  const std::string text = R"({"name":"t","agents":[
    {"agent":2,"from":["ball",3]},{"agent":3,"from":[4]},{"agent":1,"from":["ball"]},{"agent":4,"from":["ball"]},
    {"agent":5,"from":["ball"]},{"agent":6,"from":["ball"]},{"agent":7,"from":["ball"]},{"agent":8,"from":["ball"]},
    {"agent":9,"from":["ball"]},{"agent":10,"from":["ball"]},{"agent":11,"from":["ball",2]}]})";
  auto s = Scheme::parse_json(text);
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_EQ(s->order(), (std::vector<int>{4, 3, 2, 1, 5, 6, 7, 8, 9, 10, 11}));
  EXPECT_EQ(s->levels()[2 - 1], 2);
  EXPECT_EQ(s->levels()[11 - 1], 3);
}

std::string scheme_with(const std::string& agent2, const std::string& agent3 = R"({"agent":3,"from":["ball"]})") {
  std::string t = R"({"name":"bad","agents":[{"agent":1,"from":["ball"]},)" + agent2 + "," + agent3;
  for (int u = 4; u <= 11; ++u) t += R"(,{"agent":)" + std::to_string(u) + R"(,"from":["ball"]})";
  return t + "]}";
}

TEST(Scheme, CycleIsAnErrorNamingItsAgents) {
  auto s = Scheme::parse_json(scheme_with(R"({"agent":2,"from":["ball",3]})", R"({"agent":3,"from":[2]})"), "c.json");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("cycle"), std::string::npos) << s.error().message;
  EXPECT_NE(s.error().message.find("2 -> 3 -> 2"), std::string::npos) << s.error().message;
  auto self = Scheme::parse_json(scheme_with(R"({"agent":2,"from":[2]})"));
  ASSERT_FALSE(self.ok());
  EXPECT_NE(self.error().message.find("agent 2 learns from itself"), std::string::npos);
}

TEST(Scheme, UnknownNodesAndMissingInputsAreNamed) {
  auto a = Scheme::parse_json(scheme_with(R"({"agent":2,"from":["ball",12]})"));
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.error().message.find("unknown node 12"), std::string::npos) << a.error().message;
  auto b = Scheme::parse_json(scheme_with(R"({"agent":2,"from":[]})"));
  ASSERT_FALSE(b.ok());
  EXPECT_NE(b.error().message.find("agent 2 has no inputs"), std::string::npos);
  auto c = Scheme::parse_json(scheme_with(R"({"agent":2,"from":["ball"]})", R"({"agent":2,"from":["ball"]})"));
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.error().message.find("agent 2 listed twice"), std::string::npos);
  auto d = Scheme::parse_json(R"({"agents":[{"agent":1,"from":["ball"]}]})");
  ASSERT_FALSE(d.ok());
  EXPECT_NE(d.error().message.find("agent 2 missing"), std::string::npos);
  auto e = Scheme::parse_json(scheme_with(R"({"agent":2,"from":["ball",{"x":1}]})"));
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.error().message.find("unknown node"), std::string::npos);
  EXPECT_FALSE(Scheme::parse_json("{not json").ok());
  EXPECT_FALSE(Scheme::load("no_such_scheme_or_file").ok());
}

TEST(Scheme, UnknownFeatureColumnIsNamedAgainstTheData) {
  auto s = Scheme::parse_json(scheme_with(R"({"agent":2,"from":["ball","opp9"]})"));
  ASSERT_TRUE(s.ok());
  const SnapshotTable t = test::synthetic_table(3);
  auto st = s->check_columns(t);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("unknown feature node 'opp9'"), std::string::npos) << st.error().message;
  auto cols = Scheme::feature_columns(t, "p4");
  ASSERT_TRUE(cols.ok());
  EXPECT_EQ(cols->size(), 2u);
}

TEST(Scheme, JsonRoundTripAndShippedFilesEqualTheBuiltins) {
  for (const auto& name : Scheme::builtin_names()) {
    auto s = Scheme::builtin(name);
    ASSERT_TRUE(s.ok()) << name;
    auto back = Scheme::parse_json(s->to_json());
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_EQ(back->to_json(), s->to_json());
    EXPECT_EQ(back->order(), s->order());
    // formations/schemes/<name>.json next to tests/data.
    const std::string file = test::test_data("../../../formations/schemes/" + name + ".json");
    auto shipped = read_file(file);
    ASSERT_TRUE(shipped.ok()) << shipped.error().message;
    EXPECT_EQ(*shipped, s->to_json()) << file << " differs from the built-in scheme";
  }
}

}  // namespace
}  // namespace fs::learn

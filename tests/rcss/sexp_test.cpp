#include "fs/rcss/sexp.h"

#include <gtest/gtest.h>

#include <random>
#include <string>

namespace fs::rcss::sexp {
namespace {

TEST(SexpReader, ReadsNestedListsAtomsAndStrings) {
  Document doc;
  ASSERT_TRUE(doc.parse("(see 0 ((f c) 10 -3) ((p \"my team\" 3 goalie) 5 1))").ok());
  ASSERT_EQ(doc.roots().size(), 1u);
  const Value see = doc.front();
  ASSERT_TRUE(see.is_list());
  EXPECT_EQ(see.size(), 4u);
  EXPECT_TRUE(see[0].is("see"));
  EXPECT_EQ(see[1].as_int(), 0);
  EXPECT_EQ(see[2][0].size(), 2u);
  EXPECT_EQ(see[2][0][1].text(), "c");
  EXPECT_EQ(see[2][2].as_double(), -3.0);
  const Value p = see[3][0];
  EXPECT_TRUE(p[1].is_string());
  EXPECT_EQ(p[1].text(), "my team");
  EXPECT_TRUE(p[3].is("goalie"));
  EXPECT_FALSE(see[4].valid());
  EXPECT_EQ(see[3].text(), "((p \"my team\" 3 goalie) 5 1)");
}

TEST(SexpReader, QuotedStringsKeepSpacesAndParentheses) {
  Document doc;
  ASSERT_TRUE(doc.parse("(hear 5 self \"a (b) c)) ((\")").ok());
  EXPECT_EQ(doc.front()[3].text(), "a (b) c)) ((");
  EXPECT_TRUE(doc.front()[3].is_string());
}

TEST(SexpReader, IteratesChildren) {
  Document doc;
  ASSERT_TRUE(doc.parse("(a b c d)").ok());
  std::string joined;
  for (Value v : doc.front()) joined += std::string(v.text());
  EXPECT_EQ(joined, "abcd");
}

TEST(SexpReader, AcceptsTrailingNulAndSeveralExpressions) {
  Document doc;
  const std::string with_nul("(turn 0)(done)\0", 15);
  ASSERT_TRUE(doc.parse(with_nul).ok());
  ASSERT_EQ(doc.roots().size(), 2u);
  EXPECT_TRUE(doc.roots()[0][0].is("turn"));
  EXPECT_TRUE(doc.roots()[1][0].is("done"));
  ASSERT_TRUE(doc.parse(std::string("(think)\0\0\0 \n", 12)).ok());
  EXPECT_EQ(doc.roots().size(), 1u);
}

TEST(SexpReader, ReusesTheDocument) {
  Document doc;
  ASSERT_TRUE(doc.parse("(a (b c) d)").ok());
  const std::size_t nodes = doc.node_count();
  ASSERT_TRUE(doc.parse("(x)").ok());
  EXPECT_LT(doc.node_count(), nodes);
  EXPECT_TRUE(doc.front()[0].is("x"));
  EXPECT_FALSE(doc.parse(")").ok());
  ASSERT_TRUE(doc.parse("(y z)").ok());
  EXPECT_TRUE(doc.front()[1].is("z"));
}

struct Bad {
  std::string input;
  std::string reason;
  long offset;
};

TEST(SexpReader, RejectsMalformedInputWithPositionAndReason) {
  const Bad cases[] = {
      {"", "empty message", 0},
      {"   \n", "empty message", 0},
      {std::string("\0", 1), "empty message", 0},
      {"(see 1 ((f c) 10 0)", "unbalanced parentheses: 1 unclosed '('", 0},
      {"(a (b (c", "unbalanced parentheses: 3 unclosed '('", 6},
      {"(a))", "unexpected ')'", 3},
      {")", "unexpected ')'", 0},
      {"(say \"abc)", "unterminated string", 5},
      {"see 1", "token outside a list", 0},
      {"(a) b", "token outside a list", 4},
      {"(a) \"x\"", "token outside a list", 4},
      {std::string("(a)\0(b)", 7), "data after the NUL terminator", 4},
      {std::string("(a \0 b)", 7), "data after the NUL terminator", 5},
  };
  Document doc;
  for (const Bad& c : cases) {
    const Status st = doc.parse(c.input);
    ASSERT_FALSE(st.ok()) << c.input;
    EXPECT_EQ(st.error().message, c.reason) << c.input;
    EXPECT_EQ(st.error().offset, c.offset) << c.input;
  }
}

TEST(SexpReader, DeepNestingIsAnErrorNotACrash) {
  Document doc;
  const std::string deep(100000, '(');
  const Status st = doc.parse(deep);
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.error().message, "nesting deeper than 64");
  EXPECT_EQ(st.error().offset, 64);

  std::string ok_depth = std::string(64, '(') + std::string(64, ')');
  EXPECT_TRUE(doc.parse(ok_depth).ok());
  std::string too_deep = std::string(65, '(') + std::string(65, ')');
  EXPECT_FALSE(doc.parse(too_deep).ok());
}

TEST(SexpReader, NodeBudgetIsEnforced) {
  Document doc(ReaderOptions{64, 10});
  EXPECT_TRUE(doc.parse("(a b c d e f g h)").ok());
  const Status st = doc.parse("(a b c d e f g h i j k)");
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.error().message, "too many tokens (limit 10)");
}

TEST(SexpReader, RandomGarbageNeverCrashesAndStaysInBounds) {
  std::mt19937 rng(12345);
  Document doc;
  int accepted = 0;
  for (int round = 0; round < 50; ++round) {
    std::string garbage(10 * 1024, '\0');
    // Bias toward the structural bytes so that some inputs get deep into the reader.
    const char alphabet[] = "()\" \0ab1.-e+";
    for (char& c : garbage) c = rng() % 3 == 0 ? static_cast<char>(rng()) : alphabet[rng() % (sizeof alphabet - 1)];
    const Status st = doc.parse(garbage);
    if (st.ok()) {
      ++accepted;
    } else {
      EXPECT_GE(st.error().offset, 0);
      EXPECT_LE(st.error().offset, static_cast<long>(garbage.size()));
      EXPECT_FALSE(st.error().message.empty());
    }
  }
  EXPECT_LT(accepted, 50);
}

TEST(SexpNumbers, ReadsEveryFormTheServerPrints) {
  EXPECT_EQ(parse_double("0"), 0.0);
  EXPECT_EQ(parse_double("-0"), 0.0);
  EXPECT_TRUE(std::signbit(*parse_double("-0")));
  EXPECT_EQ(parse_double("4.60298e-18"), 4.60298e-18);
  EXPECT_EQ(parse_double("1e+10"), 1e10);
  EXPECT_EQ(parse_double("1E-07"), 1e-7);
  EXPECT_EQ(parse_double(".5"), 0.5);
  EXPECT_EQ(parse_double("-.5"), -0.5);
  EXPECT_EQ(parse_double("100."), 100.0);
  EXPECT_EQ(parse_double("+3"), 3.0);
  EXPECT_EQ(parse_double("125.096"), 125.096);
}

TEST(SexpNumbers, RejectsNonNumbers) {
  for (const char* s : {"", "-", "+", ".", "e5", "1e", "1e+", "1.2.3", "12abc", "0x10", "nan", "inf", "-inf",
                        "++1", "+-1", "-+1", "1 2", "1e999"}) {
    EXPECT_FALSE(parse_double(s).has_value()) << s;
  }
}

TEST(SexpNumbers, IntegersAreStrict) {
  EXPECT_EQ(parse_int("42"), 42);
  EXPECT_EQ(parse_int("-7"), -7);
  EXPECT_EQ(parse_int("+7"), 7);
  for (const char* s : {"", "4.0", "1e3", "abc", "99999999999", "-", "7 "}) EXPECT_FALSE(parse_int(s).has_value()) << s;
}

TEST(SexpValue, InvalidHandlesAreSafe) {
  const Value v;
  EXPECT_FALSE(v.valid());
  EXPECT_FALSE(v.is_list());
  EXPECT_EQ(v.size(), 0u);
  EXPECT_FALSE(v[3].valid());
  EXPECT_FALSE(v.next().valid());
  EXPECT_FALSE(v.as_double().has_value());
  EXPECT_EQ(v.offset(), -1);
}

}  // namespace
}  // namespace fs::rcss::sexp

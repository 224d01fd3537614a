#include "fs/rcss/wire_format.h"

#include <gtest/gtest.h>

#include <random>
#include <sstream>

#include "fs/rcss/sexp.h"

namespace fs::rcss {
namespace {

TEST(WireFormat, PrintsLikeOstreamDefaults) {
  EXPECT_EQ(format_number(125.09596), "125.096");
  EXPECT_EQ(format_number(0.006), "0.006");
  EXPECT_EQ(format_number(1e-7), "1e-07");
  EXPECT_EQ(format_number(4.60298e-18), "4.60298e-18");
  EXPECT_EQ(format_number(-0.0), "-0");
  EXPECT_EQ(format_number(130600), "130600");
  EXPECT_EQ(format_number(1234567), "1.23457e+06");
  EXPECT_EQ(format_number(1e10), "1e+10");
  EXPECT_EQ(format_number(3.0), "3");
  EXPECT_EQ(format_number(-9.71738), "-9.71738");
}

TEST(WireFormat, MatchesOstreamOnRandomValues) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mant(-1.0, 1.0);
  std::uniform_int_distribution<int> expo(-20, 20);
  for (int i = 0; i < 20000; ++i) {
    const double v = mant(rng) * std::pow(10.0, expo(rng));
    std::ostringstream os;
    os << v;
    ASSERT_EQ(format_number(v), os.str()) << v;
  }
}

TEST(WireFormat, SixDigitValuesRoundTrip) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> d(-200.0, 200.0);
  for (int i = 0; i < 20000; ++i) {
    const double v = *sexp::parse_double(format_number(d(rng)));  // a value with <= 6 significant digits
    ASSERT_EQ(*sexp::parse_double(format_number(v)), v);
  }
}

TEST(WireFormat, IntsAndQuotes) {
  std::string s;
  append_int(s, -42);
  append_quoted(s, "a b");
  EXPECT_EQ(s, "-42\"a b\"");
}

}  // namespace
}  // namespace fs::rcss

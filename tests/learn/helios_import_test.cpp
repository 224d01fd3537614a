#include "fs/learn/helios_import.h"

#include <gtest/gtest.h>

#include <fstream>

#include "test_util.h"

namespace fs::learn {
namespace {

TEST(HeliosImport, AllFourHeliosNormalFilesGiveTheSame115Samples) {
  const std::string dir = test::shared_dir() + "/data/helios/";
  if (test::shared_dir().empty() || !std::ifstream(dir + "normal-formation.json.conf").good())
    GTEST_SKIP() << "FS_SHARED_DIR/data/helios not available";
  std::vector<HeliosFormation> fs;
  for (const char* f : {"normal-formation.json.conf", "normal-formation.csv-2021.conf", "normal-formation.v2-2012.conf"}) {
    auto r = load_helios(dir + f);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(r->samples.rows(), 115) << f;
    EXPECT_EQ(r->pairs(), helios_pairs()) << f;
    EXPECT_EQ(r->roles[1].name, "CenterBack");
    fs.push_back(std::move(*r));
  }
  EXPECT_EQ(fs[0].format, "json");
  EXPECT_EQ(fs[1].format, "csv");
  EXPECT_EQ(fs[2].format, "v2");
  EXPECT_EQ(fs[0].samples.values(), fs[1].samples.values());
  EXPECT_EQ(fs[0].samples.values(), fs[2].samples.values());
  EXPECT_EQ(fs[0].roles[3].type, "DF");
  EXPECT_EQ(fs[1].roles[3].type, "DF");
  for (int u = 0; u < kNumAgents; ++u) EXPECT_EQ(fs[0].roles[u].side, fs[1].roles[u].side) << u;
  auto sp = load_helios(dir + "setplay-our-formation.json.conf");
  ASSERT_TRUE(sp.ok()) << sp.error().message;
  EXPECT_EQ(sp->samples.rows(), 46);
  EXPECT_TRUE(sp->samples.has_standard_columns());
}

TEST(HeliosImport, V1V2V3AndStaticFixturesAgree) {
  auto v1 = load_helios(test::test_data("tiny-v1.conf"));
  auto v2 = load_helios(test::test_data("tiny-v2.conf"));
  auto v3 = load_helios(test::test_data("tiny-v3.conf"));
  ASSERT_TRUE(v1.ok()) << v1.error().message;
  ASSERT_TRUE(v2.ok()) << v2.error().message;
  ASSERT_TRUE(v3.ok()) << v3.error().message;
  EXPECT_EQ(v1->format, "v1");
  EXPECT_EQ(v3->format, "v3");
  EXPECT_EQ(v1->samples.rows(), 4);
  EXPECT_EQ(v1->samples.values(), v2->samples.values());
  EXPECT_EQ(v1->samples.values(), v3->samples.values());
  EXPECT_EQ(v3->roles[8].type, "FW");
  EXPECT_EQ(v1->pairs(), helios_pairs());
  auto st = load_helios(test::test_data("tiny-static.conf"));
  auto sc = load_helios(test::test_data("tiny-static-csv.conf"));
  ASSERT_TRUE(st.ok()) << st.error().message;
  ASSERT_TRUE(sc.ok()) << sc.error().message;
  EXPECT_EQ(st->format, "static");
  EXPECT_EQ(sc->format, "static");
  EXPECT_EQ(st->samples.rows(), 1);
  EXPECT_EQ(st->samples.values(), sc->samples.values());
  EXPECT_EQ(st->samples.values().row(0), v1->samples.values().row(0));
}

TEST(HeliosImport, ErrorsNameTheLine) {
  auto bad = load_helios(test::test_data("bad-index-v2.conf"));
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("bad-index-v2.conf:42: expected '----- 2 -----'"), std::string::npos)
      << bad.error().message;
  auto trunc = parse_helios("Formation DelaunayTriangulation 2\nBegin Roles\n1 Goalie 0\n", "t.conf");
  ASSERT_FALSE(trunc.ok());
  EXPECT_NE(trunc.error().message.find("t.conf:"), std::string::npos);
  auto nan = parse_helios("Method,DelaunayTriangulation\nSampleData\nidx,ballX,ballY,1X,1Y,2X,2Y,3X,3Y,4X,4Y,5X,5Y,6X,6Y,7X,7Y,8X,8Y,9X,9Y,10X,10Y,11X,11Y\n"
                          "0,nan,0,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1\n", "n.conf");
  ASSERT_FALSE(nan.ok());
  EXPECT_NE(nan.error().message.find("n.conf:4: 'nan' is not a finite number"), std::string::npos) << nan.error().message;
  EXPECT_FALSE(parse_helios("", "e.conf").ok());
  EXPECT_FALSE(parse_helios("{\"role\": []}", "j.conf").ok());
}

}  // namespace
}  // namespace fs::learn

#include "fs/viz/overlay.h"

#include <gtest/gtest.h>

#include "test_data.h"

namespace fs::viz {
namespace {

constexpr const char* kHeader = "cycle,side,unum,context,target_x,target_y,mark_side,mark_unum,leader\n";

TEST(OverlayTable, ParsesRowsWithEmptyOptionalCells) {
  OverlayTable t;
  auto st = t.add_csv(std::string(kHeader) + "5,l,2,defend,-30.5,4,r,9,1\n5,l,1,,,,,,\n4,r,3,attack,1,2,,,\n",
                      "mem");
  ASSERT_TRUE(st.ok()) << st.error().message;
  ASSERT_EQ(t.rows().size(), 3u);
  EXPECT_EQ(t.rows()[0].cycle, 4);  // sorted by (cycle, side, unum)
  const auto c5 = t.at_cycle(5);
  ASSERT_EQ(c5.size(), 2u);
  EXPECT_EQ(c5[0].unum, 1);
  EXPECT_FALSE(c5[0].target.has_value());
  EXPECT_FALSE(c5[0].leader.has_value());
  EXPECT_FALSE(c5[0].mark_unum.has_value());
  EXPECT_EQ(c5[1].context, "defend");
  EXPECT_DOUBLE_EQ(c5[1].target->x, -30.5);
  EXPECT_EQ(*c5[1].mark_side, 'r');
  EXPECT_EQ(*c5[1].mark_unum, 9);
  EXPECT_EQ(*c5[1].leader, 1);
  EXPECT_TRUE(t.at_cycle(6).empty());
}

TEST(OverlayTable, MergesFilesAndLaterRowsWin) {
  OverlayTable t;
  ASSERT_TRUE(t.add_file(test::data_dir() / "synthetic_overlay_b.csv").ok());
  ASSERT_TRUE(t.add_file(test::data_dir() / "synthetic_overlay_a.csv").ok());
  EXPECT_EQ(t.rows().size(), 120u * 11u);
  const auto c60 = t.at_cycle(60);
  ASSERT_EQ(c60.size(), 11u);
  for (int i = 0; i < 11; ++i) EXPECT_EQ(c60[i].unum, i + 1);
  EXPECT_EQ(t.replaced_rows(), 0);
  ASSERT_TRUE(t.add_csv(std::string(kHeader) + "60,l,3,override,0,0,,,\n", "again").ok());
  EXPECT_EQ(t.replaced_rows(), 1);
  EXPECT_EQ(t.at_cycle(60)[2].context, "override");
  EXPECT_EQ(t.rows().size(), 120u * 11u);
}

TEST(OverlayTable, MarkSideDefaultsToTheOpponent) {
  OverlayTable t;
  ASSERT_TRUE(t.add_csv(std::string(kHeader) + "1,r,4,c,0,0,,7,\n", "m").ok());
  EXPECT_EQ(*t.rows()[0].mark_side, 'l');
}

TEST(OverlayTable, BadRowsGiveFileAndLine) {
  auto bad = [](const std::string& body, const std::string& needle) {
    OverlayTable t;
    auto st = t.add_csv(body, "f.csv");
    ASSERT_FALSE(st.ok()) << body;
    EXPECT_NE(st.error().message.find(needle), std::string::npos) << st.error().message;
    EXPECT_TRUE(t.empty());  // a failed file adds nothing
  };
  bad("cycle,side,unum\n", "f.csv: line 1: overlay header lacks the column 'context'");
  bad(std::string(kHeader) + "1,l,2,c,0,0,,,\n1,x,2,c,0,0,,,\n", "f.csv: line 3: side must be l or r");
  bad(std::string(kHeader) + "1,l,0,c,0,0,,,\n", "unum 0 outside 1..11");
  bad(std::string(kHeader) + "1,l,2,c,abc,0,,,\n", "line 2: expected a finite number for target_x");
  bad(std::string(kHeader) + "1,l,2,c,1,,,,\n", "target_y");
  bad(std::string(kHeader) + "1,l,2,c,0,0,r,12,\n", "mark_unum 12 outside");
  bad(std::string(kHeader) + "1,l,2,c,0,0,q,3,\n", "mark_side must be");
  bad(std::string(kHeader) + "1,l,2,c,0,0,,,x\n", "expected an integer for leader");
  bad(std::string(kHeader) + "1,l,2,c,0,0\n", "expected 9 cells, got 6");
  bad(std::string(kHeader) + "1,l,2,\"c,0,0,,,\n", "unterminated quoted cell");
  bad("", "empty overlay file");
}

TEST(OverlayTable, QuotedContextMayHoldCommas) {
  OverlayTable t;
  ASSERT_TRUE(t.add_csv(std::string(kHeader) + "1,l,2,\"set piece, left\",0,0,,,\n", "q").ok());
  EXPECT_EQ(t.rows()[0].context, "set piece, left");
}

}  // namespace
}  // namespace fs::viz

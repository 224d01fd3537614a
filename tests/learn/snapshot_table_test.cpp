#include "fs/learn/snapshot_table.h"

#include <gtest/gtest.h>

#include <fstream>
#include <limits>
#include <string>

#include "test_util.h"

namespace fs::learn {
namespace {

TEST(SnapshotTable, ParsesHeaderRowsMissingCellsAndExtraColumns) {
  auto t = SnapshotTable::parse_csv("# comment\nidx,ball_x,ball_y,foo,context\n0,1.5,-2,,normal\n1,3,4,7,attack\n", "d.csv");
  ASSERT_TRUE(t.ok()) << t.error().message;
  EXPECT_EQ(t->rows(), 2);
  EXPECT_EQ(t->cols(), 4);  // context is kept apart
  EXPECT_EQ(t->column("foo"), 3);
  EXPECT_TRUE(SnapshotTable::missing(t->at(0, 3)));
  EXPECT_DOUBLE_EQ(t->at(1, 3), 7.0);
  EXPECT_EQ(t->contexts()[1], "attack");
  EXPECT_EQ(t->lines()[0], 3);
  auto attack = t->with_context("attack");
  ASSERT_TRUE(attack.ok());
  EXPECT_EQ(attack->rows(), 1);
  EXPECT_FALSE(t->with_context("none").ok());
}

// add_rows (one reallocation, as parse_csv and the rcg import build their tables) appends what add_row would, row
// by row: values in column order, contexts and line numbers; a large CSV loads in linear time.
TEST(SnapshotTable, AddRowsAppendsWhatAddRowWould) {
  auto t = SnapshotTable::parse_csv("ball_x,ball_y,context\n1,2,normal\n", "d.csv");
  ASSERT_TRUE(t.ok());
  SnapshotTable one = *t, bulk = *t;
  one.add_row({3, 4}, "attack", 7);
  one.add_row({5, std::numeric_limits<double>::quiet_NaN()}, "defense", 8);
  bulk.add_rows({3, 4, 5, std::numeric_limits<double>::quiet_NaN()}, 2, {"attack", "defense"}, {7, 8});
  ASSERT_EQ(bulk.rows(), 3);
  EXPECT_EQ(bulk.to_csv(), one.to_csv());
  EXPECT_EQ(bulk.contexts(), one.contexts());
  EXPECT_EQ(bulk.lines(), one.lines());
  bulk.add_rows({}, 0);
  EXPECT_EQ(bulk.rows(), 3);

  std::string csv = "ball_x,ball_y\n";
  for (int i = 0; i < 60000; ++i) csv += std::to_string(i % 50) + ",1\n";
  auto big = SnapshotTable::parse_csv(csv, "big.csv");  // ~30 GB of copies when each row reallocated
  ASSERT_TRUE(big.ok());
  EXPECT_EQ(big->rows(), 60000);
  EXPECT_EQ(big->lines().back(), 60001);
  EXPECT_DOUBLE_EQ(big->at(59999, 0), 49.0);
}

TEST(SnapshotTable, RoundTripsThroughCsvIncludingMissing) {
  auto t = SnapshotTable::parse_csv("ball_x,ball_y,a\n1.25,2,\n-3.0000001,4e-3,5\n");
  ASSERT_TRUE(t.ok());
  auto u = SnapshotTable::parse_csv(t->to_csv());
  ASSERT_TRUE(u.ok()) << u.error().message;
  EXPECT_EQ(u->columns(), t->columns());
  EXPECT_TRUE(SnapshotTable::missing(u->at(0, 2)));
  EXPECT_EQ(u->at(1, 0), t->at(1, 0));
  EXPECT_EQ(u->at(1, 1), t->at(1, 1));
}

void expect_error(const std::string& text, const std::string& needle) {
  auto t = SnapshotTable::parse_csv(text, "bad.csv");
  ASSERT_FALSE(t.ok()) << "accepted: " << text;
  EXPECT_NE(t.error().message.find(needle), std::string::npos) << t.error().message;
}

TEST(SnapshotTable, BadDataGivesErrorsWithLineNumbers) {
  expect_error("ball_x,ball_y\n1,2\nnan,3\n", "bad.csv:3:");
  expect_error("ball_x,ball_y\n1,2\nnan,3\n", "not a finite number");
  expect_error("ball_x,ball_y\n1,inf\n", "bad.csv:2: column 'ball_y'");
  expect_error("ball_x,ball_y\n1,1e999\n", "bad.csv:2:");
  expect_error("ball_x,ball_y\n1,2\n\n1,2,3\n", "bad.csv:4: expected 2 columns, found 3");
  expect_error("ball_x,ball_y,ball_x\n1,2,3\n", "bad.csv:1: duplicate column 'ball_x'");
  expect_error("", "empty file");
  expect_error("# only a comment\n", "empty file");
  expect_error("ball_x,ball_y\n", "no data rows");
  expect_error("a,b\n1,2\n", "missing required column 'ball_x'");
  expect_error("ball_x,ball_y\n1,abc\n", "'abc'");
  expect_error("ball_x,ball_y\n1,\"2\n", "bad.csv:2: unterminated quoted cell");
}

// Cells are split as the viewer's CSVs are (fs/common/csv.h): a quoted cell may hold a comma; blanks around
// cells are trimmed.
TEST(SnapshotTable, QuotedCellsAreOneCell) {
  auto t = SnapshotTable::parse_csv("ball_x, \"ball_y\",context\n1, 2 ,\"set, play\"\n", "q.csv");
  ASSERT_TRUE(t.ok()) << t.error().message;
  EXPECT_EQ(t->column("ball_y"), 1);
  EXPECT_EQ(t->at(0, 1), 2.0);
  EXPECT_EQ(t->contexts()[0], "set, play");
}

TEST(SnapshotTable, SaveIsAtomicAndLoadNamesMissingFile) {
  auto t = SnapshotTable::parse_csv("ball_x,ball_y\n1,2\n");
  ASSERT_TRUE(t.ok());
  const std::string p = test::tmp_path("save.csv");
  ASSERT_TRUE(t->save_csv(p).ok());
  auto back = SnapshotTable::load_csv(p);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->rows(), 1);
  std::remove(p.c_str());
  auto missing = SnapshotTable::load_csv(p);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find(p), std::string::npos);
  EXPECT_FALSE(t->save_csv("/nonexistent-dir/x.csv").ok());
}

}  // namespace
}  // namespace fs::learn

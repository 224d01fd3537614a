// SnapshotEditor (fs_edit's model): every operation, undo of each, script parsing and its errors.
#include <gtest/gtest.h>

#include <cmath>

#include "fs/learn/snapshot_editor.h"
#include "test_util.h"

namespace fs::learn {
namespace {

SnapshotEditor editor_of(int n) {
  auto e = SnapshotEditor::create(test::synthetic_table(n));
  EXPECT_TRUE(e.ok());
  return std::move(*e);
}

TEST(SnapshotEditor, LoadsRowsAndStartsAtTheFirst) {
  const SnapshotTable t = test::synthetic_table(5);
  auto e = SnapshotEditor::create(t);
  ASSERT_TRUE(e.ok());
  EXPECT_EQ(e->rows(), 5);
  EXPECT_EQ(e->cursor(), 0);
  EXPECT_DOUBLE_EQ(e->current().ball.x, t.at(0, t.column("ball_x")));
  EXPECT_DOUBLE_EQ(e->current().players[3].y, t.at(0, t.column("p4_y")));
  auto empty = SnapshotEditor::create(SnapshotTable{});
  ASSERT_TRUE(empty.ok());
  EXPECT_EQ(empty->cursor(), -1);
  EXPECT_LT(empty->current().players[0].x, -45.0);  // a default goalie at our goal
  SnapshotTable ball_only({"ball_x", "ball_y"});
  ball_only.add_row({1.0, 2.0});
  EXPECT_FALSE(SnapshotEditor::create(ball_only).ok());
}

TEST(SnapshotEditor, MoveBallAndPlayerThenUndo) {
  SnapshotEditor e = editor_of(3);
  const Snapshot before = e.current();
  ASSERT_TRUE(e.set_ball({10, -5}).ok());
  ASSERT_TRUE(e.move(7, {3, 4}).ok());
  EXPECT_EQ(e.current().ball, (Vector2D{10, -5}));
  EXPECT_EQ(e.current().players[6], (Vector2D{3, 4}));
  EXPECT_FALSE(e.move(12, {0, 0}).ok());
  EXPECT_FALSE(e.move(3, {80, 0}).ok());
  EXPECT_FALSE(e.set_ball({0, std::nan("")}).ok());
  ASSERT_TRUE(e.undo().ok());
  EXPECT_EQ(e.current().players[6], before.players[6]);
  ASSERT_TRUE(e.undo().ok());
  EXPECT_EQ(e.current().ball, before.ball);
  EXPECT_FALSE(e.undo().ok());  // failed operations pushed nothing
}

TEST(SnapshotEditor, AddReplaceDeleteStep) {
  SnapshotEditor e = editor_of(3);
  ASSERT_TRUE(e.set_ball({1, 2}).ok());
  e.add();
  EXPECT_EQ(e.rows(), 4);
  EXPECT_EQ(e.cursor(), 3);
  EXPECT_EQ(e.row(3).ball, (Vector2D{1, 2}));
  ASSERT_TRUE(e.step(-2).ok());
  EXPECT_EQ(e.cursor(), 1);
  ASSERT_TRUE(e.move(1, {-51, 1}).ok());
  ASSERT_TRUE(e.replace().ok());
  EXPECT_EQ(e.row(1).players[0], (Vector2D{-51, 1}));
  const Vector2D next_ball = e.row(2).ball;
  ASSERT_TRUE(e.remove().ok());
  EXPECT_EQ(e.rows(), 3);
  EXPECT_EQ(e.current().ball, next_ball);  // the cursor now shows the row that followed
  ASSERT_TRUE(e.step(100).ok());
  EXPECT_EQ(e.cursor(), 2);  // clamped
  ASSERT_TRUE(e.undo().ok());
  ASSERT_TRUE(e.undo().ok());
  EXPECT_EQ(e.rows(), 4);
  EXPECT_EQ(e.table().rows(), 4);
  EXPECT_TRUE(e.table().has_standard_columns());
  EXPECT_FALSE(e.select(9).ok());
}

TEST(SnapshotEditor, MirrorSwapsPairsAndNegatesY) {
  SnapshotEditor e = editor_of(1);
  const Snapshot s = e.current();
  e.mirror();
  EXPECT_EQ(e.current().ball, (Vector2D{s.ball.x, -s.ball.y}));
  EXPECT_EQ(e.current().players[1], (Vector2D{s.players[2].x, -s.players[2].y}));  // 2 <- 3
  EXPECT_EQ(e.current().players[0], (Vector2D{s.players[0].x, -s.players[0].y}));  // goalie stays
  e.mirror();
  EXPECT_EQ(e.current().players[9], s.players[9]);
}

TEST(SnapshotEditor, ScriptAppliesOperationsAndNamesTheBadLine) {
  auto e0 = SnapshotEditor::create(SnapshotTable{});
  ASSERT_TRUE(e0.ok());
  SnapshotEditor e = std::move(*e0);
  ASSERT_TRUE(e.apply_script("# a corner\nball 51 33\nmove 9 50.5 32.5\nadd\nmirror\nadd\nstep -1\n").ok());
  EXPECT_EQ(e.rows(), 2);
  EXPECT_EQ(e.cursor(), 0);
  EXPECT_EQ(e.row(1).ball, (Vector2D{51, -33}));
  EXPECT_EQ(e.row(1).players[7], (Vector2D{50.5, -32.5}));  // 9's mirror is 8
  auto bad = e.apply_script("ball 1 2\nkick 3\n", "edits.txt");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("edits.txt:2"), std::string::npos);
  EXPECT_FALSE(e.apply_script("move 3 1\n").ok());
  EXPECT_FALSE(e.apply_script("add now\n").ok());
  auto off = e.apply_script("move 3 1 99\n", "s");
  ASSERT_FALSE(off.ok());
  EXPECT_NE(off.error().message.find("off the pitch"), std::string::npos);
}

TEST(SnapshotEditor, SnapPutsObjectsOntoTheFieldAndAGridThenUndo) {
  SnapshotEditor e = editor_of(2);
  ASSERT_TRUE(e.set_ball({55.2, -0.26}).ok());
  ASSERT_TRUE(e.move(4, {-30.13, -38.0}).ok());
  ASSERT_TRUE(e.move(9, {12.74, 20.2}).ok());
  const Snapshot before = e.current();
  ASSERT_TRUE(e.snap().ok());
  EXPECT_EQ(e.current().ball, (Vector2D{52.5, -0.5}));       // onto the goal line; -0.26 -> -0.5
  EXPECT_EQ(e.current().players[3], (Vector2D{-30.0, -34.0}));  // onto the touch line
  EXPECT_EQ(e.current().players[8], (Vector2D{12.5, 20.0}));
  for (const Vector2D& p : e.current().players) {
    EXPECT_LE(std::abs(p.x), 52.5);
    EXPECT_LE(std::abs(p.y), 34.0);
    EXPECT_DOUBLE_EQ(p.x * 2, std::round(p.x * 2));
  }
  ASSERT_TRUE(e.undo().ok());
  EXPECT_EQ(e.current(), before);
  ASSERT_TRUE(e.apply_script("snap 2\n").ok());
  EXPECT_EQ(e.current().players[8], (Vector2D{12.0, 20.0}));
  ASSERT_TRUE(e.apply_script("undo\nsnap\n").ok());
  EXPECT_EQ(e.current().players[8], (Vector2D{12.5, 20.0}));
  EXPECT_FALSE(e.snap(-1).ok());
  const auto bad = e.apply_script("snap x\n", "s.txt");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("s.txt:1"), std::string::npos);
}

}  // namespace
}  // namespace fs::learn

// Session (fs_edit's window-mode input handling without a window): hit test, drag, key map, the operations
// bound to keys, autosave, the overwrite refusal and the quit warning.
#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include "fs/edit/session.h"
#include "fs/learn/atomic_file.h"
#include "test_files.h"

namespace fs::edit {
namespace {

using namespace std::chrono_literals;
using Clock = Session::Clock;

struct Fixture {
  std::filesystem::path dir;
  std::string csv;
  Session session;
};

Fixture open_fixture(const std::string& name, int n = 4, SessionOptions o = {}) {
  const auto dir = test::scratch(name);
  const std::string csv = (dir / "snaps.csv").string();
  EXPECT_TRUE(test::rows(n).save_csv(csv).ok());
  auto doc = Document::open(csv);
  EXPECT_TRUE(doc.ok()) << doc.error().message;
  auto s = Session::create(std::move(*doc), o);
  EXPECT_TRUE(s.ok());
  return {dir, csv, std::move(*s)};
}

TEST(Session, HitTestFindsTheBallOrTheNearestPlayerWithinItsRadius) {
  auto f = open_fixture("hit");
  const learn::Snapshot& s = f.session.editor().current();
  EXPECT_EQ(f.session.hit_test(s.ball), (Hit{Hit::kBall, 0}));
  EXPECT_EQ(f.session.hit_test(s.ball + Vector2D{1.0, 0.0}), (Hit{Hit::kBall, 0}));
  EXPECT_EQ(f.session.hit_test(s.ball + Vector2D{1.3, 0.0}), Hit{});  // beyond the ball's 1.2 m
  for (int u = 1; u <= learn::kNumAgents; ++u) {
    EXPECT_EQ(f.session.hit_test(s.players[u - 1]), (Hit{Hit::kPlayer, u})) << u;
    EXPECT_EQ(f.session.hit_test(s.players[u - 1] + Vector2D{0.0, 1.5}), (Hit{Hit::kPlayer, u})) << u;
    EXPECT_EQ(f.session.hit_test(s.players[u - 1] + Vector2D{0.0, 1.7}), Hit{}) << u;
  }
  EXPECT_EQ(f.session.hit_test({50.0, -30.0}), Hit{});
}

TEST(Session, HitTestPrefersTheBallOverAPlayerUnderIt) {
  auto f = open_fixture("hit_overlap");
  ASSERT_TRUE(f.session.editor().current().ball == (Vector2D{-20, -6}));
  // drag player 5 onto the ball: the ball stays grabbable there, the player next to it
  const Vector2D p5 = f.session.editor().current().players[4];
  f.session.mouse_down(p5);
  f.session.mouse_up(Vector2D{-20.5, -6.0});
  EXPECT_EQ(f.session.editor().current().players[4], (Vector2D{-20.5, -6.0}));
  EXPECT_EQ(f.session.hit_test({-20.1, -6.0}), (Hit{Hit::kBall, 0}));
  EXPECT_EQ(f.session.hit_test({-21.4, -6.0}), (Hit{Hit::kPlayer, 5}));
}

TEST(Session, DragMovesThePlayerAsOneUndoableEdit) {
  auto f = open_fixture("drag");
  const learn::Snapshot before = f.session.editor().current();
  const Vector2D p7 = before.players[6];
  const int depth = f.session.editor().undo_depth();
  f.session.mouse_down(p7 + Vector2D{0.5, 0.5});  // grabbed off-centre: the player does not jump
  EXPECT_EQ(f.session.dragging(), (Hit{Hit::kPlayer, 7}));
  f.session.mouse_move(p7 + Vector2D{5.5, 2.5});
  f.session.mouse_move(p7 + Vector2D{10.5, -3.5});
  // while dragging: shown at the pointer, the model not yet changed
  EXPECT_EQ(f.session.shown().players[6], (p7 + Vector2D{10.0, -4.0}));
  EXPECT_EQ(f.session.editor().current(), before);
  f.session.mouse_up(p7 + Vector2D{12.5, -3.5});
  EXPECT_EQ(f.session.dragging(), Hit{});
  EXPECT_EQ(f.session.editor().current().players[6], (p7 + Vector2D{12.0, -4.0}));
  EXPECT_EQ(f.session.editor().undo_depth(), depth + 1);
  EXPECT_TRUE(f.session.unstored());
  EXPECT_FALSE(f.session.dirty());  // rows unchanged until add/replace
  EXPECT_TRUE(f.session.key('u'));
  EXPECT_EQ(f.session.editor().current(), before);
}

TEST(Session, DragOfTheBallStaysOnThePitchAndAClickIsNoEdit) {
  auto f = open_fixture("drag_ball");
  const Vector2D b = f.session.editor().current().ball;
  f.session.mouse_down(b);
  f.session.mouse_up(b);
  EXPECT_EQ(f.session.editor().undo_depth(), 0);
  f.session.mouse_down(b);
  f.session.mouse_move({200.0, -90.0});
  EXPECT_EQ(f.session.shown().ball, (Vector2D{57.5, -39.0}));
  f.session.mouse_up({200.0, -90.0});
  EXPECT_EQ(f.session.editor().current().ball, (Vector2D{57.5, -39.0}));
  // a press on the empty field grabs nothing and moves nothing
  f.session.mouse_down({0.0, 30.0});
  f.session.mouse_move({5.0, 30.0});
  f.session.mouse_up({5.0, 30.0});
  EXPECT_EQ(f.session.editor().undo_depth(), 1);
}

TEST(Session, KeyMapBindsEveryCommandAndKeepsKeysDistinct) {
  std::set<int> keys;
  std::set<Command> commands;
  for (const KeyBinding& b : key_map()) {
    EXPECT_TRUE(keys.insert(b.key).second) << "key bound twice: " << b.key;
    commands.insert(b.command);
    EXPECT_EQ(command_for_key(b.key), b.command);
  }
  EXPECT_EQ(commands.size(), 14u);  // every Command
  EXPECT_EQ(command_for_key('a'), Command::kAdd);
  EXPECT_EQ(command_for_key('s'), Command::kSave);
  EXPECT_EQ(command_for_key('S'), Command::kForceSave);
  EXPECT_EQ(command_for_key(kLeft), Command::kPrev);
  EXPECT_EQ(command_for_key(kRight), Command::kNext);
  EXPECT_EQ(command_for_key(kEscape), Command::kQuit);
  // Left is 0xff51, whose low byte is 'Q': it must not quit
  EXPECT_EQ(command_for_key('Q'), Command::kForceQuit);
  EXPECT_NE(command_for_key(0xff51), Command::kForceQuit);
  EXPECT_EQ(command_for_key('x'), std::nullopt);
  EXPECT_EQ(command_for_key(-1), std::nullopt);
}

TEST(Session, KeysRunTheSnapshotEditorOperations) {
  auto f = open_fixture("keys");
  Session& s = f.session;
  EXPECT_TRUE(s.key('n'));
  EXPECT_EQ(s.editor().cursor(), 1);
  EXPECT_TRUE(s.key(kRight));
  EXPECT_EQ(s.editor().cursor(), 2);
  EXPECT_TRUE(s.key('p'));
  EXPECT_EQ(s.editor().cursor(), 1);
  const learn::Snapshot row1 = s.editor().current();
  EXPECT_TRUE(s.key('m'));
  EXPECT_EQ(s.editor().current().ball, (Vector2D{row1.ball.x, -row1.ball.y}));
  EXPECT_EQ(s.editor().current().players[1], (Vector2D{row1.players[2].x, -row1.players[2].y}));  // 2 <- 3
  EXPECT_TRUE(s.key('a'));
  EXPECT_EQ(s.editor().rows(), 5);
  EXPECT_EQ(s.editor().cursor(), 4);
  EXPECT_TRUE(s.dirty());
  s.mouse_down(s.editor().current().players[9]);
  s.mouse_up(Vector2D{10.26, 60.0});  // beyond the touch line
  EXPECT_TRUE(s.key('f'));
  EXPECT_EQ(s.editor().current().players[9], (Vector2D{10.5, 34.0}));
  EXPECT_TRUE(s.key('r'));
  EXPECT_EQ(s.editor().row(4).players[9], (Vector2D{10.5, 34.0}));
  EXPECT_TRUE(s.key('d'));
  EXPECT_EQ(s.editor().rows(), 4);
  EXPECT_TRUE(s.key('u'));
  EXPECT_EQ(s.editor().rows(), 5);
  EXPECT_FALSE(s.help_shown());
  EXPECT_TRUE(s.key('h'));
  EXPECT_TRUE(s.help_shown());
  EXPECT_TRUE(s.preview_shown());
  EXPECT_TRUE(s.key('v'));
  EXPECT_FALSE(s.preview_shown());
  EXPECT_FALSE(s.key('x'));
  // an operation that cannot run reports why and changes nothing
  auto empty = open_fixture("keys_empty", 0);
  EXPECT_TRUE(empty.session.key('r'));
  EXPECT_NE(empty.session.message().find("replace"), std::string::npos);
  EXPECT_EQ(empty.session.editor().rows(), 0);
}

TEST(Session, AutosavesAfterNEditsOrAfterTheDelay) {
  SessionOptions o;
  o.autosave_every_edits = 3;
  o.autosave_after_s = 30.0;
  auto f = open_fixture("autosave", 4, o);
  Session& s = f.session;
  const std::string side = (f.dir / "snaps.autosave.csv").string();
  EXPECT_EQ(s.document().autosave_path(), side);
  const Clock::time_point t0 = Clock::now();
  s.run(Command::kAdd, t0);
  s.run(Command::kMirror, t0 + 1s);
  EXPECT_FALSE(std::filesystem::exists(side));
  s.run(Command::kAdd, t0 + 2s);  // third edit
  ASSERT_TRUE(std::filesystem::exists(side));
  EXPECT_EQ(s.autosaves(), 1);
  auto t = learn::SnapshotTable::load_csv(side);
  ASSERT_TRUE(t.ok());
  EXPECT_EQ(t->rows(), 6);
  // one more edit: not yet due; 30 s later it is
  s.run(Command::kDelete, t0 + 3s);
  s.tick(t0 + 20s);
  EXPECT_EQ(s.autosaves(), 1);
  s.tick(t0 + 33s);
  EXPECT_EQ(s.autosaves(), 2);
  t = learn::SnapshotTable::load_csv(side);
  ASSERT_TRUE(t.ok());
  EXPECT_EQ(t->rows(), 5);
  // the original file is untouched by autosaves; a save removes the side file
  auto orig = learn::SnapshotTable::load_csv(f.csv);
  ASSERT_TRUE(orig.ok());
  EXPECT_EQ(orig->rows(), 4);
  s.run(Command::kSave, t0 + 34s);
  EXPECT_FALSE(std::filesystem::exists(side));
  EXPECT_FALSE(s.dirty());
  // nothing to autosave when the rows equal the saved file
  s.run(Command::kNext, t0 + 35s);
  s.tick(t0 + 100s);
  EXPECT_EQ(s.autosaves(), 2);
}

TEST(Session, RefusesToOverwriteAFileChangedOnDiskUnlessForced) {
  auto f = open_fixture("overwrite");
  Session& s = f.session;
  s.run(Command::kAdd);
  // someone else rewrites the file after it was opened
  ASSERT_TRUE(test::rows(2).save_csv(f.csv).ok());
  const std::string theirs = *learn::read_file(f.csv);
  s.run(Command::kSave);
  EXPECT_EQ(*learn::read_file(f.csv), theirs);
  EXPECT_NE(s.message().find("changed on disk"), std::string::npos) << s.message();
  EXPECT_TRUE(s.dirty());
  s.run(Command::kForceSave);
  auto t = learn::SnapshotTable::load_csv(f.csv);
  ASSERT_TRUE(t.ok());
  EXPECT_EQ(t->rows(), 5);
  // after our own save the next save goes through; a rewrite with the same content is no change
  s.run(Command::kDelete);
  const std::string ours = *learn::read_file(f.csv);
  ASSERT_TRUE(learn::write_file_atomic(f.csv, ours).ok());
  s.run(Command::kSave);
  EXPECT_EQ(learn::SnapshotTable::load_csv(f.csv)->rows(), 4) << s.message();
}

TEST(Session, QuitWarnsAboutUnsavedChangesAndAForcedQuitKeepsThemInTheAutosave) {
  auto clean = open_fixture("quit_clean");
  clean.session.run(Command::kQuit);
  EXPECT_TRUE(clean.session.quit());

  auto f = open_fixture("quit");
  Session& s = f.session;
  s.run(Command::kAdd);
  s.run(Command::kQuit);
  EXPECT_FALSE(s.quit());
  EXPECT_NE(s.message().find("unsaved"), std::string::npos);
  s.run(Command::kForceQuit);
  EXPECT_TRUE(s.quit());
  auto t = learn::SnapshotTable::load_csv((f.dir / "snaps.autosave.csv").string());
  ASSERT_TRUE(t.ok());
  EXPECT_EQ(t->rows(), 5);

  // an edited snapshot not yet added also warns; a second q then quits
  auto g = open_fixture("quit_unstored");
  g.session.mouse_down(g.session.editor().current().ball);
  g.session.mouse_up({0.0, 0.0});
  g.session.run(Command::kQuit);
  EXPECT_FALSE(g.session.quit());
  g.session.run(Command::kQuit);
  EXPECT_TRUE(g.session.quit());

  auto w = open_fixture("quit_window");
  w.session.run(Command::kAdd);
  w.session.window_closed();
  EXPECT_TRUE(w.session.quit());
  EXPECT_TRUE(std::filesystem::exists(w.dir / "snaps.autosave.csv"));
}

TEST(Session, RecordsItsEditsAsAScriptThatReplaysTheSession) {
  auto f = open_fixture("record", 5);
  Session& s = f.session;
  const learn::Snapshot start = s.editor().current();
  // drags with coordinates that need all their digits, keys for every editing command, and no-ops in between
  s.mouse_down(start.players[6]);
  s.mouse_move(start.players[6] + Vector2D{3.3333333333333335, -1.0 / 7.0});
  s.mouse_up(start.players[6] + Vector2D{3.3333333333333335, -1.0 / 7.0});
  s.mouse_down(start.ball);
  s.mouse_up(start.ball);  // a click: no edit, nothing recorded
  s.run(Command::kReplace);
  s.run(Command::kNext);
  s.mouse_down(s.editor().current().ball);
  s.mouse_up(s.editor().current().ball + Vector2D{0.1, 0.2});
  s.run(Command::kAdd);
  s.run(Command::kMirror);
  s.run(Command::kSnap);
  s.run(Command::kAdd);
  s.run(Command::kUndo);
  s.run(Command::kPrev);
  s.run(Command::kDelete);
  s.run(Command::kTogglePreview);  // not an edit
  s.run(Command::kSave);           // not an edit either
  const std::vector<std::string> want_ops = {"move", "replace", "step", "ball", "add", "mirror", "snap", "add", "undo",
                                             "step", "delete"};
  ASSERT_EQ(s.recorded().size(), want_ops.size());
  for (std::size_t i = 0; i < want_ops.size(); ++i)
    EXPECT_EQ(s.recorded()[i].substr(0, s.recorded()[i].find(' ')), want_ops[i]) << s.recorded()[i];
  EXPECT_EQ(s.recorded()[2], "step 1");
  EXPECT_EQ(s.recorded()[9], "step -1");

  // replayed by the scripted mode on the rows as opened: the same rows, the same current snapshot and cursor
  auto replay = learn::SnapshotEditor::create(test::rows(5));
  ASSERT_TRUE(replay.ok());
  std::string script;
  for (const std::string& line : s.recorded()) script += line + "\n";
  ASSERT_TRUE(replay->apply_script(script).ok()) << script;
  EXPECT_EQ(replay->all_rows(), s.editor().all_rows());
  EXPECT_TRUE(replay->current() == s.editor().current());
  EXPECT_EQ(replay->cursor(), s.editor().cursor());
  EXPECT_EQ(s.editor().rows(), 5);  // +1 add, the second add undone, -1 delete
}

TEST(Session, ScriptNumbersReadBackToTheSameDouble) {
  for (const double v : {0.1, -33.333333333333336, 1e-7, 52.5, -0.0, 12345.678901234567})
    EXPECT_EQ(std::stod(Session::script_number(v)), v) << Session::script_number(v);
  EXPECT_EQ(Session::script_number(52.5), "52.5");
}

}  // namespace
}  // namespace fs::edit

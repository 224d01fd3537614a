#pragma once
/// @file
/// SnapshotEditor: the editing model behind fs_edit (window and scripted mode alike). Holds a snapshot table
/// (standard columns), a cursor row and the "current" snapshot being edited (ball + 11 players, our frame:
/// we attack +x, our goal at x = -52.5), with an undo stack. Operations mirror fedit's: move the ball or a
/// player, add the current snapshot as a new row, replace the cursor row with it, delete the cursor row, step
/// the cursor (loading that row), mirror (y -> -y with the mirror pairs swapped), snap to the field (onto the
/// field lines, coordinates rounded to a grid), undo.
///
/// Script language (one operation per line, `#` comments; coordinates in metres):
///   ball X Y | move UNUM X Y | add | replace | delete | step N | select ROW | mirror | snap [GRID] | undo
/// Errors name the line and the operation.

#include <array>
#include <string>
#include <vector>

#include "fs/common/result.h"
#include "fs/common/vector2d.h"
#include "fs/learn/formation_trainer.h"
#include "fs/learn/snapshot_table.h"

namespace fs::learn {

struct Snapshot {
  Vector2D ball;
  std::array<Vector2D, kNumAgents> players{};  ///< index unum-1
  bool operator==(const Snapshot&) const = default;
};

class SnapshotEditor {
 public:
  /// An editor over `table` (must have the standard columns; extra columns are dropped); cursor at row 0
  /// (or no row for an empty table, with a default 4-4-2 current snapshot).
  static Result<SnapshotEditor> create(const SnapshotTable& table, PairTable pairs = project_pairs());
  /// The project's 4-4-2 mirror pairs (2<->3, 4<->5, 6<->7, 8<->9, 10<->11; 1 centre).
  static PairTable project_pairs();

  Status set_ball(Vector2D p);
  Status move(int unum, Vector2D p);
  void add();
  Status replace();
  Status remove();
  Status step(int n);
  Status select(int row);
  void mirror();
  /// Moves the ball and every player lying beyond the touch or goal lines (105 x 68 m) onto them and rounds
  /// every coordinate to a multiple of `grid` metres (> 0; 0 rounds nothing).
  Status snap(double grid = kSnapGrid);
  Status undo();
  static constexpr double kSnapGrid = 0.5;
  /// Limits of a position (a little beyond the field lines: the pitch as rcssserver allows it).
  static bool on_pitch(Vector2D p);
  /// Applies a script (see the file comment); stops at the first error.
  Status apply_script(const std::string& text, const std::string& source = "<script>");

  const Snapshot& current() const { return current_; }
  int cursor() const { return cursor_; }  ///< -1 when the table is empty
  int rows() const { return static_cast<int>(rows_.size()); }
  const Snapshot& row(int i) const { return rows_[static_cast<size_t>(i)]; }
  const std::vector<Snapshot>& all_rows() const { return rows_; }
  const PairTable& pairs() const { return pairs_; }
  int undo_depth() const { return static_cast<int>(history_.size()); }
  /// The table (standard columns) of the current rows.
  SnapshotTable table() const;

 private:
  struct State {
    std::vector<Snapshot> rows;
    Snapshot current;
    int cursor;
  };
  void push();
  std::vector<Snapshot> rows_;
  Snapshot current_;
  int cursor_ = -1;
  PairTable pairs_{};
  std::vector<State> history_;
};

}  // namespace fs::learn

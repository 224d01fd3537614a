#pragma once
/// @file
/// Session: fs_edit's window-mode state and input handling, without any window. The app feeds it mouse events
/// (field coordinates, metres) and key codes and draws what it reports; every edit goes through the same
/// learn::SnapshotEditor operations as the scripted mode.
///  - Mouse: a press on the ball or a player grabs it (hit_test: the object whose hit circle holds the point,
///    the nearest one relative to its radius), moves follow the pointer (kept on the pitch), the release
///    commits one SnapshotEditor move (one undo step). While dragging, shown() has the object at the pointer.
///  - Keys: key_map.h. Quit is refused while there are unsaved changes (rows not saved, or a current snapshot
///    edited and not added/replaced) until repeated with Q; a forced quit or a closed window autosaves first.
///  - Autosave: after `autosave_every_edits` edits, or `autosave_after_s` seconds after the first edit not yet
///    autosaved, the rows go to the Document's autosave side file (tick()).
///  - Recording: every edit that succeeds is also kept as a line of the scripted mode's language (drag release:
///    `ball X Y` / `move UNUM X Y` with the exact coordinates; keys: `add`, `replace`, `delete`, `step -1|1`,
///    `mirror`, `snap`, `undo`), so `fs_edit --data FILE --script` on the opened rows replays the session.

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "fs/common/result.h"
#include "fs/edit/document.h"
#include "fs/edit/key_map.h"
#include "fs/learn/snapshot_editor.h"

namespace fs::edit {

struct SessionOptions {
  int autosave_every_edits = 10;   ///< > 0
  double autosave_after_s = 30.0;  ///< > 0
  double player_hit_radius_m = 1.6;
  double ball_hit_radius_m = 1.2;
};

/// What a point hits: nothing, the ball, or player `unum`.
struct Hit {
  enum Kind { kNone, kBall, kPlayer } kind = kNone;
  int unum = 0;
  bool operator==(const Hit&) const = default;
};

class Session {
 public:
  using Clock = std::chrono::steady_clock;

  /// A session over an opened document; error when its table cannot be edited or the options are invalid.
  static Result<Session> create(Document document, SessionOptions options = {});

  Hit hit_test(Vector2D p) const;
  void mouse_down(Vector2D p);
  void mouse_move(Vector2D p);
  void mouse_up(Vector2D p, Clock::time_point now = Clock::now());
  const Hit& dragging() const { return drag_; }

  /// Runs the command bound to `key` (none: ignored, returns false).
  bool key(int key, Clock::time_point now = Clock::now());
  void run(Command c, Clock::time_point now = Clock::now());
  /// Autosaves when due; call regularly (the app does, every frame).
  void tick(Clock::time_point now = Clock::now());
  /// The window was closed: autosave unsaved rows and quit.
  void window_closed();

  /// The current snapshot with a dragged object at the pointer.
  learn::Snapshot shown() const;
  const learn::SnapshotEditor& editor() const { return editor_; }
  const Document& document() const { return document_; }
  /// The rows differ from the saved file.
  bool dirty() const;
  /// The current snapshot differs from the cursor row (or there is no row): add or replace stores it.
  bool unstored() const;
  bool quit() const { return quit_; }
  bool help_shown() const { return help_; }
  bool preview_shown() const { return preview_; }
  const std::string& message() const { return message_; }
  int autosaves() const { return autosaves_; }
  /// Counts changes of the rows (not of the current snapshot): the Delaunay preview rebuilds on a change.
  int rows_revision() const { return rows_revision_; }
  /// The session's edits as script lines, in order (see the file comment).
  const std::vector<std::string>& recorded() const { return recorded_; }
  /// A number as the script reads it back to the same double (shortest round-trip form).
  static std::string script_number(double v);

 private:
  Session(Document d, learn::SnapshotEditor e, SessionOptions o);
  void edited(Clock::time_point now);
  void set(const Status& st, const std::string& ok_message, Clock::time_point now);
  bool autosave_now(const std::string& why);

  Document document_;
  learn::SnapshotEditor editor_;
  SessionOptions options_;
  Hit drag_;
  Vector2D drag_offset_, drag_pos_;
  bool quit_ = false, help_ = false, preview_ = true, quit_warned_ = false;
  std::string message_;
  int edits_since_autosave_ = 0, autosaves_ = 0, rows_revision_ = 0;
  std::optional<Clock::time_point> first_unsaved_edit_;
  std::vector<std::string> recorded_;
};

}  // namespace fs::edit

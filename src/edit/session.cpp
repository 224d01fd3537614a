#include "fs/edit/session.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace fs::edit {

Result<Session> Session::create(Document document, SessionOptions options) {
  if (options.autosave_every_edits <= 0 || !(options.autosave_after_s > 0))
    return Error{"autosave: every N edits needs N > 0 and the delay must be > 0 s"};
  auto ed = learn::SnapshotEditor::create(document.table(), document.pairs());
  if (!ed) return ed.error();
  return Session(std::move(document), std::move(*ed), options);
}

Session::Session(Document d, learn::SnapshotEditor e, SessionOptions o)
    : document_(std::move(d)), editor_(std::move(e)), options_(o) {
  message_ = document_.notes().empty() ? "h: help" : document_.notes().back();
}

Hit Session::hit_test(Vector2D p) const {
  const learn::Snapshot s = shown();
  Hit best;
  double best_ratio = 1.0;  // distance / hit radius; must be <= 1
  auto consider = [&](Vector2D at, double radius, Hit h) {
    const double r = (at - p).length() / radius;
    if (r <= best_ratio) best_ratio = r, best = h;
  };
  for (int u = learn::kNumAgents; u >= 1; --u) consider(s.players[u - 1], options_.player_hit_radius_m, {Hit::kPlayer, u});
  consider(s.ball, options_.ball_hit_radius_m, {Hit::kBall, 0});  // last: wins ties
  return best;
}

void Session::mouse_down(Vector2D p) {
  drag_ = hit_test(p);
  if (drag_.kind == Hit::kNone) return;
  const learn::Snapshot& s = editor_.current();
  drag_pos_ = drag_.kind == Hit::kBall ? s.ball : s.players[drag_.unum - 1];
  drag_offset_ = drag_pos_ - p;  // the object keeps its place under the pointer
}

void Session::mouse_move(Vector2D p) {
  if (drag_.kind == Hit::kNone) return;
  const Vector2D q = p + drag_offset_;
  drag_pos_ = {std::clamp(q.x, -57.5, 57.5), std::clamp(q.y, -39.0, 39.0)};
}

void Session::mouse_up(Vector2D p, Clock::time_point now) {
  if (drag_.kind == Hit::kNone) return;
  mouse_move(p);
  const Hit h = drag_;
  drag_ = {};
  const learn::Snapshot& s = editor_.current();
  const Vector2D from = h.kind == Hit::kBall ? s.ball : s.players[h.unum - 1];
  if (from == drag_pos_) return;  // a click, not a drag
  const Status st = h.kind == Hit::kBall ? editor_.set_ball(drag_pos_) : editor_.move(h.unum, drag_pos_);
  if (st)
    recorded_.push_back((h.kind == Hit::kBall ? std::string("ball ") : "move " + std::to_string(h.unum) + " ") +
                        script_number(drag_pos_.x) + " " + script_number(drag_pos_.y));
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s to (%.1f, %.1f)",
                h.kind == Hit::kBall ? "ball" : ("player " + std::to_string(h.unum)).c_str(), drag_pos_.x, drag_pos_.y);
  set(st, buf, now);
}

learn::Snapshot Session::shown() const {
  learn::Snapshot s = editor_.current();
  if (drag_.kind == Hit::kBall) s.ball = drag_pos_;
  if (drag_.kind == Hit::kPlayer) s.players[drag_.unum - 1] = drag_pos_;
  return s;
}

bool Session::dirty() const {
  const learn::SnapshotTable& saved = document_.saved_table();
  const auto& rows = editor_.all_rows();
  if (saved.rows() != static_cast<int>(rows.size())) return true;
  // saved_table() has the file's columns; compare the standard ones
  for (int r = 0; r < saved.rows(); ++r) {
    if (saved.at(r, saved.column("ball_x")) != rows[r].ball.x || saved.at(r, saved.column("ball_y")) != rows[r].ball.y)
      return true;
    for (int u = 1; u <= learn::kNumAgents; ++u)
      if (saved.at(r, saved.column(learn::agent_column(u, 'x'))) != rows[r].players[u - 1].x ||
          saved.at(r, saved.column(learn::agent_column(u, 'y'))) != rows[r].players[u - 1].y)
        return true;
  }
  return false;
}

bool Session::unstored() const {
  return editor_.cursor() < 0 ? editor_.undo_depth() > 0 : !(editor_.current() == editor_.row(editor_.cursor()));
}

void Session::edited(Clock::time_point now) {
  ++edits_since_autosave_;
  if (!first_unsaved_edit_) first_unsaved_edit_ = now;
  quit_warned_ = false;
}

void Session::set(const Status& st, const std::string& ok_message, Clock::time_point now) {
  if (!st) {
    message_ = st.error().message;
    return;
  }
  message_ = ok_message;
  edited(now);
  tick(now);
}

bool Session::key(int code, Clock::time_point now) {
  const auto c = command_for_key(code);
  if (!c) return false;
  run(*c, now);
  return true;
}

std::string Session::script_number(double v) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, end) : std::to_string(v);
}

void Session::run(Command c, Clock::time_point now) {
  const int undo_before = editor_.undo_depth();
  const int rows_before = editor_.rows();
  const auto rows_were = editor_.all_rows();
  const std::string row_text = "row " + std::to_string(editor_.cursor() + 1) + "/" + std::to_string(editor_.rows());
  switch (c) {
    case Command::kAdd: editor_.add(); set(ok_status(), "added row " + std::to_string(editor_.rows()), now); break;
    case Command::kReplace: set(editor_.replace(), "replaced " + row_text, now); break;
    case Command::kDelete: set(editor_.remove(), "deleted " + row_text, now); break;
    case Command::kPrev:
    case Command::kNext: {
      const Status st = editor_.step(c == Command::kPrev ? -1 : 1);
      message_ = st ? "row " + std::to_string(editor_.cursor() + 1) + "/" + std::to_string(editor_.rows()) : st.error().message;
      break;
    }
    case Command::kMirror: editor_.mirror(); set(ok_status(), "mirrored", now); break;
    case Command::kSnap: set(editor_.snap(), "snapped to the field", now); break;
    case Command::kUndo: set(editor_.undo(), "undone", now); break;
    case Command::kSave:
    case Command::kForceSave: {
      const Status st = document_.save(editor_.table(), c == Command::kForceSave);
      if (st) {
        message_ = "saved " + std::to_string(editor_.rows()) + " rows to " +
                   std::filesystem::path(document_.save_path()).filename().string();
        edits_since_autosave_ = 0;
        first_unsaved_edit_.reset();
      } else {
        message_ = st.error().message + (document_.changed_on_disk() ? " (S overwrites it)" : "");
      }
      break;
    }
    case Command::kTogglePreview: preview_ = !preview_; break;
    case Command::kToggleHelp: help_ = !help_; break;
    case Command::kQuit:
      if ((dirty() || unstored()) && !quit_warned_) {
        quit_warned_ = true;
        message_ = std::string("unsaved changes") + (dirty() ? "" : " (snapshot not added/replaced)") +
                   ": s saves, Q quits anyway (rows kept in the autosave file)";
        break;
      }
      [[fallthrough]];
    case Command::kForceQuit:
      if (dirty()) autosave_now("quit");
      quit_ = true;
      break;
  }
  if (editor_.rows() != rows_before || editor_.all_rows() != rows_were) ++rows_revision_;
  // an editing command that took effect changed the undo stack (pushed a step, or popped one)
  if (editor_.undo_depth() != undo_before) {
    switch (c) {
      case Command::kAdd: recorded_.push_back("add"); break;
      case Command::kReplace: recorded_.push_back("replace"); break;
      case Command::kDelete: recorded_.push_back("delete"); break;
      case Command::kPrev: recorded_.push_back("step -1"); break;
      case Command::kNext: recorded_.push_back("step 1"); break;
      case Command::kMirror: recorded_.push_back("mirror"); break;
      case Command::kSnap: recorded_.push_back("snap"); break;
      case Command::kUndo: recorded_.push_back("undo"); break;
      default: break;
    }
  }
}

bool Session::autosave_now(const std::string& why) {
  const Status st = document_.autosave(editor_.table());
  if (!st) {
    message_ = "autosave failed: " + st.error().message;
    return false;
  }
  ++autosaves_;
  edits_since_autosave_ = 0;
  first_unsaved_edit_.reset();
  message_ = (why.empty() ? std::string("autosaved to ") : why + ": rows kept in ") + document_.autosave_path();
  return true;
}

void Session::tick(Clock::time_point now) {
  if (!first_unsaved_edit_ || !dirty()) return;
  const double waited = std::chrono::duration<double>(now - *first_unsaved_edit_).count();
  if (edits_since_autosave_ >= options_.autosave_every_edits || waited >= options_.autosave_after_s) {
    const std::string keep = message_;
    if (autosave_now("")) message_ = keep + "; autosaved";
  }
}

void Session::window_closed() {
  if (dirty()) autosave_now("window closed");
  quit_ = true;
}

}  // namespace fs::edit

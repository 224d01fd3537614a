#include "fs/learn/snapshot_editor.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace fs::learn {
namespace {

std::string fmt(Vector2D p) {
  std::ostringstream os;
  os << "(" << p.x << ", " << p.y << ")";
  return os.str();
}

}  // namespace

bool SnapshotEditor::on_pitch(Vector2D p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::abs(p.x) <= 57.5 && std::abs(p.y) <= 39.0;
}

PairTable SnapshotEditor::project_pairs() { return {1, 3, 2, 5, 4, 7, 6, 9, 8, 11, 10}; }

Result<SnapshotEditor> SnapshotEditor::create(const SnapshotTable& table, PairTable pairs) {
  SnapshotEditor e;
  e.pairs_ = pairs;
  if (table.rows() > 0 && !table.has_standard_columns())
    return Error{"snapshot table lacks the standard columns ball_x,ball_y,p1_x,...,p11_y"};
  for (int r = 0; r < table.rows(); ++r) {
    Snapshot s;
    s.ball = {table.at(r, table.column("ball_x")), table.at(r, table.column("ball_y"))};
    for (int u = 1; u <= kNumAgents; ++u)
      s.players[u - 1] = {table.at(r, table.column(agent_column(u, 'x'))), table.at(r, table.column(agent_column(u, 'y')))};
    e.rows_.push_back(s);
  }
  if (!e.rows_.empty()) {
    e.cursor_ = 0;
    e.current_ = e.rows_[0];
  } else {
    // a plain 4-4-2 to start from
    const double xs[] = {-50, -33, -33, -30, -30, -15, -12, -10, -10, -2, -2};
    const double ys[] = {0, -7, 7, -22, 22, 0, 0, -24, 24, -8, 8};
    for (int i = 0; i < kNumAgents; ++i) e.current_.players[i] = {xs[i], ys[i]};
  }
  return e;
}

void SnapshotEditor::push() { history_.push_back({rows_, current_, cursor_}); }

Status SnapshotEditor::set_ball(Vector2D p) {
  if (!on_pitch(p)) return Error{"ball " + fmt(p) + " is off the pitch (|x| <= 57.5, |y| <= 39)"};
  push();
  current_.ball = p;
  return ok_status();
}

Status SnapshotEditor::move(int unum, Vector2D p) {
  if (unum < 1 || unum > kNumAgents) return Error{"player " + std::to_string(unum) + " is not in 1..11"};
  if (!on_pitch(p)) return Error{"player position " + fmt(p) + " is off the pitch (|x| <= 57.5, |y| <= 39)"};
  push();
  current_.players[unum - 1] = p;
  return ok_status();
}

void SnapshotEditor::add() {
  push();
  rows_.push_back(current_);
  cursor_ = rows() - 1;
}

Status SnapshotEditor::replace() {
  if (cursor_ < 0) return Error{"replace: no snapshot selected (the table is empty; use add)"};
  push();
  rows_[static_cast<size_t>(cursor_)] = current_;
  return ok_status();
}

Status SnapshotEditor::remove() {
  if (cursor_ < 0) return Error{"delete: no snapshot selected"};
  push();
  rows_.erase(rows_.begin() + cursor_);
  if (cursor_ >= rows()) cursor_ = rows() - 1;
  if (cursor_ >= 0) current_ = rows_[static_cast<size_t>(cursor_)];
  return ok_status();
}

Status SnapshotEditor::select(int row) {
  if (row < 0 || row >= rows()) return Error{"select " + std::to_string(row) + ": rows are 0.." + std::to_string(rows() - 1)};
  push();
  cursor_ = row;
  current_ = rows_[static_cast<size_t>(row)];
  return ok_status();
}

Status SnapshotEditor::step(int n) {
  if (rows() == 0) return Error{"step: the table is empty"};
  const int r = std::clamp(cursor_ + n, 0, rows() - 1);
  return select(r);
}

void SnapshotEditor::mirror() {
  push();
  Snapshot m;
  m.ball = {current_.ball.x, -current_.ball.y};
  for (int u = 1; u <= kNumAgents; ++u) {
    const Vector2D p = current_.players[pairs_[u - 1] - 1];
    m.players[u - 1] = {p.x, -p.y};
  }
  current_ = m;
}

Status SnapshotEditor::snap(double grid) {
  if (!(grid >= 0.0) || !std::isfinite(grid)) return Error{"snap: grid " + std::to_string(grid) + " is not >= 0"};
  auto onto = [grid](Vector2D p) {
    p = {std::clamp(p.x, -52.5, 52.5), std::clamp(p.y, -34.0, 34.0)};
    if (grid > 0) p = {std::round(p.x / grid) * grid, std::round(p.y / grid) * grid};
    return p;
  };
  push();
  current_.ball = onto(current_.ball);
  for (Vector2D& p : current_.players) p = onto(p);
  return ok_status();
}

Status SnapshotEditor::undo() {
  if (history_.empty()) return Error{"undo: nothing to undo"};
  rows_ = std::move(history_.back().rows);
  current_ = history_.back().current;
  cursor_ = history_.back().cursor;
  history_.pop_back();
  return ok_status();
}

Status SnapshotEditor::apply_script(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (auto h = line.find('#'); h != std::string::npos) line.resize(h);
    std::istringstream ls(line);
    std::string op;
    if (!(ls >> op)) continue;
    const std::string where = source + ":" + std::to_string(n) + ": ";
    Status st = ok_status();
    double x = 0, y = 0;
    int i = 0;
    std::string rest;
    auto no_more = [&] { return !(ls >> rest); };
    if (op == "ball") {
      if (!(ls >> x >> y) || !no_more()) return Error{where + "expected 'ball X Y'"};
      st = set_ball({x, y});
    } else if (op == "move") {
      if (!(ls >> i >> x >> y) || !no_more()) return Error{where + "expected 'move UNUM X Y'"};
      st = move(i, {x, y});
    } else if (op == "step" || op == "select") {
      if (!(ls >> i) || !no_more()) return Error{where + "expected '" + op + " N'"};
      st = op == "step" ? step(i) : select(i);
    } else if (op == "snap") {
      double g = kSnapGrid;
      if (ls >> g) {
        if (!no_more()) return Error{where + "expected 'snap [GRID]'"};
      } else if (!ls.eof()) {
        return Error{where + "expected 'snap [GRID]'"};
      }
      st = snap(g);
    } else if (op == "add" || op == "replace" || op == "delete" || op == "mirror" || op == "undo") {
      if (!no_more()) return Error{where + "'" + op + "' takes no arguments"};
      if (op == "add") add();
      else if (op == "replace") st = replace();
      else if (op == "delete") st = remove();
      else if (op == "mirror") mirror();
      else st = undo();
    } else {
      return Error{where + "unknown operation '" + op + "' (ball, move, add, replace, delete, step, select, mirror, snap, undo)"};
    }
    if (!st) return Error{where + st.error().message};
  }
  return ok_status();
}

SnapshotTable SnapshotEditor::table() const {
  std::vector<std::string> cols{"ball_x", "ball_y"};
  for (int u = 1; u <= kNumAgents; ++u) {
    cols.push_back(agent_column(u, 'x'));
    cols.push_back(agent_column(u, 'y'));
  }
  SnapshotTable t(cols);
  for (const Snapshot& s : rows_) {
    std::vector<double> v{s.ball.x, s.ball.y};
    for (const Vector2D& p : s.players) {
      v.push_back(p.x);
      v.push_back(p.y);
    }
    t.add_row(v);
  }
  return t;
}

}  // namespace fs::learn

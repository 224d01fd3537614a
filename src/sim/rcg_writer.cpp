#include "fs/sim/rcg_writer.h"

#include <algorithm>

#include "atomic_file.h"
#include "fs/sim/engine.h"

namespace fs::sim {

using detail::append_g;
using detail::append_int;
using detail::quantize;

RcgWriter::RcgWriter() : file_(std::make_unique<detail::AtomicFile>()) { line_.reserve(8192); }
RcgWriter::RcgWriter(RcgWriter&&) noexcept = default;
RcgWriter& RcgWriter::operator=(RcgWriter&&) noexcept = default;
RcgWriter::~RcgWriter() = default;

Result<RcgWriter> RcgWriter::open(const std::string& path, const RcgHeader& h) {
  RcgWriter w;
  if (Status st = w.file_->open(path); !st.ok()) return st.error();
  w.file_->write("ULG6\n");
  for (const std::string* s : {&h.server_param, &h.player_param}) {
    if (s->empty()) continue;
    w.file_->write(*s);
    w.file_->write("\n");
  }
  for (const std::string& t : h.player_types) {
    w.file_->write(t);
    w.file_->write("\n");
  }
  return w;
}

void RcgWriter::format_show(const Engine& e, std::string& s) {
  constexpr double prec = 0.0001, dprec = 0.001;
  const auto& sp = e.server_param();
  s += "(show ";
  append_int(s, e.time());
  s += " ((b) ";
  const BallState& b = e.ball();
  for (double v : {b.pos.x, b.pos.y, b.vel.x, b.vel.y}) {
    append_g(s, quantize(v, prec));
    s += ' ';
  }
  s.back() = ')';
  for (const PlayerState& p : e.players()) {
    s += " ((";
    s += p.side == Side::Left ? 'l' : 'r';
    s += ' ';
    append_int(s, p.unum);
    s += ") ";
    append_int(s, p.type);
    s += ' ';
    if (p.last_state == 0) {
      s += '0';
    } else {
      char buf[16];
      const int n = std::snprintf(buf, sizeof buf, "0x%x", p.last_state);
      s.append(buf, static_cast<std::size_t>(n));
    }
    for (double v : {p.pos.x, p.pos.y, p.vel.x, p.vel.y}) {
      s += ' ';
      append_g(s, quantize(v, prec));
    }
    s += ' ';
    append_g(s, quantize(p.body, dprec));
    s += ' ';
    append_g(s, quantize(p.neck, dprec));
    if (p.enabled && p.arm.pointing()) {
      s += ' ';
      append_g(s, quantize(p.arm.target.x, prec));
      s += ' ';
      append_g(s, quantize(p.arm.target.y, prec));
    }
    s += p.view_quality == ViewQuality::High ? " (v h " : " (v l ";
    append_g(s, quantize(p.visible_angle(sp.visible_angle), dprec));
    s += ") (fp ";
    append_g(s, p.focus_dist);
    s += ' ';
    append_g(s, p.focus_dir);
    s += ") (s ";
    append_g(s, p.stamina);
    s += ' ';
    append_g(s, p.effort);
    s += ' ';
    append_g(s, p.recovery);
    s += ' ';
    append_g(s, p.capacity);
    s += ')';
    if (p.enabled && p.attention) {
      s += p.attention->first == Side::Left ? " (f l " : " (f r ";
      append_int(s, p.attention->second);
      s += ')';
    }
    s += " (c";
    const CommandCounters& c = p.count;
    for (int v : {c.kick, c.dash, c.turn, c.catch_, c.move, c.turn_neck, c.change_view, c.say, c.tackle, c.pointto,
                  c.attentionto, c.change_focus}) {
      s += ' ';
      append_int(s, v);
    }
    s += "))";
  }
  s += ')';
}

void RcgWriter::write_cycle(const Engine& e) {
  if (!file_->is_open()) return;
  const PlayMode pm = e.play_mode();
  if (pm == PlayMode::BeforeKickOff) return;
  if (pm == PlayMode::TimeOver) {
    if (wrote_final_) return;
    wrote_final_ = true;
  }
  std::string& s = line_;
  s.clear();
  if (pm != last_pm_) {
    last_pm_ = pm;
    s += "(playmode ";
    append_int(s, e.time());
    s += ' ';
    s += rcss::to_string(pm);
    s += ")\n";
  }
  if (e.score(Side::Left) != last_score_l_ || e.score(Side::Right) != last_score_r_ ||
      e.team_name(Side::Left) != last_team_l_ || e.team_name(Side::Right) != last_team_r_) {
    last_score_l_ = e.score(Side::Left);
    last_score_r_ = e.score(Side::Right);
    last_team_l_ = e.team_name(Side::Left);
    last_team_r_ = e.team_name(Side::Right);
    s += "(team ";
    append_int(s, e.time());
    s += ' ';
    s += last_team_l_.empty() ? "null" : last_team_l_;
    s += ' ';
    s += last_team_r_.empty() ? "null" : last_team_r_;
    s += ' ';
    append_int(s, last_score_l_);
    s += ' ';
    append_int(s, last_score_r_);
    s += ")\n";
  }
  format_show(e, s);
  s += '\n';
  file_->write(s);
}

void RcgWriter::write_msg(int time, int board, std::string_view text) {
  std::string s = "(msg " + std::to_string(time) + ' ' + std::to_string(board) + " \"";
  for (char c : text) s += (c == '"' || c == '\n') ? '\'' : c;
  s += "\")\n";
  file_->write(s);
}

Status RcgWriter::close(const Engine* e, std::string_view stamp) {
  if (!file_->is_open()) return ok_status();
  if (e && !stamp.empty()) {
    const std::string l = e->team_name(Side::Left).empty() ? "null" : e->team_name(Side::Left);
    const std::string r = e->team_name(Side::Right).empty() ? "null" : e->team_name(Side::Right);
    write_msg(e->time(), 1,
              "(result " + std::string(stamp) + ' ' + l + '_' + std::to_string(e->score(Side::Left)) + "-vs-" + r +
                  '_' + std::to_string(e->score(Side::Right)) + ')');
  }
  return file_->commit();
}

}  // namespace fs::sim

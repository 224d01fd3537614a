#include "fs/sim/trace_writer.h"

#include <charconv>

#include "atomic_file.h"
#include "fs/sim/engine.h"

namespace fs::sim {

namespace {
void append_fixed4(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 4);
  out.append(buf, r.ptr);
}
}  // namespace

TraceWriter::TraceWriter() : file_(std::make_unique<detail::AtomicFile>()) { line_.reserve(1024); }
TraceWriter::TraceWriter(TraceWriter&&) noexcept = default;
TraceWriter& TraceWriter::operator=(TraceWriter&&) noexcept = default;
TraceWriter::~TraceWriter() = default;

Result<TraceWriter> TraceWriter::open(const std::string& path) {
  TraceWriter w;
  if (Status st = w.file_->open(path); !st.ok()) return st.error();
  std::string h = "cycle,time,playmode,score_l,score_r,ball_x,ball_y";
  for (char side : {'l', 'r'})
    for (int u = 1; u <= kMaxPlayers; ++u)
      for (char c : {'x', 'y'}) {
        h += ',';
        h += side;
        h += std::to_string(u);
        h += '_';
        h += c;
      }
  h += '\n';
  w.file_->write(h);
  return w;
}

void TraceWriter::write(const Engine& e, long cycle) {
  if (!file_ || !file_->is_open()) return;
  std::string& s = line_;
  s.clear();
  detail::append_int(s, cycle);
  s += ',';
  detail::append_int(s, e.time());
  s += ',';
  s += rcss::to_string(e.play_mode());
  s += ',';
  detail::append_int(s, e.score(Side::Left));
  s += ',';
  detail::append_int(s, e.score(Side::Right));
  s += ',';
  append_fixed4(s, e.ball().pos.x);
  s += ',';
  append_fixed4(s, e.ball().pos.y);
  for (const PlayerState& p : e.players()) {
    s += ',';
    if (p.enabled) append_fixed4(s, p.pos.x);
    s += ',';
    if (p.enabled) append_fixed4(s, p.pos.y);
  }
  s += '\n';
  file_->write(s);
}

Status TraceWriter::close() { return file_ ? file_->commit() : ok_status(); }

}  // namespace fs::sim

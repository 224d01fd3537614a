// Stadium: the sensor messages, produced by fs::sim::Sensors (one definition of the visual and body model) and
// written with fs_rcss's formatters.
#include "fs/server/stadium.h"

#include <spdlog/spdlog.h>

#include "fs/rcss/types.h"

namespace fs::server {

using rcss::Side;

std::string Stadium::sense_body_message(int s) const {
  if (!engine_.find_player(side_of(s), unum_of(s))) return {};
  return sensors_.sense_body(engine_, side_of(s), unum_of(s)).to_string();
}

std::string Stadium::fullstate_message(int s) const {
  return sensors_.fullstate(engine_, side_of(s), unum_of(s)).to_string();
}

std::optional<std::string> Stadium::see_message(int s) {
  if (!engine_.find_player(side_of(s), unum_of(s))) return std::nullopt;
  sensors_.see(engine_, side_of(s), unum_of(s), see_);
  see_text_.clear();
  see_.append_to(see_text_);
  return see_text_;
}

std::string Stadium::see_global_message() const { return sensors_.see_global(engine_).to_string(); }

std::string Stadium::look_message() const {
  // `(ok look T ...)` carries the see_global objects (rcssserver coach.cpp look).
  std::string text = see_global_message();
  const std::string head = "(see_global ";
  if (text.compare(0, head.size(), head) == 0) text.replace(0, head.size(), "(ok look ");
  return text;
}

void Stadium::set_engine_synch_see(Side side, int unum, bool on) {
  if (Status st = engine_.set_synch_see(side, unum, on); !st)
    spdlog::warn("synch_see for {} {}: {}", rcss::side_char(side), unum, st.error().to_string());
}

}  // namespace fs::server

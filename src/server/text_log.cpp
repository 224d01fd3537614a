#include "fs/server/text_log.h"

#include <cstdio>

#include <spdlog/spdlog.h>

#include "fs/server/log_names.h"
#include "fs/sim/engine.h"

namespace fs::server {

TextLog::TextLog(const rcss::ServerParam& sp) : sp_(sp), path_(join_path(sp.text_log_dir, "incomplete.rcl")) {
  out_.open(path_, std::ios::out | std::ios::trunc);
  if (!out_) spdlog::error("cannot open the text log {}", path_);
}

TextLog::~TextLog() = default;

void TextLog::received(const sim::Engine& engine, std::string_view who, std::string_view text) {
  if (!out_) return;
  out_ << engine.time() << ',' << engine.stoppage_time() << "\tRecv " << who << ": " << text << '\n';
}

std::string TextLog::finish(const std::tm& start, std::string_view left, int gl, std::string_view right, int gr) {
  if (!out_.is_open()) return {};
  out_.close();
  const std::string final_path =
      join_path(sp_.text_log_dir, final_log_name(sp_.text_log_fixed, sp_.text_log_fixed_name, sp_.text_log_dated,
                                                 sp_.log_date_format, start, left, gl, right, gr, ".rcl"));
  if (std::rename(path_.c_str(), final_path.c_str()) != 0) {
    spdlog::error("cannot rename {} to {}", path_, final_path);
    return path_;
  }
  return final_path;
}

}  // namespace fs::server

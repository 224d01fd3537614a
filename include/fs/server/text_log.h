#pragma once
/// @file
/// The .rcl text log (server::text_logging): every message received from a client, one line each, in
/// rcssserver's form `TIME,STOPPAGE\tRecv TEAM_UNUM: MESSAGE` (coaches: `TEAM_Coach`). Written to
/// `text_log_dir/incomplete.rcl` and renamed by finish() like rcssserver's logs.

#include <ctime>
#include <fstream>
#include <string>
#include <string_view>

#include "fs/rcss/server_param.h"

namespace fs::sim { class Engine; }

namespace fs::server {

class TextLog {
 public:
  /// Opens `text_log_dir/incomplete.rcl`; a failure is logged and the log stays closed (the game still runs).
  explicit TextLog(const rcss::ServerParam& sp);
  ~TextLog();

  bool is_open() const { return out_.is_open(); }
  /// `who` is `TEAM_UNUM` or `TEAM_Coach`.
  void received(const sim::Engine& engine, std::string_view who, std::string_view text);
  /// Closes and renames to the final name (rcssserver's rules, see log_names.h); returns the final path.
  std::string finish(const std::tm& start, std::string_view left, int gl, std::string_view right, int gr);

 private:
  const rcss::ServerParam& sp_;
  std::string path_;
  std::ofstream out_;
};

}  // namespace fs::server

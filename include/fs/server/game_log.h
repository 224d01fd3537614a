#pragma once
/// @file
/// The .rcg game log (server::game_logging), version 6 text (ULG6): written through the engine's writer to
/// `game_log_dir/incomplete.rcg`, renamed at the end to rcssserver's final name (log_names.h).

#include <ctime>
#include <memory>
#include <string>
#include <string_view>

#include "fs/rcss/server_param.h"

namespace fs::sim {
class Engine;
struct RcgHeader;
}

namespace fs::server {

class GameLog {
 public:
  /// Opens `game_log_dir/incomplete.rcg` (+ `.csv` trace); failures are logged and leave the log closed.
  GameLog(const rcss::ServerParam& sp, const sim::Engine& engine, const sim::RcgHeader& header);
  ~GameLog();
  bool is_open() const;
  /// After every step.
  void write_cycle(const sim::Engine& engine);
  /// Final result line, close, rename. Returns the final path ("" if the log was not open).
  std::string finish(const sim::Engine& engine, const std::tm& start);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fs::server

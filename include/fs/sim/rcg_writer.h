#pragma once
/// @file
/// `.rcg` game log in rcssserver's text form, version 6 (ULG6; src/logger.cpp, src/serializermonitor.cpp),
/// replayable by rcssmonitor and soccerwindow2:
///   ULG6
///   (server_param ...) (player_param ...) (player_type ...) x N   -- one line each, as sent to players
///   per step outside before_kick_off: [(playmode T MODE)] [(team T L R SL SR)] (show T ((b) X Y VX VY) PLAYERS)
///   (msg T 1 "(result ...)")                                     -- on close, when a result text is given
/// Streamed to "<path>.part" and renamed on close() (or destruction).

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "fs/common/result.h"
#include "fs/rcss/play_mode.h"

namespace fs::sim {

class Engine;
namespace detail { class AtomicFile; }

/// The parameter lines written after `ULG6` (without trailing newline), e.g. from rcss's message formatters.
struct RcgHeader {
  std::string server_param;
  std::string player_param;
  std::vector<std::string> player_types;
};

class RcgWriter {
 public:
  static Result<RcgWriter> open(const std::string& path, const RcgHeader& header);
  RcgWriter(RcgWriter&&) noexcept;
  RcgWriter& operator=(RcgWriter&&) noexcept;
  ~RcgWriter();

  /// Logs the state after a step as rcssserver's Logger::writeGameLog does: nothing in before_kick_off, once in
  /// time_over, otherwise (playmode)/(team) lines when they changed and one (show) line.
  void write_cycle(const Engine& engine);
  /// `(msg T BOARD "TEXT")` (board 1 = MSG_BOARD); quotes in `text` are replaced by '.
  void write_msg(int time, int board, std::string_view text);
  /// Writes `(msg T 1 "(result STAMP L_SL-vs-R_SR)")` when `result_stamp` is non-empty, then commits the file.
  Status close(const Engine* engine = nullptr, std::string_view result_stamp = {});

  /// The (show ...) line for the engine's state, without newline (also used by the server for monitors).
  static void format_show(const Engine& engine, std::string& out);

 private:
  RcgWriter();
  std::unique_ptr<detail::AtomicFile> file_;
  std::string line_;
  rcss::PlayMode last_pm_ = rcss::PlayMode::Null;
  std::string last_team_l_, last_team_r_;
  int last_score_l_ = -1, last_score_r_ = -1;
  bool wrote_final_ = false;
};

}  // namespace fs::sim

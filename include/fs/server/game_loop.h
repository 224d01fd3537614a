#pragma once
/// @file
/// The timer loops that drive a Stadium (rcssserver src/stdtimer.cpp and src/synctimer.cpp), on a Boost.Asio
/// io_context that also delivers the datagrams.
///
/// Real-time mode: one simulation step every simulator_step ms (x slow_down_factor), sense_body right after it,
/// the see grid every send_step/4 ms (37.5 ms), synch_see and coach visuals once per cycle.
/// Synch mode: per cycle step -> sense_body (+fullstate) -> hear -> due sees -> see_global -> (think), then wait
/// until every client sent (done) -- at most 1250 ms (rcssserver doSendThink) -- and go on at once.
/// Synch auto mode holds cycle 0 first (hold_for_clients), so that a seeded game does not depend on when the
/// clients connected.

#include <chrono>

#include <boost/asio/io_context.hpp>

#include "fs/server/server_options.h"
#include "fs/server/stadium.h"

namespace fs::server {

/// Per-run figures (printed by fs_server at exit).
struct LoopSummary {
  long cycles = 0;              ///< simulation steps
  double wall_seconds = 0.0;
  double cycles_per_second() const { return wall_seconds > 0 ? cycles / wall_seconds : 0.0; }
};

class GameLoop {
 public:
  /// rcssserver's synch-mode think timeout (25 * 50 ms).
  static constexpr std::chrono::milliseconds kThinkTimeout{1250};

  GameLoop(boost::asio::io_context& io, Stadium& stadium, const ServerOptions& opt);

  /// Runs until the stadium is over or stop() was called; returns the summary.
  LoopSummary run();
  /// Asks the loop to return after the current step (safe from an Asio handler, e.g. a signal_set).
  void stop() { stop_ = true; }

 private:
  void run_synch();
  void hold_for_clients();
  void run_real_time();
  void cycle_sends();

  boost::asio::io_context& io_;
  Stadium& stadium_;
  const ServerOptions& opt_;
  bool stop_ = false;
  long cycles_ = 0;
  double virtual_ms_ = 0.0;     // simulated time since start, ms (synch: advances by simulator_step per cycle)
  double next_visual_ms_ = 0.0; // next tick of the see grid
};

}  // namespace fs::server

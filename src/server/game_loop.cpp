#include "fs/server/game_loop.h"

#include <algorithm>
#include <thread>

#include <boost/asio/steady_timer.hpp>

namespace fs::server {

using Clock = std::chrono::steady_clock;

GameLoop::GameLoop(boost::asio::io_context& io, Stadium& stadium, const ServerOptions& opt)
    : io_(io), stadium_(stadium), opt_(opt) {
  next_visual_ms_ = opt_.param.send_step * 0.25;
}

LoopSummary GameLoop::run() {
  const auto start = Clock::now();
  if (opt_.param.synch_mode) run_synch();
  else run_real_time();
  LoopSummary s;
  s.cycles = cycles_;
  s.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return s;
}

void GameLoop::cycle_sends() {
  stadium_.send_sense_body();
  // The see grid runs in simulated time: every send_step/4 ms that has passed since the last cycle is one tick.
  const double tick = opt_.param.send_step * 0.25;
  while (next_visual_ms_ <= virtual_ms_) {
    stadium_.send_visuals();
    next_visual_ms_ += tick;
  }
  stadium_.send_synch_visuals();
  stadium_.send_coach_visuals();
}

// rcssserver steps at T = 0 while the clients connect, so how many cycles (with their noise draws, sensor
// messages and the clients' answers) come before kick-off depends on when each client came. Here the first step
// waits until the 22 players are there and --expect-coaches online coaches are settled (Stadium::
// expected_clients_ready), and then until the clients have sent nothing for kSettle, so that the first commands
// a client sends after its init (synch_see, ear, clang) come before the first cycle as they do on rcssserver,
// whose T = 0 cycles are 50 ms apart. At most connect_wait cycles of pre_kick_off_sleep ms (rcssserver's wall
// time for the connect wait); clients are served meanwhile. From then on a synch game is the same for the same
// seed. If players are still missing at the end, the game kicks off at once, as after rcssserver's connect wait.
void GameLoop::hold_for_clients() {
  constexpr std::chrono::milliseconds kSettle{100};
  const auto limit = std::chrono::milliseconds(static_cast<long long>(opt_.param.connect_wait) *
                                               opt_.pre_kick_off_sleep_ms);
  if (!opt_.param.auto_mode || limit.count() <= 0) return;
  const auto until = Clock::now() + limit;
  auto last_activity = Clock::now();
  while (!stop_ && stadium_.alive() && Clock::now() < until) {
    const bool ready = stadium_.expected_clients_ready();
    if (ready && Clock::now() - last_activity >= kSettle) break;
    if (io_.run_one_until(ready ? std::min(until, last_activity + kSettle) : until) > 0)
      last_activity = Clock::now();
    io_.restart();
  }
  if (stadium_.connected_players() < 22) stadium_.end_connect_wait();
}

void GameLoop::run_synch() {
  hold_for_clients();
  const auto pre_sleep = std::chrono::milliseconds(opt_.pre_kick_off_sleep_ms);
  const auto spin = std::chrono::microseconds(opt_.synch_spin_us);
  while (stadium_.alive() && !stop_) {
    io_.poll();
    if (!stadium_.alive() || stop_) break;
    stadium_.simulation_step();
    ++cycles_;
    virtual_ms_ += opt_.param.simulator_step;
    if (!stadium_.alive()) break;
    cycle_sends();
    // rcssserver sleeps 50 ms per cycle while T == 0; we only do so while players are still missing, so
    // connect_wait keeps its meaning in auto mode while a full game reaches kick-off at full speed.
    if (pre_sleep.count() > 0 && stadium_.cycle() == 0 && stadium_.connected_players() < 22) {
      const auto until = Clock::now() + pre_sleep;
      while (Clock::now() < until && !stop_) io_.run_one_until(until);
      io_.restart();
    }
    stadium_.send_think();
    const auto deadline = Clock::now() + kThinkTimeout;
    auto last_activity = Clock::now();
    while (!stadium_.all_done() && !stop_ && stadium_.alive()) {
      // Drain whatever is ready (cheap), then block in epoll until the next datagram or the deadline.
      // --synch-spin > 0 polls that long after the last datagram before blocking (measured slower on 2 cores,
      // where the spinning takes the CPU the clients need; see docs/modules/server.md).
      const std::size_t n = io_.poll();
      io_.restart();
      const auto now = Clock::now();
      if (n > 0) {
        last_activity = now;
        continue;
      }
      if (now >= deadline) break;
      if (now - last_activity < spin) continue;
      io_.run_one_until(deadline);
      io_.restart();
      last_activity = Clock::now();
    }
    if (stadium_.all_done()) stadium_.cycle_completed();
    else if (!stop_ && stadium_.alive()) stadium_.think_timed_out();
  }
}

void GameLoop::run_real_time() {
  const double step_ms = double(opt_.param.simulator_step) * opt_.param.slow_down_factor;
  const double tick_ms = opt_.param.send_step * 0.25 * opt_.param.slow_down_factor;
  const auto start = Clock::now();
  auto at = [&](double ms) { return start + std::chrono::microseconds(static_cast<long long>(ms * 1000.0)); };
  double next_step = step_ms;
  double next_tick = tick_ms;
  while (stadium_.alive() && !stop_) {
    const auto until = at(std::min(next_step, next_tick));
    while (Clock::now() < until && !stop_ && stadium_.alive()) {
      io_.run_one_until(until);
      io_.restart();
    }
    if (stop_ || !stadium_.alive()) break;
    const double now_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    if (now_ms + 1e-6 >= next_step) {
      stadium_.simulation_step();
      ++cycles_;
      if (!stadium_.alive()) break;
      stadium_.send_sense_body();
      stadium_.send_synch_visuals();
      stadium_.send_coach_visuals();
      next_step += step_ms;
      // A slow step does not cause catch-up bursts (rcssserver StandardTimer resynchronises the same way).
      if (next_step < now_ms) next_step = now_ms + step_ms;
    }
    if (now_ms + 1e-6 >= next_tick) {
      stadium_.send_visuals();
      next_tick += tick_ms;
      if (next_tick < now_ms) next_tick = now_ms + tick_ms;
    }
  }
}

}  // namespace fs::server

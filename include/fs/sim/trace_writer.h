#pragma once
/// @file
/// Compact CSV trace of a match for the project's plots: one row per step,
/// `cycle,time,playmode,score_l,score_r,ball_x,ball_y,l1_x,l1_y,...,l11_x,l11_y,r1_x,r1_y,...,r11_y`
/// (global metres, 4 decimals; empty cells for players not on the field). Streamed to "<path>.part" and renamed
/// to `path` on close() (also from the destructor), so a reader never sees a half-written trace.

#include <memory>
#include <string>

#include "fs/common/result.h"

namespace fs::sim {

class Engine;
namespace detail { class AtomicFile; }

class TraceWriter {
 public:
  /// Creates the file and writes the header line.
  static Result<TraceWriter> open(const std::string& path);
  TraceWriter(TraceWriter&&) noexcept;
  TraceWriter& operator=(TraceWriter&&) noexcept;
  ~TraceWriter();

  /// Appends one row for the engine's current state; `cycle` is the caller's step counter.
  void write(const Engine& engine, long cycle);
  /// Flushes and renames to the final path. Further writes are ignored.
  Status close();

 private:
  TraceWriter();
  std::unique_ptr<detail::AtomicFile> file_;
  std::string line_;  // reused row buffer
};

}  // namespace fs::sim

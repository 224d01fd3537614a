#pragma once
/// @file
/// Smooth context switches in play on. Each context has its own nets, so at a switch (normal -> attack, ...)
/// every target can jump by metres in one cycle while the ball hardly moved. ContextBlend carries the
/// difference between the targets used last cycle and the new context's over and shrinks it linearly to 0 in
/// `cycles` cycles: the targets stay continuous through any chain of switches, and after `cycles` they are
/// exactly the new context's. Outside play on (set plays, kick-off) targets are passed through unchanged, and
/// the first play-on cycle after them starts from the new context's targets.

#include <optional>
#include <string>

#include "fs/agent/formation.h"

namespace fs::agent {

class ContextBlend {
 public:
  /// `cycles` <= 0 turns blending off.
  explicit ContextBlend(int cycles = 10) : cycles_(cycles) {}

  /// This cycle's targets: `targets` of `context` at `cycle`, plus what is left of the last switch's offset.
  Targets apply(int cycle, bool play_on, const std::string& context, Targets targets);

 private:
  int cycles_;
  std::string context_;
  std::optional<Targets> last_;
  Targets offset_{};
  int start_cycle_ = 0;
};

}  // namespace fs::agent

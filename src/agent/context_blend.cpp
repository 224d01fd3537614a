#include "fs/agent/context_blend.h"

namespace fs::agent {

Targets ContextBlend::apply(int cycle, bool play_on, const std::string& context, Targets targets) {
  if (cycles_ <= 0 || !play_on) {
    last_.reset();
    offset_ = {};
    context_ = context;
    return targets;
  }
  if (context != context_ && last_) {
    for (std::size_t i = 0; i < targets.size(); ++i) offset_[i] = (*last_)[i] - targets[i];
    start_cycle_ = cycle;
  }
  context_ = context;
  const int since = cycle - start_cycle_;
  if (since >= 0 && since < cycles_) {
    const double keep = 1.0 - static_cast<double>(since) / cycles_;
    for (std::size_t i = 0; i < targets.size(); ++i) targets[i] = targets[i] + offset_[i] * keep;
  }
  last_ = targets;
  return targets;
}

}  // namespace fs::agent

#include "fs/context/context_machine.h"

#include <algorithm>

namespace fs::context {

ContextMachine::ContextMachine(ContextConfig config) : config_(std::move(config)) {
  FS_DEMAND(!config_.contexts.empty());
  FS_DEMAND(config_.initial >= 0 && config_.initial < static_cast<int>(config_.contexts.size()));
  reset();
}

void ContextMachine::reset() {
  current_ = config_.initial;
  cycles_in_context_ = 0;
  changed_ = false;
  held_.assign(config_.transitions.size(), 0);
}

const Context& ContextMachine::update(const GameState& state) {
  changed_ = false;
  int chosen = -1;
  for (int t = 0; t < static_cast<int>(config_.transitions.size()); ++t) {
    const Transition& tr = config_.transitions[t];
    if (!tr.applies_from(current_) || !tr.when.holds(state)) {
      held_[t] = 0;
      continue;
    }
    ++held_[t];
    const bool ready =
        tr.immediate || (held_[t] >= tr.min_cycles && cycles_in_context_ >= config_.min_dwell_cycles);
    if (ready && (chosen < 0 || tr.priority > config_.transitions[chosen].priority)) chosen = t;
  }
  if (chosen < 0) {
    ++cycles_in_context_;
    return current();
  }
  const int from = current_;
  current_ = config_.transitions[chosen].to;
  cycles_in_context_ = 0;
  changed_ = true;
  std::fill(held_.begin(), held_.end(), 0);
  if (on_change_) on_change_(config_.contexts[from], config_.contexts[current_], config_.transitions[chosen]);
  return current();
}

}  // namespace fs::context

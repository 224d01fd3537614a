#include "fs/viz/game_log.h"

#include <algorithm>

namespace fs::viz {

std::optional<std::size_t> GameLog::frame_index_at(int cycle) const {
  if (frames.empty()) return std::nullopt;
  for (std::size_t i = 0; i < frames.size(); ++i)
    if (frames[i].cycle >= cycle) return i;
  return frames.size() - 1;
}

std::string GameLog::playmode_at(int cycle) const {
  std::string mode;
  for (const auto& pm : playmodes) {
    if (pm.cycle > cycle) break;
    mode = pm.mode;
  }
  return mode;
}

TeamChange GameLog::team_at(int cycle) const {
  TeamChange t;
  for (const auto& tc : teams) {
    if (tc.cycle > cycle) break;
    t = tc;
  }
  return t;
}

}  // namespace fs::viz

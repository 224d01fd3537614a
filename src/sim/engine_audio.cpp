// Hearing (rcssserver src/audio.cpp): players' says reach listeners within audio_cut_dist in the next cycle;
// per listener and team hear capacity (hear_max/hear_inc/hear_decay) limits them to one message per team and
// cycle; an attended player's message (attentionto) is taken first, otherwise a random one.
#include <algorithm>
#include <cmath>

#include "fs/sim/engine.h"

namespace fs::sim {

void Engine::hear(Side side, int unum, std::vector<HeardMessage>& out) {
  out.clear();
  if (!find_player(side, unum)) return;
  PlayerState& me = players_[index(side, unum)];
  const int my = index(side, unum);
  // self first
  for (const SayMessage& s : says_deliver_)
    if (s.speaker == my) out.push_back(HeardMessage{time_, std::nullopt, true, true, unum, 0.0, s.text});
  for (const auto& [from, text] : coach_deliver_)
    out.push_back(HeardMessage{time_, from, false, false, 0, 0.0, text});
  for (int team = 0; team < 2; ++team) {
    const bool mates = (team == 0) == (side == Side::Left);
    int& cap = mates ? me.hear_capacity_mate : me.hear_capacity_opp;
    const SayMessage* chosen = nullptr;
    int n = 0;
    for (const SayMessage& s : says_deliver_) {
      if (s.speaker == my || (s.speaker < kMaxPlayers) != (team == 0)) continue;
      if ((s.pos - me.pos).length() > sp_.audio_cut_dist) continue;
      const PlayerState& sp = players_[s.speaker];
      if (me.attention && me.attention->first == sp.side && me.attention->second == sp.unum) {
        chosen = &s;
        break;
      }
      // reservoir choice keeps the pick uniform without allocating
      ++n;
      if (static_cast<int>(rng_() % static_cast<unsigned>(n)) == 0) chosen = &s;
    }
    if (!chosen || cap < sp_.hear_decay) continue;
    cap -= sp_.hear_decay;
    const PlayerState& sp = players_[chosen->speaker];
    const double dir = normalize_deg((chosen->pos - me.pos).dir_deg() - me.body);
    out.push_back(HeardMessage{time_, std::nullopt, false, mates, sp.unum, dir, chosen->text});
  }
}

}  // namespace fs::sim

// Stadium: synch mode keeps the datagrams of a cycle's think phase and runs them in an order drawn from the seed
// (see Stadium::send_think).
#include <variant>

#include "fs/rcss/coach_command.h"
#include "fs/rcss/player_command.h"
#include "fs/server/stadium.h"

namespace fs::server {

void Stadium::keep(const ClientRef& ref, std::string_view bytes) {
  kept_.push_back(KeptDatagram{ref, std::string(bytes)});
  // (done) and (bye) count now, so that all_done() sees them; the rest runs in run_kept().
  const std::string_view text = datagram_text(bytes);
  auto ends_cycle = [](const auto& command) {
    return std::holds_alternative<rcss::DoneCommand>(command) || std::holds_alternative<rcss::ByeCommand>(command);
  };
  if (ref.kind == ClientRef::Kind::Player) {
    for (const rcss::ParsedCommand& c : rcss::parse_commands(text)) {
      if (!c.command.ok()) break;  // the rest of the datagram is not executed
      if (ends_cycle(*c.command)) players_[ref.index].done = true;
    }
  } else {
    for (const rcss::ParsedCoachCommand& c : rcss::parse_coach_commands(text)) {
      if (!c.command.ok()) break;
      if (ends_cycle(*c.command)) coaches_[ref.index].done = true;
    }
  }
}

void Stadium::run_kept() {
  keeping_ = false;
  if (kept_.empty()) return;
  // Clients 0..21 are the player slots, 22 and 23 the coaches; a Fisher-Yates shuffle spelled out (std::shuffle's
  // draws are the library's choice) keeps the order the same on every platform.
  std::array<int, 24> order{};
  for (int i = 0; i < 24; ++i) order[i] = i;
  for (int i = 23; i > 0; --i) std::swap(order[i], order[static_cast<int>(client_order_rng_() % (i + 1))]);
  const std::vector<KeptDatagram> kept = std::move(kept_);
  kept_.clear();
  for (int client : order) {
    for (const KeptDatagram& d : kept) {
      const bool player = d.ref.kind == ClientRef::Kind::Player;
      if ((player ? d.ref.index : 22 + d.ref.index) != client) continue;
      if (player && players_[d.ref.index].connected) on_player_datagram(d.ref.index, d.bytes);
      if (!player && coaches_[d.ref.index].connected) on_coach_datagram(d.ref.index, d.bytes);
    }
  }
}

}  // namespace fs::server

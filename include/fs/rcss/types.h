#pragma once
/// @file
/// Small enumerations shared by the rcssserver messages, with their wire spellings.

#include <optional>
#include <string_view>

#include "fs/rcss/play_mode.h"

namespace fs::rcss {

/// `narrow|normal|wide` in change_view / sense_body (view width 60/120/180 deg in synch_see, 45/90/180 otherwise).
enum class ViewWidth { Narrow, Normal, Wide };
/// `low|high` in change_view / sense_body.
enum class ViewQuality { Low, High };
/// Card shown to a player (sense_body `(foul (card ...))`, fullstate `y`/`r`).
enum class Card { None, Yellow, Red };

std::string_view to_string(ViewWidth w);
std::string_view to_string(ViewQuality q);
std::string_view to_string(Card c);
std::optional<ViewWidth> view_width_from_string(std::string_view s);
std::optional<ViewQuality> view_quality_from_string(std::string_view s);
std::optional<Card> card_from_string(std::string_view s);

/// Side letter: `l` / `r` (Neutral has none and prints as "n").
char side_char(Side s);
/// The other team (Neutral stays Neutral).
constexpr Side opposite(Side s) {
  return s == Side::Left ? Side::Right : s == Side::Right ? Side::Left : Side::Neutral;
}
/// `l` -> Left, `r` -> Right, anything else nullopt.
std::optional<Side> side_from_string(std::string_view s);

}  // namespace fs::rcss

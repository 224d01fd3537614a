#include "fs/rcss/types.h"

namespace fs::rcss {

std::string_view to_string(ViewWidth w) {
  switch (w) {
    case ViewWidth::Narrow: return "narrow";
    case ViewWidth::Normal: return "normal";
    case ViewWidth::Wide: return "wide";
  }
  return "normal";
}

std::string_view to_string(ViewQuality q) { return q == ViewQuality::Low ? "low" : "high"; }

std::string_view to_string(Card c) {
  switch (c) {
    case Card::None: return "none";
    case Card::Yellow: return "yellow";
    case Card::Red: return "red";
  }
  return "none";
}

std::optional<ViewWidth> view_width_from_string(std::string_view s) {
  if (s == "narrow") return ViewWidth::Narrow;
  if (s == "normal") return ViewWidth::Normal;
  if (s == "wide") return ViewWidth::Wide;
  return std::nullopt;
}

std::optional<ViewQuality> view_quality_from_string(std::string_view s) {
  if (s == "low") return ViewQuality::Low;
  if (s == "high") return ViewQuality::High;
  return std::nullopt;
}

std::optional<Card> card_from_string(std::string_view s) {
  if (s == "none") return Card::None;
  if (s == "yellow") return Card::Yellow;
  if (s == "red") return Card::Red;
  return std::nullopt;
}

char side_char(Side s) { return s == Side::Left ? 'l' : s == Side::Right ? 'r' : 'n'; }

std::optional<Side> side_from_string(std::string_view s) {
  if (s == "l") return Side::Left;
  if (s == "r") return Side::Right;
  return std::nullopt;
}

}  // namespace fs::rcss

#include "fs/rcss/field.h"

#include <algorithm>

namespace fs::rcss {

// Positions from rcssserver src/field.cpp (Field::addLandmarks); verified against captured see messages.
const std::array<Landmark, 55> kLandmarks = {{
    {"f c", {0.0, 0.0}},
    {"f c t", {0.0, -34.0}},
    {"f c b", {0.0, 34.0}},
    {"f l t", {-52.5, -34.0}},
    {"f l b", {-52.5, 34.0}},
    {"f r t", {52.5, -34.0}},
    {"f r b", {52.5, 34.0}},
    {"g l", {-52.5, 0.0}},
    {"g r", {52.5, 0.0}},
    {"f g l t", {-52.5, -7.01}},
    {"f g l b", {-52.5, 7.01}},
    {"f g r t", {52.5, -7.01}},
    {"f g r b", {52.5, 7.01}},
    {"f p l t", {-36.0, -20.16}},
    {"f p l c", {-36.0, 0.0}},
    {"f p l b", {-36.0, 20.16}},
    {"f p r t", {36.0, -20.16}},
    {"f p r c", {36.0, 0.0}},
    {"f p r b", {36.0, 20.16}},
    {"f t 0", {0.0, -39.0}},
    {"f t l 10", {-10.0, -39.0}},
    {"f t l 20", {-20.0, -39.0}},
    {"f t l 30", {-30.0, -39.0}},
    {"f t l 40", {-40.0, -39.0}},
    {"f t l 50", {-50.0, -39.0}},
    {"f t r 10", {10.0, -39.0}},
    {"f t r 20", {20.0, -39.0}},
    {"f t r 30", {30.0, -39.0}},
    {"f t r 40", {40.0, -39.0}},
    {"f t r 50", {50.0, -39.0}},
    {"f b 0", {0.0, 39.0}},
    {"f b l 10", {-10.0, 39.0}},
    {"f b l 20", {-20.0, 39.0}},
    {"f b l 30", {-30.0, 39.0}},
    {"f b l 40", {-40.0, 39.0}},
    {"f b l 50", {-50.0, 39.0}},
    {"f b r 10", {10.0, 39.0}},
    {"f b r 20", {20.0, 39.0}},
    {"f b r 30", {30.0, 39.0}},
    {"f b r 40", {40.0, 39.0}},
    {"f b r 50", {50.0, 39.0}},
    {"f l 0", {-57.5, 0.0}},
    {"f l t 10", {-57.5, -10.0}},
    {"f l t 20", {-57.5, -20.0}},
    {"f l t 30", {-57.5, -30.0}},
    {"f l b 10", {-57.5, 10.0}},
    {"f l b 20", {-57.5, 20.0}},
    {"f l b 30", {-57.5, 30.0}},
    {"f r 0", {57.5, 0.0}},
    {"f r t 10", {57.5, -10.0}},
    {"f r t 20", {57.5, -20.0}},
    {"f r t 30", {57.5, -30.0}},
    {"f r b 10", {57.5, 10.0}},
    {"f r b 20", {57.5, 20.0}},
    {"f r b 30", {57.5, 30.0}},
}};

std::optional<int> landmark_index(std::string_view name) {
  // Binary search over the names in lexicographic order (the see parser calls this for every flag).
  static const std::array<int, kLandmarks.size()> sorted = [] {
    std::array<int, kLandmarks.size()> idx{};
    for (int i = 0; i < static_cast<int>(idx.size()); ++i) idx[i] = i;
    std::sort(idx.begin(), idx.end(), [](int a, int b) { return kLandmarks[a].name < kLandmarks[b].name; });
    return idx;
  }();
  const auto it = std::lower_bound(sorted.begin(), sorted.end(), name,
                                   [](int i, std::string_view n) { return kLandmarks[i].name < n; });
  if (it == sorted.end() || kLandmarks[*it].name != name) return std::nullopt;
  return *it;
}

std::string_view line_name(LineId id) {
  switch (id) {
    case LineId::Left: return "l";
    case LineId::Right: return "r";
    case LineId::Top: return "t";
    case LineId::Bottom: return "b";
  }
  return "l";
}

std::optional<LineId> line_from_string(std::string_view s) {
  if (s == "l") return LineId::Left;
  if (s == "r") return LineId::Right;
  if (s == "t") return LineId::Top;
  if (s == "b") return LineId::Bottom;
  return std::nullopt;
}

}  // namespace fs::rcss

#include "fs/viz/overlay.h"

#include <algorithm>
#include <map>
#include <tuple>

#include "fs/viz/csv.h"
#include "fs/viz/file_io.h"

namespace fs::viz {
namespace {

constexpr const char* kColumns[] = {"cycle",     "side",      "unum",      "context", "target_x",
                                    "target_y",  "mark_side", "mark_unum", "leader"};

auto key(const OverlayRow& r) { return std::make_tuple(r.cycle, r.side, r.unum); }

}  // namespace

Status OverlayTable::add_csv(std::string_view text, std::string_view source) {
  std::vector<OverlayRow> added;
  CsvColumns col;
  auto check_header = [&]() -> Status {
    for (const char* need : kColumns)
      if (!col.count(need))
        return Error{std::string("overlay header lacks the column '") + need +
                     "' (expected cycle,side,unum,context,target_x,target_y,mark_side,mark_unum,leader)"};
    return ok_status();
  };
  auto add_row = [&](const std::vector<std::string>& c) -> Status {
    auto cell = [&](const char* name) -> const std::string& { return c[col[name]]; };
    OverlayRow r;
    auto cyc = parse_csv_int(cell("cycle"), "cycle");
    if (!cyc) return cyc.error();
    r.cycle = *cyc;
    const std::string& side = cell("side");
    if (side != "l" && side != "r") return Error{"side must be l or r, got '" + side + "'"};
    r.side = side[0];
    auto unum = parse_csv_int(cell("unum"), "unum");
    if (!unum) return unum.error();
    if (*unum < 1 || *unum > 11) return Error{"unum " + std::to_string(*unum) + " outside 1..11"};
    r.unum = *unum;
    r.context = cell("context");
    const std::string& tx = cell("target_x");
    const std::string& ty = cell("target_y");
    if (!tx.empty() || !ty.empty()) {
      auto x = parse_csv_double(tx, "target_x");
      if (!x) return x.error();
      auto y = parse_csv_double(ty, "target_y");
      if (!y) return y.error();
      r.target = Vector2D{*x, *y};
    }
    const std::string& ms = cell("mark_side");
    const std::string& mu = cell("mark_unum");
    if (!mu.empty()) {
      auto m = parse_csv_int(mu, "mark_unum");
      if (!m) return m.error();
      if (*m < 1 || *m > 11) return Error{"mark_unum " + std::to_string(*m) + " outside 1..11"};
      r.mark_unum = *m;
      if (ms.empty()) {
        r.mark_side = r.side == 'l' ? 'r' : 'l';  // one marks an opponent unless told otherwise
      } else if (ms == "l" || ms == "r") {
        r.mark_side = ms[0];
      } else {
        return Error{"mark_side must be l, r or empty, got '" + ms + "'"};
      }
    } else if (!ms.empty() && ms != "l" && ms != "r") {
      return Error{"mark_side must be l, r or empty, got '" + ms + "'"};
    }
    const std::string& ld = cell("leader");
    if (!ld.empty()) {
      auto l = parse_csv_int(ld, "leader");
      if (!l) return l.error();
      if (*l < 1 || *l > 11) return Error{"leader " + std::to_string(*l) + " outside 1..11"};
      r.leader = *l;
    }
    added.push_back(std::move(r));
    return ok_status();
  };
  if (auto st = read_csv_rows(text, col, check_header, add_row); !st)
    return Error{std::string(source) + ": " + st.error().message};
  if (col.empty()) return Error{std::string(source) + ": empty overlay file (no header)"};
  // Merge: stable sort keeps file order within a key, so the last row of a key wins.
  rows_.insert(rows_.end(), std::make_move_iterator(added.begin()), std::make_move_iterator(added.end()));
  std::stable_sort(rows_.begin(), rows_.end(), [](const auto& a, const auto& b) { return key(a) < key(b); });
  std::vector<OverlayRow> unique;
  unique.reserve(rows_.size());
  for (auto& r : rows_) {
    if (!unique.empty() && key(unique.back()) == key(r)) {
      unique.back() = std::move(r);
      ++replaced_;
    } else {
      unique.push_back(std::move(r));
    }
  }
  rows_ = std::move(unique);
  return ok_status();
}

Status OverlayTable::add_file(const std::filesystem::path& path) {
  auto text = read_text_file(path);
  if (!text) return text.error();
  return add_csv(*text, path.string());
}

std::vector<OverlayRow> OverlayTable::at_cycle(int cycle) const {
  auto lo = std::lower_bound(rows_.begin(), rows_.end(), cycle,
                             [](const OverlayRow& r, int c) { return r.cycle < c; });
  std::vector<OverlayRow> out;
  for (; lo != rows_.end() && lo->cycle == cycle; ++lo) out.push_back(*lo);
  return out;
}

}  // namespace fs::viz

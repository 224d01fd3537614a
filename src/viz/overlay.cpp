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
  std::size_t pos = 0;
  long line_no = 0;
  std::map<std::string, std::size_t> col;
  std::size_t n_cols = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (line.empty() || line == "\r") continue;
    const std::string where = std::string(source) + ": line " + std::to_string(line_no) + ": ";
    auto cells_r = split_csv_line(line);
    if (!cells_r) return Error{where + cells_r.error().message};
    const auto& c = *cells_r;
    if (col.empty()) {
      for (std::size_t i = 0; i < c.size(); ++i) col[c[i]] = i;
      for (const char* need : kColumns)
        if (!col.count(need))
          return Error{where + "overlay header lacks the column '" + need +
                       "' (expected cycle,side,unum,context,target_x,target_y,mark_side,mark_unum,leader)"};
      n_cols = c.size();
      continue;
    }
    if (c.size() != n_cols)
      return Error{where + "expected " + std::to_string(n_cols) + " cells, got " + std::to_string(c.size())};
    auto cell = [&](const char* name) -> const std::string& { return c[col[name]]; };
    OverlayRow r;
    auto cyc = parse_csv_int(cell("cycle"), "cycle");
    if (!cyc) return Error{where + cyc.error().message};
    r.cycle = *cyc;
    const std::string& side = cell("side");
    if (side != "l" && side != "r") return Error{where + "side must be l or r, got '" + side + "'"};
    r.side = side[0];
    auto unum = parse_csv_int(cell("unum"), "unum");
    if (!unum) return Error{where + unum.error().message};
    if (*unum < 1 || *unum > 11) return Error{where + "unum " + std::to_string(*unum) + " outside 1..11"};
    r.unum = *unum;
    r.context = cell("context");
    const std::string& tx = cell("target_x");
    const std::string& ty = cell("target_y");
    if (!tx.empty() || !ty.empty()) {
      auto x = parse_csv_double(tx, "target_x");
      if (!x) return Error{where + x.error().message};
      auto y = parse_csv_double(ty, "target_y");
      if (!y) return Error{where + y.error().message};
      r.target = Vector2D{*x, *y};
    }
    const std::string& ms = cell("mark_side");
    const std::string& mu = cell("mark_unum");
    if (!mu.empty()) {
      auto m = parse_csv_int(mu, "mark_unum");
      if (!m) return Error{where + m.error().message};
      if (*m < 1 || *m > 11) return Error{where + "mark_unum " + std::to_string(*m) + " outside 1..11"};
      r.mark_unum = *m;
      if (ms.empty()) {
        r.mark_side = r.side == 'l' ? 'r' : 'l';  // one marks an opponent unless told otherwise
      } else if (ms == "l" || ms == "r") {
        r.mark_side = ms[0];
      } else {
        return Error{where + "mark_side must be l, r or empty, got '" + ms + "'"};
      }
    } else if (!ms.empty() && ms != "l" && ms != "r") {
      return Error{where + "mark_side must be l, r or empty, got '" + ms + "'"};
    }
    const std::string& ld = cell("leader");
    if (!ld.empty()) {
      auto l = parse_csv_int(ld, "leader");
      if (!l) return Error{where + l.error().message};
      if (*l < 1 || *l > 11) return Error{where + "leader " + std::to_string(*l) + " outside 1..11"};
      r.leader = *l;
    }
    added.push_back(std::move(r));
  }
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

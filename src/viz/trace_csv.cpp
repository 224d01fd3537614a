#include "fs/viz/trace_csv.h"

#include <array>
#include <map>
#include <string>

#include "fs/viz/csv.h"
#include "fs/viz/file_io.h"
#include "fs/viz/rcg_parser.h"

namespace fs::viz {

Result<GameLog> parse_trace_csv(std::string_view text) {
  GameLog log;
  CsvColumns col;
  // Column index of x for (side, unum): [0] left, [1] right; y is looked up separately.
  std::array<std::array<long, 12>, 2> xcol{}, ycol{};
  for (auto& a : xcol) a.fill(-1);
  for (auto& a : ycol) a.fill(-1);
  auto check_header = [&]() -> Status {
    for (const char* need : {"cycle", "ball_x", "ball_y"})
      if (!col.count(need)) return Error{std::string("trace header lacks the column '") + need + "'"};
    for (int s = 0; s < 2; ++s)
      for (int u = 1; u <= 11; ++u) {
        const std::string p = std::string(1, s == 0 ? 'l' : 'r') + std::to_string(u);
        if (col.count(p + "_x") && col.count(p + "_y")) {
          xcol[s][u] = static_cast<long>(col[p + "_x"]);
          ycol[s][u] = static_cast<long>(col[p + "_y"]);
        }
      }
    return ok_status();
  };
  auto add_row = [&](const std::vector<std::string>& cells) -> Status {
    ShowFrame f;
    // Frames are keyed by game time, like .rcg show lines and overlay rows; `cycle` counts steps (stoppages too).
    const char* key = col.count("time") ? "time" : "cycle";
    auto cyc = parse_csv_int(cells[col[key]], key);
    if (!cyc) return cyc.error();
    f.cycle = *cyc;
    auto bx = parse_csv_double(cells[col["ball_x"]], "ball_x");
    if (!bx) return bx.error();
    auto by = parse_csv_double(cells[col["ball_y"]], "ball_y");
    if (!by) return by.error();
    f.ball.pos = {*bx, *by};
    for (int s = 0; s < 2; ++s)
      for (int u = 1; u <= 11; ++u) {
        if (xcol[s][u] < 0) continue;
        const std::string& cx = cells[static_cast<std::size_t>(xcol[s][u])];
        const std::string& cy = cells[static_cast<std::size_t>(ycol[s][u])];
        if (cx.empty() && cy.empty()) continue;
        const std::string name = std::string(1, s == 0 ? 'l' : 'r') + std::to_string(u);
        auto x = parse_csv_double(cx, name + "_x");
        if (!x) return x.error();
        auto y = parse_csv_double(cy, name + "_y");
        if (!y) return y.error();
        PlayerState p;
        p.side = s == 0 ? 'l' : 'r';
        p.unum = u;
        p.state = player_state::kStand;
        p.has_body = false;
        p.pos = {*x, *y};
        f.players.push_back(p);
      }
    if (col.count("playmode")) {
      const std::string& pm = cells[col["playmode"]];
      if (!pm.empty() && (log.playmodes.empty() || log.playmodes.back().mode != pm))
        log.playmodes.push_back({f.cycle, pm});
    }
    if (col.count("score_l") && col.count("score_r")) {
      auto sl = parse_csv_int(cells[col["score_l"]], "score_l");
      if (!sl) return sl.error();
      auto sr = parse_csv_int(cells[col["score_r"]], "score_r");
      if (!sr) return sr.error();
      if (log.teams.empty() || log.teams.back().score_l != *sl || log.teams.back().score_r != *sr)
        log.teams.push_back({f.cycle, "left", "right", *sl, *sr});
    }
    log.frames.push_back(std::move(f));
    return ok_status();
  };
  if (auto st = read_csv_rows(text, col, check_header, add_row); !st) return st.error();
  if (col.empty()) return Error{"empty trace: no header line"};
  return log;
}

Result<GameLog> load_game(const std::filesystem::path& path) {
  auto text = read_text_file(path);
  if (!text) return text.error();
  std::string_view t = *text;
  while (!t.empty() && (t.front() == ' ' || t.front() == '\n' || t.front() == '\r')) t.remove_prefix(1);
  auto log = t.substr(0, 3) == "ULG" ? RcgParser::parse(*text) : parse_trace_csv(*text);
  if (!log) return Error{path.string() + ": " + log.error().message};
  return log;
}

}  // namespace fs::viz

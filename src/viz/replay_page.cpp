#include "fs/viz/replay_page.h"

#include <cmath>

#include "fs/viz/viewer_assets.h"

namespace fs::viz {
namespace {

// Division by an exact power of ten gives the shortest decimal text (-34.096, not -34.096000000000004).
double round_to(double v, double unit) { return std::round(v / unit) / std::round(1.0 / unit); }

// Replaces the first `marker` in `text` by `value` (markers appear once in the template).
void fill(std::string& text, std::string_view marker, std::string_view value) {
  const auto at = text.find(marker);
  if (at != std::string::npos) text.replace(at, marker.size(), value);
}

// JSON text that is safe inside <script>: '<' only occurs in strings, where \u003c means the same.
std::string script_safe(const std::string& json) {
  std::string out;
  out.reserve(json.size() + 16);
  for (char c : json) {
    if (c == '<') out += "\\u003c";
    else out += c;
  }
  return out;
}

std::string html_escape(std::string_view s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace

nlohmann::json ReplayPage::game_json(const GameLog& log, const OverlayTable* overlay, std::string_view source) {
  using nlohmann::json;
  json frames = json::array();
  for (const auto& f : log.frames) {
    json players = json::array();
    for (const auto& p : f.players) {
      if (!p.enabled()) continue;
      players.push_back({p.side == 'l' ? 0 : 1, p.unum, round_to(p.pos.x, 1e-3), round_to(p.pos.y, 1e-3),
                         p.has_body ? json(round_to(p.body_deg, 0.1)) : json(nullptr), p.state, p.type});
    }
    frames.push_back({f.cycle, round_to(f.ball.pos.x, 1e-3), round_to(f.ball.pos.y, 1e-3), std::move(players)});
  }
  json playmodes = json::array(), teams = json::array(), messages = json::array();
  for (const auto& pm : log.playmodes) playmodes.push_back({pm.cycle, pm.mode});
  for (const auto& t : log.teams) teams.push_back({t.cycle, t.left, t.right, t.score_l, t.score_r});
  for (const auto& m : log.messages) messages.push_back({m.cycle, m.board, m.text});
  json ov = nullptr;
  if (overlay != nullptr && !overlay->empty()) {
    ov = json::object();
    auto opt = [](const auto& o) { return o ? json(*o) : json(nullptr); };
    for (const auto& r : overlay->rows()) {
      json row = {std::string(1, r.side), r.unum, r.context,
                  r.target ? json(round_to(r.target->x, 1e-3)) : json(nullptr),
                  r.target ? json(round_to(r.target->y, 1e-3)) : json(nullptr),
                  r.mark_side ? json(std::string(1, *r.mark_side)) : json(nullptr), opt(r.mark_unum),
                  opt(r.leader)};
      ov[std::to_string(r.cycle)].push_back(std::move(row));
    }
  }
  return {{"format", "fs_view/1"}, {"source", std::string(source)}, {"version", log.version},
          {"frames", std::move(frames)}, {"playmodes", std::move(playmodes)}, {"teams", std::move(teams)},
          {"messages", std::move(messages)}, {"overlay", std::move(ov)}};
}

std::string ReplayPage::html(const nlohmann::json& game, std::string_view title) {
  std::string page(assets::kViewerHtml);
  fill(page, "<title>fs_view</title>", "<title>fs_view: " + html_escape(title) + "</title>");
  fill(page, "/*@FS_VIEWER_CSS@*/", assets::kViewerCss);
  fill(page, "/*@FS_VIEWER_JS@*/", assets::kViewerJs);
  // dump() with error_handler_t::replace: team names or messages with invalid UTF-8 must not abort the export.
  fill(page, "@FS_GAME_JSON@", script_safe(game.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)));
  return page;
}

}  // namespace fs::viz

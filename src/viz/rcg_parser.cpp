// The viewer's GameLog from fs::rcss's .rcg reader.
#include "fs/viz/rcg_parser.h"

#include <string>
#include <utility>

#include "fs/rcss/rcg_reader.h"
#include "fs/rcss/types.h"

namespace fs::viz {
namespace {

PlayerState to_player(const rcss::RcgPlayer& r) {
  PlayerState p;
  p.side = rcss::side_char(r.side);
  p.unum = r.unum;
  p.type = r.type;
  p.state = r.state;
  p.pos = r.pos;
  p.vel = r.vel;
  p.body_deg = r.body;
  p.neck_deg = r.neck;
  p.point = r.point;
  p.view_width_deg = r.view_angle;
  p.view_high = r.high_quality;
  p.stamina = r.stamina;
  if (r.focus) {
    p.focus_side = rcss::side_char(r.focus->side);
    p.focus_unum = r.focus->unum;
  }
  return p;
}

ShowFrame to_frame(const rcss::RcgShow& s) {
  ShowFrame f;
  f.cycle = s.time;
  f.ball = {s.ball_pos, s.ball_vel};
  f.players.reserve(s.players.size());
  for (const rcss::RcgPlayer& p : s.players) f.players.push_back(to_player(p));
  return f;
}

GameLog to_game_log(const rcss::RcgLog& r) {
  GameLog log;
  log.version = r.version;
  log.frames.reserve(r.shows.size());
  for (const rcss::RcgShow& s : r.shows) log.frames.push_back(to_frame(s));
  for (const auto& [t, m] : r.play_modes) log.playmodes.push_back({t, std::string(rcss::to_string(m))});
  auto name = [](const std::string& n) { return n.empty() ? std::string("null") : n; };
  for (const rcss::RcgTeams& t : r.teams) log.teams.push_back({t.time, name(t.left), name(t.right), t.score_l, t.score_r});
  for (const rcss::RcgMessage& m : r.messages) log.messages.push_back({m.time, m.board, m.text});
  // The parameter lines carry nothing the viewer uses.
  log.skipped_lines = r.skipped_lines + (r.server_param.empty() ? 0 : 1) + (r.player_param.empty() ? 0 : 1) +
                      static_cast<long>(r.player_types.size());
  return log;
}

}  // namespace

Result<GameLog> RcgParser::parse(std::string_view text) {
  auto log = rcss::parse_rcg(text);
  if (!log) return log.error();
  return to_game_log(*log);
}

Result<ShowFrame> RcgParser::parse_show_line(std::string_view line) {
  auto show = rcss::parse_rcg_show(line);
  if (!show) return show.error();
  return to_frame(*show);
}

Result<GameLog> load_rcg(const std::filesystem::path& path) {
  auto log = rcss::read_rcg_file(path.string());
  if (!log) return log.error();
  return to_game_log(*log);
}

}  // namespace fs::viz

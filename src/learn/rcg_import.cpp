#include "fs/learn/rcg_import.h"

#include <cstdio>
#include <limits>
#include <sstream>

namespace fs::learn {

Status RcgImportOptions::validate() const {
  if (team.empty()) return Error{"RcgImportOptions.team: empty (expected l, r or a team name)"};
  if (play_modes.empty()) return Error{"RcgImportOptions.play_modes: empty (expected at least one play mode)"};
  if (every < 1) return Error{"RcgImportOptions.every = " + std::to_string(every) + ": must be >= 1"};
  return ok_status();
}

Result<std::vector<rcss::PlayMode>> parse_play_modes(const std::string& list) {
  std::vector<rcss::PlayMode> out;
  std::stringstream ss(list);
  std::string name;
  while (std::getline(ss, name, ',')) {
    if (name.empty()) continue;
    auto m = rcss::play_mode_from_string(name);
    if (!m) return Error{"unknown play mode '" + name + "' (expected rcssserver names such as play_on, kick_in_l)"};
    out.push_back(*m);
  }
  if (out.empty()) return Error{"no play mode given in '" + list + "'"};
  return out;
}

Result<SnapshotTable> import_rcg(const rcss::RcgLog& log, const RcgImportOptions& o, RcgImportSummary* summary) {
  if (auto st = o.validate(); !st) return st.error();
  RcgImportSummary s;
  if (o.team == "l" || (o.team != "r" && o.team == log.team_l)) {
    s.side = rcss::Side::Left;
    s.team = log.team_l;
  } else if (o.team == "r" || o.team == log.team_r) {
    s.side = rcss::Side::Right;
    s.team = log.team_r;
  } else {
    return Error{"team '" + o.team + "' is not in the log (left '" + log.team_l + "', right '" + log.team_r + "')"};
  }
  s.mirrored = o.mirror && s.side == rcss::Side::Right;
  const double k = s.mirrored ? -1.0 : 1.0;
  std::vector<std::string> cols{"ball_x", "ball_y"};
  for (int u = 1; u <= kNumAgents; ++u) {
    cols.push_back(agent_column(u, 'x'));
    cols.push_back(agent_column(u, 'y'));
  }
  cols.push_back("time");
  SnapshotTable t(cols);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> row(cols.size()), data;  // rows appended at once at the end
  int n = 0;
  s.shows = static_cast<int>(log.shows.size());
  for (const rcss::RcgShow& show : log.shows) {
    bool wanted = false;
    for (auto m : o.play_modes) wanted = wanted || m == show.play_mode;
    if (!wanted) continue;
    if (s.matched++ % o.every != 0) continue;
    std::fill(row.begin(), row.end(), nan);
    row[0] = k * show.ball_pos.x + 0.0;  // + 0.0: no "-0" in the CSV
    row[1] = k * show.ball_pos.y + 0.0;
    for (const rcss::RcgPlayer& p : show.players) {
      if (p.side != s.side || p.unum < 1 || p.unum > kNumAgents || p.state == 0) continue;
      row[2 * p.unum] = k * p.pos.x + 0.0;
      row[2 * p.unum + 1] = k * p.pos.y + 0.0;
    }
    row.back() = show.time;
    for (int i = 2; i < 2 + 2 * kNumAgents; i += 2) s.missing_players += SnapshotTable::missing(row[i]) ? 1 : 0;
    data.insert(data.end(), row.begin(), row.end());
    ++n;
  }
  t.add_rows(data, n);
  s.rows = t.rows();
  if (summary) *summary = s;
  if (t.rows() == 0)
    return Error{"no show of the chosen play modes in the log (" + std::to_string(s.shows) + " shows)"};
  return t;
}

Status run_import_rcg(const std::string& rcg, const std::string& out_csv, const RcgImportOptions& o, bool quiet) {
  auto log = rcss::read_rcg_file(rcg);
  if (!log) return log.error();
  RcgImportSummary s;
  auto t = import_rcg(*log, o, &s);
  if (!t) return Error{rcg + ": " + t.error().message};
  if (auto st = t->save_csv(out_csv); !st) return st;
  if (!quiet)
    std::printf("%s: team '%s' (%s side%s): %d of %d shows in the chosen modes, %d rows, %d empty player slots -> %s\n",
                rcg.c_str(), s.team.c_str(), s.side == rcss::Side::Left ? "left" : "right",
                s.mirrored ? ", rotated 180 deg" : "", s.matched, s.shows, s.rows, s.missing_players, out_csv.c_str());
  return ok_status();
}

}  // namespace fs::learn

#include "fs/stats/match_stats.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace fs::stats {

namespace {

using rcss::PlayMode;
using rcss::Side;

// rcssserver's (c ...) counters: kick dash turn catch move turn_neck change_view say tackle pointto attentionto
// [change_focus].
constexpr std::size_t kKick = 0, kCatch = 3, kTackle = 8;

enum class Touch { Kick, Catch, Tackle };

struct TouchEvent {
  std::size_t show = 0;  ///< index of the show after the touch
  int stretch = 0;       ///< play-mode stretch of that show
  Side side = Side::Left;
  int unum = 0;
  Touch kind = Touch::Kick;
};

int count_at(const rcss::RcgPlayer& p, std::size_t i) {
  return i < p.counts.size() ? p.counts[i] : 0;
}

using PlayerKey = std::pair<int, int>;  // (side, unum)
PlayerKey key_of(const rcss::RcgPlayer& p) { return {static_cast<int>(p.side), p.unum}; }

SideStats& side_of(MatchStats& m, Side s) { return s == Side::Left ? m.left : m.right; }

// Where the ball would cross the goal line the `side` attacks, rolling on from `pos` with `vel` (the velocity
// after this cycle's move); nullopt when it stops short or moves away.
std::optional<double> crossing_y(Side side, Vector2D pos, Vector2D vel, double decay) {
  const double goal_x = side == Side::Left ? 52.5 : -52.5;
  const double dx = goal_x - pos.x;
  if (vel.x * dx <= 0.0) return std::nullopt;
  if (std::abs(vel.x) / (1.0 - decay) < std::abs(dx)) return std::nullopt;
  return pos.y + vel.y / vel.x * dx;
}

void count_offence(MatchStats& m, PlayMode mode) {
  switch (mode) {
    case PlayMode::Foul_Charge_Left: case PlayMode::Foul_Push_Left: ++m.left.fouls; break;
    case PlayMode::Foul_Charge_Right: case PlayMode::Foul_Push_Right: ++m.right.fouls; break;
    case PlayMode::Back_Pass_Left: ++m.left.back_passes; break;
    case PlayMode::Back_Pass_Right: ++m.right.back_passes; break;
    case PlayMode::Free_Kick_Fault_Left: ++m.left.free_kick_faults; break;
    case PlayMode::Free_Kick_Fault_Right: ++m.right.free_kick_faults; break;
    case PlayMode::CatchFault_Left: ++m.left.catch_faults; break;
    case PlayMode::CatchFault_Right: ++m.right.catch_faults; break;
    case PlayMode::OffSide_Left: ++m.left.offsides; break;
    case PlayMode::OffSide_Right: ++m.right.offsides; break;
    default: break;
  }
}

// Counts each goal of the log by where the scorer's last possession began (a score change between shows).
void count_goal_origins(MatchStats& m, const rcss::RcgLog& log, const std::vector<TouchEvent>& touches) {
  constexpr double kThird = 105.0 / 6.0;  // the middle third is |x| < 17.5
  std::size_t k = 0;  // touches before show i: [0, k)
  for (std::size_t i = 1; i < log.shows.size(); ++i) {
    while (k < touches.size() && touches[k].show <= i) ++k;
    const auto& s = log.shows[i];
    const auto& before = log.shows[i - 1];
    for (const Side scorer : {Side::Left, Side::Right}) {
      const int goals = scorer == Side::Left ? s.score_l - before.score_l : s.score_r - before.score_r;
      if (goals <= 0) continue;
      // A touch taken in a set play (the show before it not in play_on) starts a possession.
      auto set_play_kick = [&](const TouchEvent& t) {
        return t.show > 0 && log.shows[t.show - 1].play_mode != PlayMode::PlayOn;
      };
      std::size_t start = k;
      while (start > 0 && touches[start - 1].side == scorer) {
        --start;
        if (set_play_kick(touches[start])) break;
      }
      if (start == k) continue;  // an own goal
      const TouchEvent& first = touches[start];
      SideStats& side = side_of(m, scorer);
      if (set_play_kick(first)) {
        side.goals_after_set_play += goals;
        continue;
      }
      const Vector2D at = first.show > 0 ? log.shows[first.show - 1].ball_pos : log.shows[first.show].ball_pos;
      const double x = scorer == Side::Left ? at.x : -at.x;
      (x < -kThird ? side.goals_won_own_third : x < kThird ? side.goals_won_middle_third
                                                            : side.goals_won_attacking_third) += goals;
    }
  }
}

}  // namespace

// Found by nlohmann::json through argument-dependent lookup, so not in the unnamed namespace.
void to_json(nlohmann::json& j, const SideStats& s) {
  j = {{"team", s.team}, {"players", s.players}, {"goals", s.goals}, {"kicks", s.kicks}, {"passes", s.passes},
       {"passes_completed", s.passes_completed}, {"shots", s.shots}, {"shots_on_target", s.shots_on_target},
       {"catches", s.catches}, {"tackles", s.tackles}, {"possession", s.possession}, {"fouls", s.fouls},
       {"back_passes", s.back_passes}, {"free_kick_faults", s.free_kick_faults},
       {"catch_faults", s.catch_faults}, {"offsides", s.offsides},
       {"goals_after_set_play", s.goals_after_set_play}, {"goals_won_own_third", s.goals_won_own_third},
       {"goals_won_middle_third", s.goals_won_middle_third},
       {"goals_won_attacking_third", s.goals_won_attacking_third}};
}

std::string MatchStats::result_line() const {
  auto name = [](const std::string& t) { return t.empty() ? std::string("null") : t; };
  return name(left.team) + " " + std::to_string(left.goals) + " - " + std::to_string(right.goals) + " " +
         name(right.team);
}

std::string MatchStats::to_json() const {
  nlohmann::json j = {{"left", left}, {"right", right}, {"cycles", cycles}, {"play_on_cycles", play_on_cycles},
                      {"result", result_line()}};
  return j.dump();
}

MatchStats compute_stats(const rcss::RcgLog& log, const StatsOptions& opt) {
  MatchStats m;
  m.left.team = log.team_l;
  m.right.team = log.team_r;
  if (!log.teams.empty()) {
    m.left.goals = log.teams.back().score_l;
    m.right.goals = log.teams.back().score_r;
  }
  PlayMode last_mode = PlayMode::Null;
  for (const auto& [time, mode] : log.play_modes) {
    if (mode != last_mode) count_offence(m, mode);
    last_mode = mode;
  }

  std::vector<TouchEvent> touches;
  std::map<PlayerKey, const rcss::RcgPlayer*> prev;
  int stretch = 0, play_on_l = 0;
  PlayMode stretch_mode = PlayMode::Null;
  for (std::size_t i = 0; i < log.shows.size(); ++i) {
    const auto& s = log.shows[i];
    m.cycles = s.time;
    if (s.play_mode != stretch_mode) {
      ++stretch;
      stretch_mode = s.play_mode;
    }
    int on_l = 0, on_r = 0;
    for (const auto& p : s.players)
      if (p.state != 0) ++(p.side == Side::Left ? on_l : on_r);
    m.left.players = std::max(m.left.players, on_l);
    m.right.players = std::max(m.right.players, on_r);
    if (s.play_mode == PlayMode::PlayOn) {
      double best = 1e18;
      Side nearest = Side::Neutral;
      for (const auto& p : s.players) {
        if (p.state == 0) continue;
        const double d = p.pos.dist(s.ball_pos);
        if (d < best) best = d, nearest = p.side;
      }
      if (nearest != Side::Neutral) {
        ++m.play_on_cycles;
        play_on_l += nearest == Side::Left;
      }
    }
    const bool have_prev_ball = i > 0;
    const Vector2D expected_vel = have_prev_ball ? log.shows[i - 1].ball_vel * opt.ball_decay : Vector2D{};
    for (const auto& p : s.players) {
      auto it = prev.find(key_of(p));
      if (it != prev.end()) {
        const auto& q = *it->second;
        auto add = [&](Touch kind) { touches.push_back({i, stretch, p.side, p.unum, kind}); };
        if (count_at(p, kKick) > count_at(q, kKick)) add(Touch::Kick);
        if (count_at(p, kCatch) > count_at(q, kCatch)) add(Touch::Catch);
        if (count_at(p, kTackle) > count_at(q, kTackle) && have_prev_ball &&
            (s.ball_vel - expected_vel).length() > 0.2 && q.pos.dist(log.shows[i - 1].ball_pos) < 3.0)
          add(Touch::Tackle);
      }
      prev[key_of(p)] = &p;
    }
  }
  if (m.play_on_cycles > 0) {
    m.left.possession = static_cast<double>(play_on_l) / m.play_on_cycles;
    m.right.possession = 1.0 - m.left.possession;
  }

  for (std::size_t k = 0; k < touches.size(); ++k) {
    const TouchEvent& t = touches[k];
    SideStats& mine = side_of(m, t.side);
    if (t.kind == Touch::Catch) { ++mine.catches; continue; }
    if (t.kind == Touch::Tackle) { ++mine.tackles; continue; }
    ++mine.kicks;
    const TouchEvent* next = k + 1 < touches.size() ? &touches[k + 1] : nullptr;
    const bool same_stretch = next && next->stretch == t.stretch;
    if (same_stretch && next->side == t.side && next->unum == t.unum) continue;  // dribble or a multi-kick
    const auto& show = log.shows[t.show];
    if (auto y = crossing_y(t.side, show.ball_pos, show.ball_vel, opt.ball_decay);
        y && std::abs(*y) <= opt.goal_half_width + opt.shot_margin) {
      ++mine.shots;
      if (std::abs(*y) <= opt.goal_half_width) ++mine.shots_on_target;
      continue;
    }
    ++mine.passes;
    if (same_stretch && next->side == t.side) ++mine.passes_completed;
  }
  count_goal_origins(m, log, touches);
  return m;
}

Result<MatchStats> stats_from_file(const std::string& path, const StatsOptions& options) {
  auto log = rcss::read_rcg_file(path);
  if (!log) return log.error();
  return compute_stats(*log, options);
}

}  // namespace fs::stats

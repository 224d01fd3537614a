#include "fs/viz/field_scenes.h"

#include <map>
#include <utility>

namespace fs::viz {
namespace {

constexpr Rgb kMarking{255, 90, 255};
constexpr Rgb kLeader{120, 200, 255};

std::string caption(const GameLog& log, int cycle) {
  const TeamChange t = log.team_at(cycle);
  const std::string pm = log.playmode_at(cycle);
  return "cycle " + std::to_string(cycle) + "   " + (pm.empty() ? std::string("-") : pm) + "   " + t.left + " " +
         std::to_string(t.score_l) + " : " + std::to_string(t.score_r) + " " + t.right;
}

}  // namespace

Result<FieldCanvas> render_cycle_picture(const GameLog& log, int cycle, const OverlayTable* overlay,
                                         const FieldCanvasOptions& options) {
  const auto index = log.frame_index_at(cycle);
  if (!index) return Error{"the game has no frames"};
  const ShowFrame& f = log.frames[*index];
  FieldCanvas canvas(options);
  if (overlay != nullptr) {
    for (const auto& row : overlay->at_cycle(f.cycle)) {
      const PlayerState* me = f.find(row.side, row.unum);
      if (me == nullptr || !me->enabled()) continue;
      if (row.leader) {
        if (const PlayerState* l = f.find(row.side, *row.leader)) canvas.draw_line(me->pos, l->pos, kLeader, 1);
      }
      if (row.mark_unum && row.mark_side) {
        if (const PlayerState* m = f.find(*row.mark_side, *row.mark_unum)) canvas.draw_line(me->pos, m->pos, kMarking, 2);
      }
      if (row.target) canvas.draw_arrow(me->pos, *row.target, TeamColors::of(row.side, false), 1);
    }
  }
  canvas.draw_frame(f);
  canvas.draw_text_px({8, 22}, caption(log, f.cycle), {255, 255, 255}, 0.55);
  const TeamChange t = log.team_at(f.cycle);
  std::vector<LegendEntry> legend = {{t.left, TeamColors::kLeft}, {t.left + " goalie", TeamColors::kLeftGoalie},
                                     {t.right, TeamColors::kRight}, {t.right + " goalie", TeamColors::kRightGoalie}};
  if (overlay != nullptr && !overlay->empty()) {
    legend.push_back({"target (arrow)", {230, 230, 230}});
    legend.push_back({"marking", kMarking});
    legend.push_back({"leader", kLeader});
  }
  canvas.draw_legend(legend);
  return canvas;
}

Result<FieldCanvas> render_traces_picture(const GameLog& log, int from, int to, const FieldCanvasOptions& options) {
  if (from > to) return Error{"--from " + std::to_string(from) + " is after --to " + std::to_string(to)};
  std::map<std::pair<char, int>, std::vector<Vector2D>> paths;
  std::vector<Vector2D> ball;
  const ShowFrame* last = nullptr;
  for (const auto& f : log.frames) {
    if (f.cycle < from || f.cycle > to) continue;
    ball.push_back(f.ball.pos);
    for (const auto& p : f.players)
      if (p.enabled()) paths[{p.side, p.unum}].push_back(p.pos);
    last = &f;
  }
  if (last == nullptr)
    return Error{"no frame in cycles " + std::to_string(from) + ".." + std::to_string(to)};
  FieldCanvas canvas(options);
  for (const auto& [key, pts] : paths) {
    const PlayerState* p = last->find(key.first, key.second);
    TraceStyle style;
    style.color = TeamColors::of(key.first, p != nullptr && p->goalie());
    canvas.draw_trace(pts, style);
  }
  TraceStyle ball_style;
  ball_style.color = {255, 255, 255};
  ball_style.thickness_px = 1;
  canvas.draw_trace(ball, ball_style);
  canvas.draw_frame(*last);
  const TeamChange t = log.team_at(last->cycle);
  canvas.draw_text_px({8, 22}, "paths, cycles " + std::to_string(std::max(from, log.frames.front().cycle)) + ".." +
                                   std::to_string(last->cycle), {255, 255, 255}, 0.55);
  canvas.draw_legend({{t.left, TeamColors::kLeft}, {t.right, TeamColors::kRight}, {"ball", {255, 255, 255}}});
  return canvas;
}

}  // namespace fs::viz

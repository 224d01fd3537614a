#include "fs/eval/motion_experiments.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>

#include "fs/learn/delaunay_formation.h"
#include "fs/viz/field_canvas.h"
#include "fs/viz/line_plot.h"

namespace fs::eval {
namespace {

std::string f2(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  return b;
}
// The data row whose ball is nearest `ball`: the agents' start guess.
Positions nearest_sample(const learn::SnapshotTable& t, Vector2D ball) {
  const int bx = t.column("ball_x"), by = t.column("ball_y");
  int best = 0;
  double bd = 1e300;
  for (int r = 0; r < t.rows(); ++r)
    if (const double d = Vector2D{t.at(r, bx), t.at(r, by)}.dist(ball); d < bd) bd = d, best = r;
  Positions p;
  for (int u = 1; u <= learn::kNumAgents; ++u)
    p[u - 1] = {t.at(best, t.column(learn::agent_column(u, 'x'))), t.at(best, t.column(learn::agent_column(u, 'y')))};
  return p;
}

// 10 well-separated colours for the agents' traces (goalie first).
const viz::Rgb kColors[learn::kNumAgents] = {{60, 220, 120}, {255, 255, 90},  {255, 160, 40}, {255, 80, 80},
                                             {255, 120, 220}, {120, 200, 255}, {60, 120, 255}, {180, 120, 255},
                                             {0, 255, 255},   {255, 255, 255}, {200, 255, 140}};

struct Fig7Metrics {
  double empty_mean = 0, empty_max = 0;   // largest empty circle in our half, m
  double cover_mean = 0;                  // nearest non-chasing outfield agent to the ball-goal line, m
  double reversals = 0;                   // per agent per 100 cycles
  double def_spread = 0, mid_spread = 0;  // sd of x within the back line (2-5) and midfield (6-8), m
  double shape_err = 0;                   // non-chasers' mean distance to the reference shape for the ball, m
};

double sd_x(const Positions& p, std::initializer_list<int> unums) {
  double m = 0, q = 0;
  for (int u : unums) m += p[u - 1].x;
  m /= unums.size();
  for (int u : unums) q += (p[u - 1].x - m) * (p[u - 1].x - m);
  return std::sqrt(q / unums.size());
}

// `reference`: the expert's formation for the true ball (Delaunay interpolation of the training data), so
// shape_err says how far the team strays from the shape it was taught while the ball moves (coordination).
Fig7Metrics measure(const MotionTrace& tr, const learn::FormationFunction& reference) {
  Fig7Metrics m;
  const int n = static_cast<int>(tr.agents.size());
  const Vector2D goal{-52.5, 0};
  for (int c = 0; c < n; ++c) {
    const auto& p = tr.agents[c];
    std::vector<Vector2D> pts(p.begin(), p.end());
    const double e = largest_empty_circle(pts, 1.0);
    m.empty_mean += e / n;
    m.empty_max = std::max(m.empty_max, e);
    double cover = 1e300;
    for (int u = 2; u <= learn::kNumAgents; ++u)
      if (u != tr.chaser[c]) cover = std::min(cover, distance_to_segment(p[u - 1], tr.ball[c], goal));
    m.cover_mean += cover / n;
    m.def_spread += sd_x(p, {2, 3, 4, 5}) / n;
    m.mid_spread += sd_x(p, {6, 7, 8}) / n;
    const auto ref = reference.targets({tr.ball[c]});
    double dev = 0;
    int k = 0;
    for (int u = 1; u <= learn::kNumAgents; ++u)
      if (u != tr.chaser[c]) dev += p[u - 1].dist(ref[u - 1]), ++k;
    m.shape_err += dev / std::max(1, k) / n;
  }
  for (int u = 1; u <= learn::kNumAgents; ++u) {
    std::vector<Vector2D> path;
    for (const auto& p : tr.agents) path.push_back(p[u - 1]);
    m.reversals += direction_reversals(path) * 100.0 / std::max(1, n - 1) / learn::kNumAgents;
  }
  return m;
}

Status draw_traces(const std::string& path, const std::string& title, const MotionTrace& tr) {
  viz::FieldCanvas canvas;
  for (int u = 1; u <= learn::kNumAgents; ++u) {
    std::vector<Vector2D> path;
    for (const auto& p : tr.agents) path.push_back(p[u - 1]);
    canvas.draw_trace(path, {.color = kColors[u - 1], .thickness_px = 2, .fade = false, .end_marks = true});
  }
  canvas.draw_trace(tr.ball, {.color = {250, 250, 250}, .thickness_px = 1, .fade = false, .end_marks = false});
  for (int u = 1; u <= learn::kNumAgents; ++u)
    canvas.draw_player({.side = 'l', .unum = u, .pos = tr.agents.back()[u - 1], .body_deg = std::nullopt, .goalie = u == 1,
                        .color = kColors[u - 1]});
  canvas.draw_ball(tr.ball.back());
  canvas.draw_text_px({10, 22}, title, {255, 255, 255}, 0.55);
  return canvas.save_png(path);
}

}  // namespace

Result<ExperimentReport> run_fig7(const EvalOptions& o, const ExperimentData& d) {
  ExperimentReport r;
  r.name = "fig7";
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<std::pair<std::string, std::string>> variants{
      {"ball", "(a) ball only"},
      {"ball_teammates", "(b) ball + teammates' positions"},
      {"modular", "(c) modular scheme"},
      {"modular_direct", "(d) modular features given directly"}};
  // The kick: from the right midfield toward our left penalty-area corner (ball_decay 0.94: ~45 m run).
  const Vector2D ball0{15, -12}, target{-36, 16};
  const Vector2D vel0 = (target - ball0).with_length(2.7);
  // Further seeded kicks (from anywhere in their half into ours) for the numbers; the picture is the first.
  std::vector<std::pair<Vector2D, Vector2D>> kicks{{ball0, vel0}};
  {
    std::mt19937_64 rng(o.seed * 7919 + 3);
    std::uniform_real_distribution<double> sx(0, 40), sy(-30, 30), tx(-45, -15), ty(-25, 25), sp(2.0, 2.7);
    const int extra = o.quick ? 0 : 9;
    for (int k = 0; k < extra; ++k) {
      const Vector2D from{sx(rng), sy(rng)}, to{tx(rng), ty(rng)};
      kicks.push_back({from, (to - from).with_length(sp(rng))});
    }
  }
  MotionOptions mo;
  mo.cycles = 100;
  auto reference = learn::DelaunayFormation::create(d.split.train);
  if (!reference) return reference.error();
  CsvTable csv{{"variant", "empty_circle_mean_m", "empty_circle_max_m", "cover_dist_mean_m", "reversals_per_agent_100c",
                "back_line_sd_x_m", "midfield_sd_x_m", "shape_error_m"},
               {}};
  std::string md = "### Fig. 7 - kicked ball, four formations (`fig7.csv`, `fig7_*.png`)\n\n"
                   "Ball kicked from (15, -12) toward (-36, 16) at 2.7 m/cycle (decay 0.94); agents at most 0.5 "
                   "m/cycle, the closest agent chases the ball; 100 cycles; " +
                   std::to_string(std::min(o.hidden, 16)) + " hidden units (pictures). Numbers: means over " +
                   std::to_string(kicks.size()) + " kicks (this one and " + std::to_string(kicks.size() - 1) +
                   " seeded random kicks from their half into ours at 2-2.7 m/cycle).\n\n";
  std::string table = "| variant | largest empty circle, our half: mean / max [m] | nearest agent to ball-goal line [m] "
                      "| direction reversals / agent / 100 cycles | back-line x sd [m] | midfield x sd [m] | off the taught shape [m] |\n"
                      "|---|---:|---:|---:|---:|---:|---:|\n";
  std::string pics;
  std::vector<Fig7Metrics> ms;
  for (size_t v = 0; v < variants.size(); ++v) {
    auto scheme = learn::Scheme::builtin(variants[v].first);
    if (!scheme) return scheme.error();
    // At most 16 hidden units here: the ball_teammates nets have 22 inputs and LM's cost grows with the
    // square of the weights; the same size for all four keeps the comparison fair.
    auto to = train_options(o, o.seed);
    to.hidden = std::min(o.hidden, 16);
    auto model = train_model(*scheme, d.split.train, d.split.val, to);
    if (!model) return model.error();
    const Positions start = settle(*model, ball0, nearest_sample(d.all, ball0));
    const auto tr = simulate(*model, ball0, vel0, start, mo);
    Fig7Metrics m;
    for (const auto& [b0, v0] : kicks) {
      const auto k = measure(simulate(*model, b0, v0, settle(*model, b0, nearest_sample(d.all, b0)), mo), *reference);
      const double w = 1.0 / kicks.size();
      m.empty_mean += w * k.empty_mean;
      m.empty_max += w * k.empty_max;
      m.cover_mean += w * k.cover_mean;
      m.reversals += w * k.reversals;
      m.def_spread += w * k.def_spread;
      m.mid_spread += w * k.mid_spread;
      m.shape_err += w * k.shape_err;
    }
    ms.push_back(m);
    o.say("fig7 " + variants[v].first + ": empty circle " + f2(m.empty_mean) + " m, reversals " + f2(m.reversals));
    const std::string png = "fig7_" + variants[v].first + ".png";
    if (auto st = draw_traces(o.out_path(png), "Fig. 7 " + variants[v].second, tr); !st) return st.error();
    CsvTable trace{{"cycle", "chaser", "ball_x", "ball_y"}, {}};
    for (int u = 1; u <= learn::kNumAgents; ++u) {
      trace.header.push_back(learn::agent_column(u, 'x'));
      trace.header.push_back(learn::agent_column(u, 'y'));
    }
    for (size_t c = 0; c < tr.ball.size(); ++c) {
      std::vector<double> row{double(c), double(tr.chaser[c]), tr.ball[c].x, tr.ball[c].y};
      for (const auto& p : tr.agents[c]) row.insert(row.end(), {p.x, p.y});
      trace.rows.push_back(row);
    }
    if (auto st = write_csv(o.out_path("fig7_" + variants[v].first + "_trace.csv"), trace); !st) return st.error();
    csv.rows.push_back(
        {double(v), m.empty_mean, m.empty_max, m.cover_mean, m.reversals, m.def_spread, m.mid_spread, m.shape_err});
    table += "| " + variants[v].second + " | " + f2(m.empty_mean) + " / " + f2(m.empty_max) + " | " + f2(m.cover_mean) +
             " | " + f2(m.reversals) + " | " + f2(m.def_spread) + " | " + f2(m.mid_spread) + " | " + f2(m.shape_err) + " |\n";
    pics += "![" + variants[v].first + "](" + png + ") ";
    for (const auto& p : tr.agents.back())
      check(r, std::isfinite(p.x) && std::abs(p.x) < 80 && std::abs(p.y) < 60, variants[v].first + ": agent off the field");
  }
  if (auto st = write_csv(o.out_path("fig7.csv"), csv); !st) return st.error();
  md += table + "\nvariant index in `fig7.csv`: 0 = ball, 1 = ball_teammates, 2 = modular, 3 = modular_direct. "
        "Per cycle, averaged over the run: empty circle = largest circle in our half touching no agent (vacant "
        "space); ball-goal line = nearest non-chasing outfield agent to the segment ball - our goal centre "
        "(cover); reversals = consecutive moves > 0.05 m turning by > 90 deg (instability); line sd = spread "
        "in x of agents 2-5 and 6-8; off the taught shape = non-chasers' mean distance to the Delaunay "
        "interpolation of the training data for the true ball (coordination).\n\n" +
        pics + "\n\nPaper (pictures only): (a) leaves vacant space in defence, (b) is unstable, (c) is coordinated, "
        "(d) is less coordinated than (c).\n";
  r.markdown = md;
  for (const auto& m : ms) {
    check(r, m.empty_mean > 0 && m.empty_mean < 40, "empty circle out of (0, 40) m");
    check(r, m.cover_mean >= 0 && m.cover_mean < 60, "ball-goal cover distance out of [0, 60) m");
    check(r, m.reversals >= 0 && m.reversals <= 100, "reversals out of [0, 100] per agent per 100 cycles");
    // An unstable scheme may leave the shape by tens of metres; beyond the field's diagonal is a bug.
    check(r, m.shape_err >= 0 && m.shape_err < 125, "distance to the taught shape out of [0, 125) m");
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

Result<ExperimentReport> run_smooth(const EvalOptions& o, const ExperimentData& d) {
  ExperimentReport r;
  r.name = "smooth";
  const auto t0 = std::chrono::steady_clock::now();
  auto scheme = learn::Scheme::builtin("modular");
  if (!scheme) return scheme.error();
  auto model = train_model(*scheme, d.split.train, d.split.val, train_options(o, o.seed));
  if (!model) return model.error();
  const int runs = o.quick ? 5 : 100;
  const double noises[] = {0.0, 0.15};
  const double paper[2][4] = {{12.62, 25.37, 0.64, 0.53}, {19.9, 30.0, 0.63, 0.51}};
  CsvTable csv{{"ball_noise_sd_m", "angle_change_mean_deg", "angle_change_sd_deg", "distance_mean_m", "distance_sd_m",
                "moves_counted", "angle_change_mean_deg_moves_over_0.1m", "angle_change_sd_deg_moves_over_0.1m"},
               {}};
  std::string md = "### Fig. 10 - smoothness (`smooth.csv`, `smooth.png`)\n\n" + std::to_string(runs) +
                   " runs of 50 cycles: random ball start (|x| <= 45, |y| <= 28), random direction, speed 1-2.7 "
                   "m/cycle (decay 0.94); agents follow the modular formation at most 0.5 m/cycle (no chaser); "
                   "angle changes between consecutive moves longer than 0.01 m.\n\n"
                   "| ball noise sd [m] | angle change mean / sd [deg] | distance per cycle mean / sd [m] | paper angle "
                   "| paper distance |\n|---:|---:|---:|---:|---:|\n";
  viz::LinePlot plot(viz::LinePlotOptions{.title = "Fig. 10: change of movement angle per cycle",
                                          .x_label = "angle change [deg]", .y_label = "share of moves"});
  std::vector<MeanStd> angle_stats;
  std::string team_dist;  // the distance summed over the 11 agents, per noise level
  for (int k = 0; k < 2; ++k) {
    std::mt19937_64 rng(o.seed * 1000 + 7);  // same runs with and without noise
    std::uniform_real_distribution<double> ux(-45, 45), uy(-28, 28), udir(-180, 180), uspeed(1.0, 2.7);
    std::vector<double> angles, dists, angles_big, unused;
    for (int run = 0; run < runs; ++run) {
      const Vector2D ball0{ux(rng), uy(rng)};
      const Vector2D vel0 = Vector2D::polar(uspeed(rng), udir(rng));
      MotionOptions mo{.cycles = 50, .chaser = false, .ball_noise_m = noises[k], .noise_seed = o.seed + run};
      const Positions start = settle(*model, ball0, nearest_sample(d.all, ball0));
      const auto tr = simulate(*model, ball0, vel0, start, mo);
      for (int u = 1; u <= learn::kNumAgents; ++u) {
        std::vector<Vector2D> path;
        for (const auto& p : tr.agents) path.push_back(p[u - 1]);
        movement_stats(path, 0.01, angles, dists);
        movement_stats(path, 0.1, angles_big, unused);
      }
    }
    const auto a = mean_std(angles), dm = mean_std(dists), ab = mean_std(angles_big);
    angle_stats.push_back(a);
    team_dist += (team_dist.empty() ? "" : " / ") + f2(dm.mean * learn::kNumAgents);
    o.say("smooth noise " + f2(noises[k]) + ": angle change " + f2(a.mean) + " +- " + f2(a.std) + " deg, distance " +
               f2(dm.mean) + " m");
    csv.rows.push_back({noises[k], a.mean, a.std, dm.mean, dm.std, double(a.n), ab.mean, ab.std});
    md += "| " + f2(noises[k]) + " | " + f2(a.mean) + " / " + f2(a.std) + " (moves > 0.1 m: " + f2(ab.mean) + " / " +
          f2(ab.std) + ") | " + f2(dm.mean) + " / " + f2(dm.std) +
          " | " + f2(paper[k][0]) + " / " + f2(paper[k][1]) + " | " + f2(paper[k][2]) + " / " + f2(paper[k][3]) + " |\n";
    std::vector<double> xs, ys;
    for (int b = 0; b < 18; ++b) {
      int c = 0;
      for (double x : angles) c += x >= b * 10 && (x < (b + 1) * 10 || (b == 17 && x <= 180));
      xs.push_back(b * 10 + 5);
      ys.push_back(angles.empty() ? 0.0 : double(c) / angles.size());
    }
    if (auto st = plot.add_series("ball noise sd " + f2(noises[k]) + " m", xs, ys); !st) return st.error();
    check(r, a.n > 0 && a.mean >= 0 && a.mean < 90, "mean angle change out of [0, 90) deg");
    check(r, dm.mean >= 0 && dm.mean <= 0.5 + 1e-9, "distance per cycle above the 0.5 m limit");
  }
  check(r, angle_stats[1].mean >= angle_stats[0].mean - 1.0, "noise made the movement smoother");
  if (auto st = plot.save_png(o.out_path("smooth.png")); !st) return st.error();
  if (auto st = write_csv(o.out_path("smooth.csv"), csv); !st) return st.error();
  md += "\n![smooth](smooth.png)\n\nThe paper's distance (0.64 m, \"the average total distance that all agents moved "
        "in each cycle\") exceeds the 0.5 m/cycle limit it states, so it cannot be a per-agent figure; ours is per "
        "agent and cycle, summed over the 11 agents it is " + team_dist + " m (without / with noise).\n";
  r.markdown = md;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace fs::eval

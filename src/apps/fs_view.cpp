// fs_view: look at games. Converts rcssserver / fs_server game logs (.rcg text ULG4-6, .rcg.gz) and fs_sim CSV
// traces into a self-contained HTML replay page, field pictures (PNG) and path pictures, or serves the replay
// page on 127.0.0.1; also plots CSV tables. Thin main: the work is in fs_viz.
#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "fs/viz/field_scenes.h"
#include "fs/viz/plot_table.h"
#include "fs/viz/file_io.h"
#include "fs/viz/replay_page.h"
#include "fs/viz/replay_server.h"
#include "fs/viz/trace_csv.h"

namespace {

using namespace fs::viz;

[[noreturn]] void fail(const std::string& what) {
  spdlog::error("{}", what);
  std::exit(1);
}

GameLog load_or_fail(const std::string& path) {
  auto log = load_game(path);
  if (!log) fail(log.error().message);
  spdlog::info("{}: {} frames (cycles {}..{}), {} play mode changes", path, log->frames.size(),
               log->frames.empty() ? 0 : log->frames.front().cycle,
               log->frames.empty() ? 0 : log->frames.back().cycle, log->playmodes.size());
  if (log->frames.empty()) fail(path + ": no (show ...) frames to view");
  return std::move(log).value();
}

OverlayTable overlays_or_fail(const std::vector<std::string>& files) {
  OverlayTable table;
  for (const auto& f : files) {
    if (auto st = table.add_file(f); !st) fail(st.error().message);
  }
  if (!files.empty())
    spdlog::info("overlay: {} rows from {} file(s){}", table.rows().size(), files.size(),
                 table.replaced_rows() > 0
                     ? " (" + std::to_string(table.replaced_rows()) + " duplicate rows: later files win)"
                     : std::string());
  return table;
}

FieldCanvasOptions canvas_options(double scale) {
  FieldCanvasOptions o;
  o.scale_px_per_m = scale;
  if (auto st = o.validate(); !st) fail("--scale: " + st.error().message);
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  spdlog::set_default_logger(spdlog::stderr_color_mt("fs_view"));  // stdout stays for the served URL
  CLI::App app{"fs_view: replay pages, field pictures and path pictures of RoboCup 2D games"};
  app.require_subcommand(1);

  std::string game, out;
  std::vector<std::string> overlays;
  int cycle = 0, from = 0, to = 1 << 30, port = 8080;
  double scale = 8.0;

  auto* html = app.add_subcommand("html", "write a self-contained HTML replay page (no network needed)");
  html->add_option("game", game, "game log (.rcg, .rcg.gz) or fs_sim CSV trace")->required();
  html->add_option("--overlay", overlays, "player overlay CSV(s), merged (see docs/modules/viz.md)");
  html->add_option("-o,--output", out, "output .html")->required();

  auto* png = app.add_subcommand("png", "draw the field at one cycle to PNG");
  png->add_option("game", game, "game log or CSV trace")->required();
  png->add_option("--cycle", cycle, "cycle to draw (first frame at or after it)")->required();
  png->add_option("--overlay", overlays, "player overlay CSV(s)");
  png->add_option("--scale", scale, "pixels per metre")->capture_default_str();
  png->add_option("-o,--output", out, "output .png")->required();

  auto* traces = app.add_subcommand("traces", "draw everyone's paths over a cycle range to PNG");
  traces->add_option("game", game, "game log or CSV trace")->required();
  traces->add_option("--from", from, "first cycle");
  traces->add_option("--to", to, "last cycle");
  traces->add_option("--scale", scale, "pixels per metre")->capture_default_str();
  traces->add_option("-o,--output", out, "output .png")->required();

  auto* serve = app.add_subcommand("serve", "serve the replay page on http://127.0.0.1:PORT/ until Ctrl-C");
  serve->add_option("game", game, "game log or CSV trace")->required();
  serve->add_option("--overlay", overlays, "player overlay CSV(s)");
  serve->add_option("-p,--port", port, "TCP port (0 = any free port)")->capture_default_str()->check(CLI::Range(0, 65535));

  PlotTableSpec plot_spec;
  std::string table, err_col, group_col;
  auto* plot = app.add_subcommand("plot", "line plot of a CSV table (experiment results) to PNG");
  plot->add_option("table", table, "CSV file with a header line")->required();
  plot->add_option("--x", plot_spec.x, "x column")->required();
  plot->add_option("--y", plot_spec.ys, "y column(s): one series each")->required();
  plot->add_option("--err", err_col, "error-bar column (half-widths; single --y only)");
  plot->add_option("--group", group_col, "one series per distinct value of this column (single --y only)");
  plot->add_option("--title", plot_spec.plot.title, "title");
  plot->add_option("--xlabel", plot_spec.plot.x_label, "x axis label (default: the x column)");
  plot->add_option("--ylabel", plot_spec.plot.y_label, "y axis label (default: the y column)");
  plot->add_flag("--log-y", plot_spec.plot.log_y, "logarithmic y axis");
  plot->add_option("--width", plot_spec.plot.width_px, "image width, pixels")->capture_default_str();
  plot->add_option("--height", plot_spec.plot.height_px, "image height, pixels")->capture_default_str();
  plot->add_option("-o,--output", out, "output .png")->required();

  CLI11_PARSE(app, argc, argv);
  try {
    if (*html) {
      const GameLog log = load_or_fail(game);
      const OverlayTable ov = overlays_or_fail(overlays);
      const std::string name = std::filesystem::path(game).filename().string();
      const std::string page = ReplayPage::html(ReplayPage::game_json(log, &ov, name), name);
      if (auto st = write_file_atomically(out, page); !st) fail(st.error().message);
      spdlog::info("wrote {} ({} KiB)", out, page.size() / 1024);
    } else if (*png) {
      const GameLog log = load_or_fail(game);
      const OverlayTable ov = overlays_or_fail(overlays);
      auto canvas = render_cycle_picture(log, cycle, overlays.empty() ? nullptr : &ov, canvas_options(scale));
      if (!canvas) fail(canvas.error().message);
      if (auto st = canvas->save_png(out); !st) fail(st.error().message);
      spdlog::info("wrote {} ({}x{})", out, canvas->width_px(), canvas->height_px());
    } else if (*traces) {
      const GameLog log = load_or_fail(game);
      auto canvas = render_traces_picture(log, from, to, canvas_options(scale));
      if (!canvas) fail(canvas.error().message);
      if (auto st = canvas->save_png(out); !st) fail(st.error().message);
      spdlog::info("wrote {} ({}x{})", out, canvas->width_px(), canvas->height_px());
    } else if (*plot) {
      if (!err_col.empty()) plot_spec.err = err_col;
      if (!group_col.empty()) plot_spec.group = group_col;
      auto text = read_text_file(table);
      if (!text) fail(text.error().message);
      auto lp = plot_csv_table(*text, plot_spec);
      if (!lp) fail(table + ": " + lp.error().message);
      if (auto st = lp->save_png(out); !st) fail(st.error().message);
      spdlog::info("wrote {} ({} series)", out, lp->series().size());
    } else if (*serve) {
      const GameLog log = load_or_fail(game);
      const OverlayTable ov = overlays_or_fail(overlays);
      const std::string name = std::filesystem::path(game).filename().string();
      const std::string data = ReplayPage::game_json(log, &ov, name)
                                   .dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
      ReplayServerOptions opt;
      opt.port = static_cast<unsigned short>(port);
      ReplayServer server(ReplayPage::html(nullptr, name), data, opt);
      std::printf("fs_view: serving %s at %s (Ctrl-C to stop)\n", name.c_str(), server.url().c_str());
      std::fflush(stdout);
      server.run(true);
      spdlog::info("stopped after {} requests", server.requests_served());
    }
  } catch (const std::exception& e) {
    fail(e.what());
  }
  return 0;
}

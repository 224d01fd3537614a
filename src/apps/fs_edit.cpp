// fs_edit: the snapshot editor. Thin main: options and errors here, the editing model in fs_learn
// (SnapshotEditor), the drawing in fs_viz (FieldCanvas). Scripted mode only so far:
//   fs_edit [--data IN.csv] --script edits.txt [--out OUT.csv] [--render out.png] [--weights W.fsw] [--force]
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "fs/learn/formation_model.h"
#include "fs/learn/snapshot_editor.h"
#include "fs/viz/field_canvas.h"

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace fs;
  CLI::App app{"fs_edit: edit expert snapshots (ball + 11 players); scripted mode"};
  std::string data, script, out, render, weights;
  bool force = false;
  app.add_option("--data", data, "snapshot CSV to open (none: start from an empty table)");
  app.add_option("--script", script,
                 "edit script: ball X Y | move UNUM X Y | add | replace | delete | step N | select ROW | mirror | undo")
      ->required();
  app.add_option("--out", out, "snapshot CSV to save (atomically)");
  app.add_option("--render", render, "PNG of the current snapshot (players numbered; preview of --weights hollow)");
  app.add_option("--weights", weights, "trained nets whose positions for the current ball are previewed");
  app.add_flag("--force", force, "overwrite --out even when it is newer than --data");
  CLI11_PARSE(app, argc, argv);
  try {
    learn::SnapshotTable table;
    if (!data.empty()) {
      auto t = learn::SnapshotTable::load_csv(data);
      if (!t) throw std::runtime_error(t.error().message);
      table = std::move(*t);
    }
    auto ed = learn::SnapshotEditor::create(table);
    if (!ed) throw std::runtime_error(ed.error().message);
    if (auto st = ed->apply_script(slurp(script), script); !st) throw std::runtime_error(st.error().message);
    if (!out.empty()) {
      namespace fsys = std::filesystem;
      // refuse to silently overwrite a file changed after the data we started from
      if (!force && fsys::exists(out) && out != data &&
          (data.empty() || fsys::last_write_time(out) > fsys::last_write_time(data)))
        throw std::runtime_error(out + " exists and is newer than the input; use --force to overwrite it");
      if (auto st = ed->table().save_csv(out); !st) throw std::runtime_error(st.error().message);
    }
    if (!render.empty()) {
      viz::FieldCanvas canvas(viz::FieldCanvasOptions{});
      const learn::Snapshot& s = ed->current();
      if (!weights.empty()) {
        auto m = learn::FormationModel::load(weights);
        if (!m) throw std::runtime_error(m.error().message);
        const auto t = m->targets({s.ball});
        for (int i = 0; i < learn::kNumAgents; ++i)
          canvas.draw_player({.side = 'r', .unum = i + 1, .pos = t[i], .goalie = i == 0,
                              .color = viz::Rgb{200, 200, 255}});
      }
      for (int i = 0; i < learn::kNumAgents; ++i)
        canvas.draw_player({.side = 'l', .unum = i + 1, .pos = s.players[i], .goalie = i == 0});
      canvas.draw_ball(s.ball);
      if (auto st = canvas.save_png(render); !st) throw std::runtime_error(st.error().message);
    }
    std::printf("fs_edit: %d snapshots, cursor %d, %d operations undoable%s%s\n", ed->rows(), ed->cursor(),
                ed->undo_depth(), out.empty() ? "" : (" -> " + out).c_str(), render.empty() ? "" : (", " + render).c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fs_edit: error: %s\n", e.what());
    return 1;
  }
  return 0;
}

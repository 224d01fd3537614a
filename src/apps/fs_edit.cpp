// fs_edit: the snapshot editor. Thin main: options, errors and the OpenCV highgui window here; the document,
// input handling and picture in fs_edit_lib (src/edit), the editing operations in fs_learn (SnapshotEditor).
//   fs_edit FILE.csv|FILE.conf [--weights W.fsw] [--pairs ROLES.json] [--out OUT.csv] [--recover]
//           [--record EDITS.txt]                                                                     (window)
//   fs_edit [--data IN] --script edits.txt [--out OUT.csv] [--render out.png] [--weights W.fsw] [--force]
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <opencv2/highgui.hpp>

#include "fs/edit/document.h"
#include "fs/edit/editor_view.h"
#include "fs/edit/preview.h"
#include "fs/edit/session.h"
#include "fs/learn/atomic_file.h"
#include "fs/learn/formation_model.h"
#include "fs/learn/snapshot_editor.h"
#include "fs/viz/field_canvas.h"

namespace {

using namespace fs;

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

template <class T>
T value_or_throw(Result<T> r) {
  if (!r) throw std::runtime_error(r.error().message);
  return std::move(*r);
}

struct WindowInput {
  edit::Session* session;
  const edit::EditorView* view;
  bool redraw = true;
};

void on_mouse(int event, int x, int y, int flags, void* user) {
  auto* in = static_cast<WindowInput*>(user);
  const Vector2D p = in->view->to_field(x, y);
  if (event == cv::EVENT_LBUTTONDOWN) in->session->mouse_down(p);
  else if (event == cv::EVENT_LBUTTONUP) in->session->mouse_up(p);
  else if (event == cv::EVENT_MOUSEMOVE && (flags & cv::EVENT_FLAG_LBUTTON)) in->session->mouse_move(p);
  else return;
  in->redraw = true;
}

// The window session's edits as a script that `fs_edit --data <opened rows> --script` replays.
std::string record_text(const edit::Session& session, const std::string& opened) {
  std::string t = "# fs_edit --record: the edits of a window session on " + opened + " (" +
                  std::to_string(session.document().table().rows()) + " rows when opened)\n" +
                  "# replay: fs_edit --data " + opened + " --script THIS_FILE --out OUT.csv\n";
  for (const std::string& line : session.recorded()) t += line + "\n";
  return t;
}

int run_window(const std::string& file, const edit::OpenOptions& open, const std::string& weights,
               const edit::SessionOptions& so, const std::string& record) {
  if (const char* d = std::getenv("DISPLAY"); !d || !*d)
    throw std::runtime_error("no DISPLAY for the window (use --script for the scripted mode)");
  edit::Document doc = value_or_throw(edit::Document::open(file, open));
  for (const std::string& n : doc.notes()) std::printf("fs_edit: %s\n", n.c_str());
  std::printf("fs_edit: %d rows, mirror pairs: %s\n", doc.table().rows(), doc.pairs_source().c_str());
  edit::Session session = value_or_throw(edit::Session::create(std::move(doc), so));
  edit::Preview preview;
  if (!weights.empty())
    if (auto st = preview.load_nets(weights); !st) throw std::runtime_error(st.error().message);
  // the rows the recorded script starts from: the autosave side file when recovering
  const std::string opened = open.recover ? edit::Document::autosave_path_for(file) : file;
  if (!record.empty()) {
    if (auto st = learn::write_file_atomic(record, record_text(session, opened)); !st)
      throw std::runtime_error(st.error().message);
  }
  std::size_t recorded = 0;
  const edit::EditorView view;
  const std::string title = "fs_edit - " + std::filesystem::path(session.document().save_path()).filename().string();
  cv::namedWindow(title, cv::WINDOW_AUTOSIZE | cv::WINDOW_GUI_NORMAL);
  WindowInput input{&session, &view};
  cv::setMouseCallback(title, on_mouse, &input);
  std::fflush(stdout);
  while (!session.quit()) {
    if (input.redraw) {
      preview.update(session.editor(), session.rows_revision());
      cv::imshow(title, view.render(session, preview));
      input.redraw = false;
    }
    const int key = cv::waitKeyEx(25);
    const int autosaves = session.autosaves();
    if (key >= 0) input.redraw = session.key(key) || input.redraw;
    session.tick();
    if (session.autosaves() != autosaves) input.redraw = true;
    if (!session.quit() && cv::getWindowProperty(title, cv::WND_PROP_VISIBLE) < 1) session.window_closed();
    if (!record.empty() && session.recorded().size() != recorded) {
      recorded = session.recorded().size();
      if (auto st = learn::write_file_atomic(record, record_text(session, opened)); !st)
        std::fprintf(stderr, "fs_edit: recording: %s\n", st.error().message.c_str());
    }
  }
  cv::destroyAllWindows();
  std::printf("fs_edit: %s\n", session.message().c_str());
  return 0;
}

int run_script(const std::string& data, const std::string& pairs_file, const std::string& script,
               const std::string& out, const std::string& render, const std::string& weights, bool force) {
  learn::SnapshotTable table;
  learn::PairTable pairs = learn::SnapshotEditor::project_pairs();
  if (!data.empty()) {
    if (!std::filesystem::exists(data)) throw std::runtime_error(data + ": no such file");
    const edit::Document doc = value_or_throw(edit::Document::open(data, {.pairs_file = pairs_file, .save_as = {}, .recover = false}));
    table = doc.table();
    pairs = doc.pairs();
  }
  auto ed = value_or_throw(learn::SnapshotEditor::create(table, pairs));
  if (auto st = ed.apply_script(slurp(script), script); !st) throw std::runtime_error(st.error().message);
  if (!out.empty()) {
    namespace fsys = std::filesystem;
    // refuse to silently overwrite a file changed after the data we started from
    if (!force && fsys::exists(out) && out != data &&
        (data.empty() || fsys::last_write_time(out) > fsys::last_write_time(data)))
      throw std::runtime_error(out + " exists and is newer than the input; use --force to overwrite it");
    if (auto st = ed.table().save_csv(out); !st) throw std::runtime_error(st.error().message);
  }
  if (!render.empty()) {
    // the window's picture: the snapshot, the nets' and the edited rows' Delaunay positions for its ball
    edit::Preview preview;
    if (!weights.empty())
      if (auto st = preview.load_nets(weights); !st) throw std::runtime_error(st.error().message);
    preview.update(ed, 0);
    const std::string name = data.empty() ? "new table" : std::filesystem::path(data).filename().string();
    const std::string row = ed.cursor() < 0 ? "no row" : "row " + std::to_string(ed.cursor() + 1) + "/" + std::to_string(ed.rows());
    const bool stored = ed.cursor() >= 0 && ed.current() == ed.row(ed.cursor());
    const std::string caption = name + " (" + std::filesystem::path(script).filename().string() + ")  " + row +
                                (stored ? "" : "  [not stored]");
    const cv::Mat img = edit::EditorView().render_snapshot(ed.current(), preview, caption);
    if (auto st = viz::save_png_atomically(img, render); !st) throw std::runtime_error(st.error().message);
  }
  std::printf("fs_edit: %d snapshots, cursor %d, %d operations undoable%s%s\n", ed.rows(), ed.cursor(),
              ed.undo_depth(), out.empty() ? "" : (" -> " + out).c_str(), render.empty() ? "" : (", " + render).c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"fs_edit: edit expert snapshots (ball + 11 players) in a window, or by a script (--script)"};
  std::string file, data, script, out, render, weights;
  edit::OpenOptions open;
  edit::SessionOptions so;
  bool force = false;
  std::string record;
  app.add_option("file", file, "window mode: snapshot CSV to edit (a new name starts an empty table) or HELIOS .conf");
  app.add_option("--data", data, "snapshot CSV (or HELIOS file) to open; same as FILE");
  app.add_option("--script", script,
                 "scripted mode: ball X Y | move UNUM X Y | add | replace | delete | step N | select ROW | mirror | "
                 "snap [GRID] | undo");
  app.add_option("--out", out, "CSV to save to (window: instead of FILE; script: written atomically)");
  app.add_option("--render", render, "script: PNG of the current snapshot (players numbered; --weights preview)");
  app.add_option("--weights", weights, "trained nets whose positions for the ball are previewed");
  app.add_option("--pairs", open.pairs_file, "mirror pairs: roles side file (default FILE.roles.json if present)");
  app.add_flag("--recover", open.recover, "window: open FILE.autosave.csv (left by a session that did not save)");
  app.add_option("--autosave-edits", so.autosave_every_edits, "window: autosave after this many edits")->check(CLI::PositiveNumber);
  app.add_option("--autosave-seconds", so.autosave_after_s, "window: autosave this long after an edit")->check(CLI::PositiveNumber);
  app.add_option("--record", record,
                 "window: write the session's edits to this new file as a script (--script replays it on FILE)");
  app.add_flag("--force", force, "script: overwrite --out even when it is newer than --data");
  CLI11_PARSE(app, argc, argv);
  try {
    if (!file.empty() && !data.empty() && file != data) throw std::runtime_error("give FILE or --data, not both");
    const std::string input = file.empty() ? data : file;
    if (!record.empty() && !script.empty()) throw std::runtime_error("--record records a window session, not --script");
    // checked before the window opens: a session's record never overwrites an earlier one
    if (!record.empty() && std::filesystem::exists(record))
      throw std::runtime_error(record + " exists: --record writes a new file");
    if (!script.empty()) return run_script(input, open.pairs_file, script, out, render, weights, force);
    if (input.empty()) throw std::runtime_error("window mode needs FILE (a new .csv name starts an empty table)");
    open.save_as = out;
    return run_window(input, open, weights, so, record);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fs_edit: error: %s\n", e.what());
    return 1;
  }
}

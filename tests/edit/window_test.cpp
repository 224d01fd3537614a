// The real fs_edit window: an Xvfb display (its screen mirrored to an XWD file with -fbdir), fs_edit opened on
// a CSV, driven with xdotool through the X server (XTEST): drag player 7, r (replace), s (save); then the saved
// CSV is checked, the window is compared with a reference screenshot (tolerance, not byte equality), and the
// quit warning is exercised (q refused while unsaved, Q quits and leaves the autosave).
// Skips when Xvfb or xdotool is missing (tools/setup.sh installs them) or fs_edit is not built.
// FS_UPDATE_REFERENCE=1 rewrites tests/data/edit/window_reference.png from this run.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cctype>
#include <cstring>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <thread>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "fs/edit/editor_view.h"
#include "fs/learn/atomic_file.h"
#include "test_files.h"

namespace fs::edit {
namespace {

using namespace std::chrono_literals;

std::string sh(const std::string& cmd, int* code = nullptr) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return out;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) out.append(buf.data(), n);
  const int st = pclose(p);
  if (code) *code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return out;
}

bool have(const std::string& tool) {
  int code = 1;
  sh("command -v " + tool + " >/dev/null 2>&1", &code);
  return code == 0;
}

pid_t spawn(const std::vector<std::string>& args, const std::vector<std::string>& env_add, int out_fd = -1,
            const std::string& log = "") {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  if (!log.empty()) {
    posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
  }
  if (out_fd >= 0) posix_spawn_file_actions_adddup2(&fa, out_fd, out_fd);  // keep it open in the child
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e) env.emplace_back(*e);
  for (const auto& e : env_add) env.push_back(e);
  std::vector<char*> argv, envp;
  for (auto& a : const_cast<std::vector<std::string>&>(args)) argv.push_back(a.data());
  argv.push_back(nullptr);
  for (auto& e : env) envp.push_back(e.data());
  envp.push_back(nullptr);
  pid_t pid = -1;
  if (posix_spawnp(&pid, argv[0], &fa, nullptr, argv.data(), envp.data()) != 0) pid = -1;
  posix_spawn_file_actions_destroy(&fa);
  return pid;
}

// Waits up to `limit` for the child to exit; its exit code, or -1 (still running / signalled).
int wait_exit(pid_t pid, std::chrono::milliseconds limit) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < end) {
    int st = 0;
    if (waitpid(pid, &st, WNOHANG) == pid) return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    std::this_thread::sleep_for(20ms);
  }
  return -2;
}

uint32_t be32(const std::string& d, size_t at) {
  const auto* p = reinterpret_cast<const unsigned char*>(d.data() + at);
  return (uint32_t(p[0]) << 24) | (uint32_t(p[1]) << 16) | (uint32_t(p[2]) << 8) | p[3];
}

// The part `r` of an XWD screen dump (Xvfb -fbdir: ZPixmap, 32 bits per pixel, 8-bit channels), as BGR.
cv::Mat read_xwd(const std::string& path, cv::Rect r, std::string* why) {
  auto data = learn::read_file(path);
  if (!data || data->size() < 100) return *why = "cannot read " + path, cv::Mat();
  const std::string& d = *data;
  const uint32_t header = be32(d, 0), format = be32(d, 8), width = be32(d, 16), height = be32(d, 20);
  const uint32_t byte_order = be32(d, 28), bpp = be32(d, 44), bpl = be32(d, 48), red = be32(d, 56), ncolors = be32(d, 76);
  if (format != 2 || bpp != 32 || red != 0xff0000 || (r & cv::Rect(0, 0, int(width), int(height))) != r)
    return *why = "unexpected XWD layout", cv::Mat();
  const size_t off = header + size_t(ncolors) * 12;
  if (d.size() < off + size_t(bpl) * height) return *why = "short XWD file", cv::Mat();
  cv::Mat img(r.height, r.width, CV_8UC3);
  for (int y = 0; y < r.height; ++y)
    for (int x = 0; x < r.width; ++x) {
      const auto* p = reinterpret_cast<const unsigned char*>(d.data() + off + size_t(r.y + y) * bpl + size_t(r.x + x) * 4);
      // LSBFirst: B G R x in memory
      img.at<cv::Vec3b>(y, x) = byte_order == 0 ? cv::Vec3b(p[0], p[1], p[2]) : cv::Vec3b(p[3], p[2], p[1]);
    }
  return img;
}

class EditWindow : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!have("Xvfb") || !have("xdotool")) GTEST_SKIP() << "Xvfb or xdotool not installed (tools/setup.sh installs them)";
    const char* bin = std::getenv("FS_BIN_DIR");
    exe_ = std::string(bin ? bin : "build/bin") + "/fs_edit";
    if (!std::filesystem::exists(exe_)) GTEST_SKIP() << "fs_edit not built at " << exe_;
    dir_ = test::scratch("window");
    // -displayfd: the server picks a free display number and writes it to the pipe
    int fds[2];
    ASSERT_EQ(pipe(fds), 0);
    xvfb_ = spawn({"Xvfb", "-displayfd", std::to_string(fds[1]), "-screen", "0", "1024x768x24", "-fbdir", dir_.string(),
                   "-nolisten", "tcp", "-noreset"},
                  {}, fds[1], (dir_ / "xvfb.log").string());
    close(fds[1]);
    ASSERT_GT(xvfb_, 0);
    std::string num;
    char c;
    while (read(fds[0], &c, 1) == 1 && c != '\n') num += c;
    close(fds[0]);
    ASSERT_FALSE(num.empty()) << "Xvfb reported no display: " << *learn::read_file((dir_ / "xvfb.log").string());
    display_ = ":" + num;
  }
  void TearDown() override {
    for (pid_t* p : {&app_, &xvfb_})
      if (*p > 0) {
        kill(*p, SIGTERM);
        if (wait_exit(*p, 3000ms) == -2) kill(*p, SIGKILL), waitpid(*p, nullptr, 0);
        *p = -1;
      }
    if (!dir_.empty() && !HasFailure()) std::filesystem::remove_all(dir_);
  }
  std::string xdo(const std::string& args) { return sh("DISPLAY=" + display_ + " xdotool " + args + " 2>&1"); }
  // Polls until `done` or 15 s.
  template <class F>
  bool eventually(F done) {
    for (int i = 0; i < 750; ++i) {
      if (done()) return true;
      std::this_thread::sleep_for(20ms);
    }
    return false;
  }

  std::string exe_, display_;
  std::filesystem::path dir_;
  pid_t xvfb_ = -1, app_ = -1;
};

TEST_F(EditWindow, DragKeysSaveAndScreenshotInARealWindow) {
  const std::string csv = (dir_ / "window.csv").string();
  const learn::SnapshotTable rows = test::rows(5);
  ASSERT_TRUE(rows.save_csv(csv).ok());
  ASSERT_TRUE(rows.save_csv((dir_ / "opened.csv").string()).ok());  // what the recorded script starts from
  const std::string record = (dir_ / "session.txt").string();
  std::filesystem::create_directories(dir_ / "xdg");
  std::filesystem::permissions(dir_ / "xdg", std::filesystem::perms::owner_all);
  app_ = spawn({exe_, csv, "--record", record}, {"DISPLAY=" + display_, "QT_QPA_PLATFORM=xcb", "XDG_RUNTIME_DIR=" + (dir_ / "xdg").string()}, -1,
               (dir_ / "fs_edit.log").string());
  ASSERT_GT(app_, 0);
  std::string wid;
  ASSERT_TRUE(eventually([&] {
    wid = xdo("search --onlyvisible --name 'fs_edit - window.csv'");
    return !wid.empty() && std::isdigit(static_cast<unsigned char>(wid[0]));
  })) << "no fs_edit window; log: " << *learn::read_file((dir_ / "fs_edit.log").string());
  wid = wid.substr(0, wid.find('\n'));
  // window origin on the screen (no window manager: no decorations); the window gets the picture's size with
  // the first imshow
  const EditorView view;
  std::string geo;
  int wx = -1, wy = -1, ww = 0, wh = 0;
  const bool sized = eventually([&] {
    geo = xdo("getwindowgeometry --shell " + wid);
    for (const char* key : {"X=", "Y=", "WIDTH=", "HEIGHT="}) {
      const auto at = geo.find(std::string("\n") + key);
      const int v = at == std::string::npos ? -1 : std::atoi(geo.c_str() + at + 1 + std::strlen(key));
      (key[0] == 'X' ? wx : key[0] == 'Y' ? wy : key[0] == 'W' ? ww : wh) = v;
    }
    return ww == view.width_px() && wh == view.height_px();
  });
  ASSERT_TRUE(sized) << "window geometry " << geo;

  // drag player 7 of row 1 by (+80, +40) px = (+10, +5) m, in steps, then replace and save
  const Vector2D p7{-50.0 + 9.0 * 7 + rows.at(0, rows.column("ball_x")) / 4,
                    2.0 * 7 + rows.at(0, rows.column("ball_y")) / 2};
  ASSERT_NEAR(p7.x, rows.at(0, rows.column("p7_x")), 1e-9);
  const cv::Point2d from = view.to_pixel(p7);
  auto screen = [&](double x, double y) {
    return std::to_string(wx + static_cast<int>(x)) + " " + std::to_string(wy + static_cast<int>(y));
  };
  // Ready handshake: the first input right after start-up can be lost, so toggle the help overlay until the
  // screen shows it, then toggle it off again (the overlay darkens the grass behind it).
  const std::string fb = (dir_ / "Xvfb_screen0").string();
  auto help_shown = [&] {
    std::string ignored;
    const cv::Mat box = read_xwd(fb, cv::Rect(wx + 260, wy + 70, 400, 260), &ignored);
    return !box.empty() && cv::mean(box)[1] < 90.0;
  };
  for (const bool want : {true, false}) {
    bool done = false;
    for (int attempt = 0; attempt < 10 && !done; ++attempt) {
      xdo("mousemove " + std::to_string(wx + 30) + " " + std::to_string(wy + 30) + " key h");
      for (int i = 0; i < 50 && !(done = help_shown() == want); ++i) std::this_thread::sleep_for(30ms);
    }
    ASSERT_TRUE(done) << "the window did not react to h; log: " << *learn::read_file((dir_ / "fs_edit.log").string());
  }
  // One input at a time, each waited for on the screen: the highgui Qt backend keeps only the last key pressed
  // between two waitKeyEx calls, so keys sent faster than the app's loop (25 ms, longer on a loaded machine)
  // would be lost.
  const cv::Rect status_line(wx, wy + 624, ww, 24), message_line(wx, wy + 646, ww, 24);
  auto send_and_see = [&](const std::string& cmd, cv::Rect region) {
    std::string ignored;
    const cv::Mat was = read_xwd(fb, region, &ignored);
    xdo(cmd);
    return eventually([&] {
      const cv::Mat now = read_xwd(fb, region, &ignored);
      return !now.empty() && !was.empty() && cv::norm(now, was, cv::NORM_INF) > 0;
    });
  };
  ASSERT_TRUE(send_and_see("mousemove " + screen(from.x, from.y) + " sleep 0.1 mousedown 1 sleep 0.1 mousemove " +
                               screen(from.x + 20, from.y + 10) + " sleep 0.05 mousemove " +
                               screen(from.x + 50, from.y + 25) + " sleep 0.05 mousemove " +
                               screen(from.x + 80, from.y + 40) + " sleep 0.1 mouseup 1",
                           message_line))  // "player 7 to (...)"
      << "the drag had no effect";
  ASSERT_TRUE(send_and_see("key r", status_line)) << "r had no effect";  // the [edited] flag goes
  const std::string before = *learn::read_file(csv);
  xdo("key s sleep 0.1 mousemove 1010 760");  // pointer off the window for the screenshot
  ASSERT_TRUE(eventually([&] { return *learn::read_file(csv) != before; }))
      << "fs_edit did not save; log: " << *learn::read_file((dir_ / "fs_edit.log").string());
  auto saved = learn::SnapshotTable::load_csv(csv);
  ASSERT_TRUE(saved.ok()) << saved.error().message;
  ASSERT_EQ(saved->rows(), 5);
  // pixel (i, j) is the field point at its centre: the drag moved the player by 80 / 8 and 40 / 8 m
  const Vector2D grabbed = view.to_field(static_cast<int>(from.x), static_cast<int>(from.y));
  const Vector2D dropped = view.to_field(static_cast<int>(from.x) + 80, static_cast<int>(from.y) + 40);
  EXPECT_NEAR(saved->at(0, saved->column("p7_x")), p7.x + (dropped - grabbed).x, 0.011);
  EXPECT_NEAR(saved->at(0, saved->column("p7_y")), p7.y + (dropped - grabbed).y, 0.011);
  for (const char* col : {"ball_x", "p6_x", "p8_y"})
    EXPECT_DOUBLE_EQ(saved->at(0, saved->column(col)), rows.at(0, rows.column(col))) << col;
  for (int r = 1; r < 5; ++r) EXPECT_DOUBLE_EQ(saved->at(r, saved->column("p7_x")), rows.at(r, rows.column("p7_x")));

  // the window as the X server shows it
  std::this_thread::sleep_for(400ms);  // the "saved" status drawn
  std::string why;
  const cv::Mat shot = read_xwd((dir_ / "Xvfb_screen0").string(), cv::Rect(wx, wy, ww, wh), &why);
  ASSERT_FALSE(shot.empty()) << why;
  cv::imwrite((dir_ / "shot.png").string(), shot);
  const Vector2D moved{saved->at(0, saved->column("p7_x")), saved->at(0, saved->column("p7_y"))};
  const cv::Vec3b at_new = shot.at<cv::Vec3b>(cv::Point(view.to_pixel(moved) + cv::Point2d(0, -7)));
  const cv::Vec3b at_old = shot.at<cv::Vec3b>(cv::Point(from + cv::Point2d(0, -7)));
  const viz::Rgb y = viz::TeamColors::kLeft;
  EXPECT_LT(cv::norm(cv::Vec3d(at_new) - cv::Vec3d(y.b, y.g, y.r)), 40.0) << "player 7 not drawn where dropped";
  EXPECT_GT(cv::norm(cv::Vec3d(at_old) - cv::Vec3d(y.b, y.g, y.r)), 80.0) << "player 7 still drawn where it was";

  const auto ref_path = test::test_data("edit/window_reference.png");
  if (const char* u = std::getenv("FS_UPDATE_REFERENCE"); u && std::string(u) == "1") {
    std::filesystem::create_directories(ref_path.parent_path());
    ASSERT_TRUE(cv::imwrite(ref_path.string(), shot));
  }
  const cv::Mat ref = cv::imread(ref_path.string());
  ASSERT_FALSE(ref.empty()) << "missing " << ref_path << " (run with FS_UPDATE_REFERENCE=1)";
  ASSERT_EQ(ref.size(), shot.size());
  cv::Mat diff, ch[3];
  cv::absdiff(shot, ref, diff);
  cv::split(diff, ch);
  const cv::Mat bad = cv::max(cv::max(ch[0], ch[1]), ch[2]) > 48;
  const double differing = cv::countNonZero(bad) / static_cast<double>(shot.total());
  EXPECT_LT(differing, 0.005) << "pixels differing by > 48 levels: " << differing * 100 << " % (" << dir_ / "shot.png" << ")";
  // a moved or missing player changes few pixels overall but most of a 12 x 12 tile
  double worst = 0.0;
  for (int ty = 0; ty + 12 <= bad.rows; ty += 6)
    for (int tx = 0; tx + 12 <= bad.cols; tx += 6)
      worst = std::max(worst, cv::countNonZero(bad(cv::Rect(tx, ty, 12, 12))) / 144.0);
  EXPECT_LT(worst, 0.35) << "a 12x12 tile differs in " << worst * 100 << " % of its pixels";

  // unsaved work: q is refused, Q quits and keeps the rows in the autosave side file
  const cv::Point2d ball = view.to_pixel({rows.at(0, 0), rows.at(0, 1)});
  ASSERT_TRUE(send_and_see("mousemove " + screen(ball.x, ball.y) + " sleep 0.1 mousedown 1 sleep 0.1 mousemove " +
                               screen(ball.x + 40, ball.y) + " sleep 0.1 mouseup 1",
                           message_line));
  ASSERT_TRUE(send_and_see("key a", status_line));
  ASSERT_TRUE(send_and_see("key q", message_line));  // the warning
  EXPECT_EQ(wait_exit(app_, 300ms), -2) << "quit with unsaved changes was not refused";
  xdo("key Q");
  EXPECT_EQ(wait_exit(app_, 10000ms), 0);
  app_ = -1;
  auto kept = learn::SnapshotTable::load_csv((dir_ / "window.autosave.csv").string());
  ASSERT_TRUE(kept.ok()) << kept.error().message;
  EXPECT_EQ(kept->rows(), 6);
  EXPECT_EQ(learn::SnapshotTable::load_csv(csv)->rows(), 5);  // the file holds what was saved

  // --record: the session's edits (drag, replace, drag, add) as a script; the scripted mode replays them on
  // the rows as opened to exactly the rows the session ended with
  const std::string recorded = *learn::read_file(record);
  EXPECT_NE(recorded.find("\nmove 7 "), std::string::npos) << recorded;
  EXPECT_NE(recorded.find("\nreplace\n"), std::string::npos) << recorded;
  EXPECT_NE(recorded.find("\nadd\n"), std::string::npos) << recorded;
  int code = -1;
  const std::string replayed = (dir_ / "replayed.csv").string();
  sh(exe_ + " --data " + (dir_ / "opened.csv").string() + " --script " + record + " --out " + replayed + " 2>&1", &code);
  ASSERT_EQ(code, 0);
  EXPECT_EQ(*learn::read_file(replayed), *learn::read_file((dir_ / "window.autosave.csv").string()));
}

}  // namespace
}  // namespace fs::edit

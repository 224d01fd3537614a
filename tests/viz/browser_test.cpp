// The replay page in a real browser: headless Chromium opens fs_view's match.html at #cycle=45, the page reports
// what it drew (<pre id="fs-state">, read with --dump-dom), and a screenshot is compared with a reference.
// Skips when Chromium is not installed (tools/setup.sh installs Debian's chromium).
// FS_UPDATE_REFERENCE=1 rewrites tests/data/viz/browser_reference_c45.png from this run.
#include <gtest/gtest.h>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "fs/viz/overlay.h"
#include "fs/viz/rcg_parser.h"
#include "process.h"
#include "test_data.h"

namespace fs::viz {
namespace {

using test::run;
using test::shell_quote;

constexpr int kCycle = 45;  // the ball (-10, 7.8) lies on no field line
constexpr int kWidth = 1000, kHeight = 720;
constexpr int kCanvasHeight = 650;  // window height minus the page's top bar and controls
// Fixed canvas size: --dump-dom and --screenshot runs lay the window out differently.
const std::string kHash = "#cycle=" + std::to_string(kCycle) + "&canvas=" + std::to_string(kWidth) + "x" +
                          std::to_string(kCanvasHeight);

std::string find_chromium() {
  for (const char* name : {"chromium", "chromium-browser"}) {
    const auto r = run(std::string("command -v ") + name + " 2>/dev/null");
    if (r.exit_code == 0 && !r.out.empty()) return r.out.substr(0, r.out.find('\n'));
  }
  return {};
}

std::string unescape_html(std::string s) {
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"&quot;", "\""}, {"&lt;", "<"}, {"&gt;", ">"},
                                 {"&amp;", "&"}}) {
    for (auto at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
      s.replace(at, from.size(), to);
  }
  return s;
}

// One page per test process; the tests read the DOM at cycle 45 (file and served page at 100) and take a screenshot.
class Browser : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    chromium_ = find_chromium();
    if (chromium_.empty()) return;
    const auto exe = test::bin_dir() / "fs_view";
    if (!std::filesystem::exists(exe)) return;
    dir_ = test::scratch_dir("browser");
    page_ = dir_ / "match.html";
    const auto d = test::data_dir();
    const auto r = run(shell_quote(exe.string()) + " html " + shell_quote((d / "synthetic_game.rcg.gz").string()) +
                       " --overlay " + shell_quote((d / "synthetic_overlay_a.csv").string()) + " --overlay " +
                       shell_quote((d / "synthetic_overlay_b.csv").string()) + " -o " +
                       shell_quote(page_.string()) + " 2>&1");
    if (r.exit_code != 0) {
      setup_error_ = "fs_view html failed: " + r.out;
      return;
    }
  }
  // Chromium runs (about 2 s each) happen on first use: ctest runs each test in its own process.
  static const nlohmann::json& state_at_cycle() {
    if (state_at_cycle_.is_null()) state_at_cycle_ = drawn_state(kHash);
    return state_at_cycle_;
  }
  static std::filesystem::path screenshot() {
    const auto shot = dir_ / "shot.png";
    chromium("--screenshot=" + shell_quote(shot.string()), kHash);
    return shot;
  }
  static void TearDownTestSuite() {
    if (!dir_.empty()) std::filesystem::remove_all(dir_);
  }
  void SetUp() override {
    if (chromium_.empty()) GTEST_SKIP() << "chromium not installed (tools/setup.sh installs it): browser test skipped";
    if (dir_.empty()) GTEST_SKIP() << "fs_view not built in " << test::bin_dir();
    ASSERT_TRUE(setup_error_.empty()) << setup_error_;
  }

  // Runs headless Chromium on the page with `mode` (--dump-dom or --screenshot=...); returns stdout.
  static test::RunResult chromium(const std::string& mode, const std::string& hash) {
    return chromium_url(mode, "file://" + page_.string() + hash);
  }
  static test::RunResult chromium_url(const std::string& mode, const std::string& url) {
    const auto profile = test::scratch_dir("chromium_profile");
    const std::string cmd = "timeout 60 " + shell_quote(chromium_) +
                            " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
                            " --disable-background-networking --disable-component-update --disable-sync"
                            " --hide-scrollbars --force-device-scale-factor=1 --window-size=" +
                            std::to_string(kWidth) + "," + std::to_string(kHeight) + " --user-data-dir=" +
                            shell_quote(profile.string()) + " " + mode + " " + shell_quote(url) + " 2>/dev/null";
    auto r = run(cmd);
    std::filesystem::remove_all(profile);
    return r;
  }

  // The page's report of what it drew, or null (with the reason in setup_error_).
  static nlohmann::json drawn_state(const std::string& hash) {
    return parse_state(chromium("--dump-dom", hash));
  }
  static nlohmann::json parse_state(const test::RunResult& r) {
    const std::string open = "<pre id=\"fs-state\" style=\"display:none\">";
    const auto a = r.out.find(open);
    const auto b = r.out.find("</pre>", a);
    if (r.exit_code != 0 || a == std::string::npos || b == std::string::npos) {
      setup_error_ = "no fs-state element in the dumped DOM (exit " + std::to_string(r.exit_code) +
                     "): " + r.out.substr(0, 400);
      return nullptr;
    }
    return nlohmann::json::parse(unescape_html(r.out.substr(a + open.size(), b - a - open.size())), nullptr,
                                 false);
  }

  static inline std::string chromium_, setup_error_;
  static inline std::filesystem::path dir_, page_;
  static inline nlohmann::json state_at_cycle_;
};

TEST_F(Browser, PageDrawsTheLoggedPositionsAtTheRequestedCycle) {
  auto log = load_rcg(test::data_dir() / "synthetic_game.rcg.gz");
  ASSERT_TRUE(log.ok());
  const ShowFrame& f = log->frames.at(*log->frame_index_at(kCycle));
  const nlohmann::json& s = state_at_cycle();
  ASSERT_TRUE(s.is_object());
  EXPECT_EQ(s["cycle"], kCycle);
  EXPECT_NEAR(s["ball"]["x"].get<double>(), f.ball.pos.x, 1e-3);
  EXPECT_NEAR(s["ball"]["y"].get<double>(), f.ball.pos.y, 1e-3);
  ASSERT_EQ(s["players"].size(), 22u);
  for (const auto& p : s["players"]) {
    const std::string id = p["id"];
    const PlayerState* lp = f.find(id[0], std::stoi(id.substr(1)));
    ASSERT_NE(lp, nullptr) << id;
    EXPECT_NEAR(p["x"].get<double>(), lp->pos.x, 1e-3) << id;
    EXPECT_NEAR(p["y"].get<double>(), lp->pos.y, 1e-3) << id;
    EXPECT_EQ(p["goalie"].get<bool>(), lp->goalie()) << id;
  }
  // Overlay targets of cycle 45 as in the overlay files.
  OverlayTable ov;
  ASSERT_TRUE(ov.add_file(test::data_dir() / "synthetic_overlay_a.csv").ok());
  ASSERT_TRUE(ov.add_file(test::data_dir() / "synthetic_overlay_b.csv").ok());
  const auto rows = ov.at_cycle(kCycle);
  ASSERT_EQ(s["targets"].size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_NEAR(s["targets"][i]["x"].get<double>(), rows[i].target->x, 1e-3);
    EXPECT_NEAR(s["targets"][i]["y"].get<double>(), rows[i].target->y, 1e-3);
  }
  EXPECT_EQ(s["playmode"], log->playmode_at(kCycle));
  EXPECT_EQ(s["teams"][0], "SynthL");
}

TEST_F(Browser, ScreenshotShowsBallAndPlayersAndMatchesTheReference) {
  const auto shot = screenshot();
  const cv::Mat img = cv::imread(shot.string());
  ASSERT_FALSE(img.empty()) << "no screenshot";
  ASSERT_EQ(img.cols, kWidth);
  ASSERT_EQ(img.rows, kHeight);
  const nlohmann::json& s = state_at_cycle();
  ASSERT_TRUE(s.is_object());
  EXPECT_EQ(s["canvas"][1], kCanvasHeight);
  const double ox = s["canvas_offset"][0], oy = s["canvas_offset"][1];
  auto pixel = [&](double x, double y) {
    return img.at<cv::Vec3b>(static_cast<int>(oy + y), static_cast<int>(ox + x));
  };
  const cv::Vec3b ball = pixel(s["ball"]["px"], s["ball"]["py"]);
  EXPECT_GT(int(ball[0]), 230);
  EXPECT_GT(int(ball[1]), 230);
  EXPECT_GT(int(ball[2]), 230);
  const double radius = std::min(16.0, std::max(6.0, 1.1 * s["scale"].get<double>()));  // viewer.js playerRadius
  for (const auto& p : s["players"]) {
    const std::string id = p["id"];
    // Left of the centre, inside the circle, clear of the number.
    const cv::Vec3b c = pixel(p["px"].get<double>() - 0.75 * radius, p["py"]);
    const bool goalie = p["goalie"];
    const cv::Vec3b want = id[0] == 'l' ? (goalie ? cv::Vec3b(120, 220, 60) : cv::Vec3b(20, 200, 240))
                                        : (goalie ? cv::Vec3b(220, 60, 170) : cv::Vec3b(50, 40, 220));
    EXPECT_LT(cv::norm(cv::Vec3d(c) - cv::Vec3d(want)), 40.0) << id << " drawn " << cv::Vec3i(c);
  }
  const auto ref_path = test::data_dir() / "browser_reference_c45.png";
  if (const char* u = std::getenv("FS_UPDATE_REFERENCE"); u && std::string(u) == "1") {
    std::filesystem::copy_file(shot, ref_path, std::filesystem::copy_options::overwrite_existing);
    GTEST_SKIP() << "reference rewritten: " << ref_path;
  }
  const cv::Mat ref = cv::imread(ref_path.string());
  ASSERT_FALSE(ref.empty()) << "missing " << ref_path << " (run with FS_UPDATE_REFERENCE=1)";
  ASSERT_EQ(ref.size(), img.size());
  cv::Mat diff;
  cv::absdiff(img, ref, diff);
  cv::Mat channel_max;
  cv::Mat channels[3];
  cv::split(diff, channels);
  channel_max = cv::max(cv::max(channels[0], channels[1]), channels[2]);
  const double differing = cv::countNonZero(channel_max > 48) / static_cast<double>(img.total());
  const double mean = cv::mean(diff)[0];
  // Tolerance for font hinting and anti-aliasing differences between Chromium builds.
  EXPECT_LT(differing, 0.01) << "pixels differing by > 48 levels: " << differing * 100 << " %";
  EXPECT_LT(mean, 3.0);
  // Small objects (the ball, a player) moved or missing change few pixels overall but most of a 12 x 12 tile.
  const cv::Mat bad = channel_max > 48;
  double worst = 0.0;
  cv::Point worst_at;
  for (int y = 0; y + 12 <= bad.rows; y += 6)
    for (int x = 0; x + 12 <= bad.cols; x += 6) {
      const double f = cv::countNonZero(bad(cv::Rect(x, y, 12, 12))) / 144.0;
      if (f > worst) worst = f, worst_at = {x, y};
    }
  EXPECT_LT(worst, 0.35) << "12x12 tile at " << worst_at << " differs in " << worst * 100 << " % of its pixels";
}

TEST_F(Browser, ServedPageFetchesTheGameFromTheLocalServer) {
  // fs_view serve on a free port, started here (and stopped here, by its pid, with SIGINT).
  int out[2];
  ASSERT_EQ(pipe(out), 0);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, out[1], 1);
  posix_spawn_file_actions_addclose(&fa, out[0]);
  const std::string exe = (test::bin_dir() / "fs_view").string();
  const std::string game = (test::data_dir() / "synthetic_game.rcg.gz").string();
  std::vector<std::string> args = {exe, "serve", game, "--port", "0"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, exe.c_str(), &fa, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&fa);
  close(out[1]);
  std::string line;
  char c = 0;
  while (read(out[0], &c, 1) == 1 && c != '\n') line += c;
  close(out[0]);
  const auto at = line.find("http://127.0.0.1:");
  if (at == std::string::npos) {
    kill(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
    FAIL() << "fs_view serve printed no URL: " << line;
  }
  const std::string url = line.substr(at, line.find(' ', at) - at);
  // The page loads data.json after its load event: give headless Chromium virtual time for the fetch.
  const nlohmann::json s = parse_state(chromium_url("--virtual-time-budget=3000 --dump-dom", url + "#cycle=100"));
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "fs_view serve did not stop cleanly on SIGINT";
  ASSERT_TRUE(s.is_object()) << setup_error_;
  EXPECT_EQ(s["cycle"], 100);
  EXPECT_EQ(s["players"].size(), 22u);
  EXPECT_NEAR(s["ball"]["x"].get<double>(), 80.0 * 100 / 120 - 40, 1e-3);
  EXPECT_EQ(s["score"][0], 1);  // after the goal at cycle 80
  EXPECT_EQ(s["playmode"], "play_on");
}

}  // namespace
}  // namespace fs::viz

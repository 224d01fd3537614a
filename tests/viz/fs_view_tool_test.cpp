// fs_view as a program: exit codes, outputs, no half-written files on bad input.
#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "process.h"
#include "test_data.h"

namespace fs::viz {
namespace {

using test::run;
using test::shell_quote;

class FsViewTool : public ::testing::Test {
 protected:
  void SetUp() override {
    exe_ = test::bin_dir() / "fs_view";
    if (!std::filesystem::exists(exe_)) GTEST_SKIP() << "fs_view not built at " << exe_;
    dir_ = test::scratch_dir("tool");
    ASSERT_FALSE(dir_.empty());
  }
  void TearDown() override {
    if (!dir_.empty()) std::filesystem::remove_all(dir_);
  }
  test::RunResult fs_view(const std::string& args) { return run(shell_quote(exe_.string()) + " " + args + " 2>&1"); }
  std::string data(const char* name) { return shell_quote((test::data_dir() / name).string()); }

  std::filesystem::path exe_, dir_;
};

TEST_F(FsViewTool, PngOfACycleHasTheFieldSize) {
  const auto out = dir_ / "c.png";
  const auto r = fs_view("png " + data("synthetic_game.rcg.gz") + " --cycle 30 --scale 6 --overlay " +
                         data("synthetic_overlay_a.csv") + " -o " + shell_quote(out.string()));
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const cv::Mat img = cv::imread(out.string());
  EXPECT_EQ(img.cols, 690);  // (105 + 2 * 5) * 6
  EXPECT_EQ(img.rows, 468);  // (68 + 2 * 5) * 6
}

TEST_F(FsViewTool, TracesFromCsvAndRcg) {
  for (const char* in : {"synthetic_trace.csv", "rcss19_probe_excerpt.rcg"}) {
    const auto out = dir_ / "t.png";
    const auto r = fs_view("traces " + data(in) + " --from 0 --to 100 -o " + shell_quote(out.string()));
    ASSERT_EQ(r.exit_code, 0) << in << ": " << r.out;
    EXPECT_EQ(cv::imread(out.string()).cols, 920);
  }
}

TEST_F(FsViewTool, HtmlEmbedsTheGame) {
  const auto out = dir_ / "m.html";
  const auto r = fs_view("html " + data("rcss19_bench_excerpt.rcg") + " -o " + shell_quote(out.string()));
  ASSERT_EQ(r.exit_code, 0) << r.out;
  std::ifstream in(out);
  const std::string page((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(page.find("\"format\":\"fs_view/1\""), std::string::npos);
  EXPECT_NE(page.find("BenchL"), std::string::npos);
}

TEST_F(FsViewTool, PlotsACsvTable) {
  const auto table = dir_ / "results.csv";
  std::ofstream(table) << "activation,hidden,mse,std\ntanh,2,0.9,0.05\ntanh,4,0.5,0.04\nlogistic,2,1.0,0.04\n";
  const auto out = dir_ / "plot.png";
  auto r = fs_view("plot " + shell_quote(table.string()) + " --x hidden --y mse --err std --group activation" +
                   " --title 'MSE vs hidden units' --width 640 --height 400 -o " + shell_quote(out.string()));
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(cv::imread(out.string()).cols, 640);
  r = fs_view("plot " + shell_quote(table.string()) + " --x hidden --y nope -o " + shell_quote(out.string()));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.out.find("no column 'nope'"), std::string::npos) << r.out;
}

TEST_F(FsViewTool, BadInputFailsClearlyAndWritesNothing) {
  const auto bad = dir_ / "bad.rcg";
  std::ofstream(bad) << "ULG6\n(playmode 1 play_on)\n(show 2 ((b) 0 zz 0 0))\n";
  const auto out = dir_ / "x.html";
  auto r = fs_view("html " + shell_quote(bad.string()) + " -o " + shell_quote(out.string()));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.out.find("line 3: expected a number for ball y, got 'zz'"), std::string::npos) << r.out;
  EXPECT_TRUE(std::filesystem::is_empty(dir_) || !std::filesystem::exists(out));
  r = fs_view("png " + data("synthetic_game.rcg.gz") + " --cycle 1 --overlay /nonexistent.csv -o " +
              shell_quote(out.string()));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.out.find("/nonexistent.csv"), std::string::npos) << r.out;
  r = fs_view("png " + data("synthetic_game.rcg.gz") + " --cycle 1 --scale 0 -o " + shell_quote(out.string()));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.out.find("scale_px_per_m"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(out));
  for (const auto& e : std::filesystem::directory_iterator(dir_))
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
}

}  // namespace
}  // namespace fs::viz

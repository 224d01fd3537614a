// Runs `fs_eval all --quick --check`: every experiment writes its files and its figures fall in sane ranges.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <string>
#include <vector>

namespace {

namespace stdfs = std::filesystem;

std::string bin_dir() {
  if (const char* d = std::getenv("FS_BIN_DIR"); d && *d) return d;
  std::error_code ec;
  const auto self = stdfs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("build/bin") : self.parent_path().string();
}

// A results CSV: a header of names, then rows of numbers.
struct Csv {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  int rows_n() const { return static_cast<int>(rows.size()); }
  int column(const std::string& n) const {
    for (size_t i = 0; i < names.size(); ++i)
      if (names[i] == n) return static_cast<int>(i);
    ADD_FAILURE() << "no column " << n;
    return 0;
  }
  double at(int r, int c) const { return rows.at(r).at(c); }
};
Csv load(const stdfs::path& p) {
  Csv c;
  std::ifstream in(p);
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string cell;
    std::vector<double> row;
    while (std::getline(ss, cell, ',')) {
      if (header) c.names.push_back(cell);
      else row.push_back(std::stod(cell));
    }
    if (!header) c.rows.push_back(row);
    header = false;
  }
  EXPECT_FALSE(c.names.empty()) << p;
  return c;
}

TEST(FsEvalTool, QuickRunWritesEveryExperimentWithSaneFigures) {
  const stdfs::path exe = stdfs::path(bin_dir()) / "fs_eval";
  if (!stdfs::exists(exe)) GTEST_SKIP() << "fs_eval not built in " << bin_dir();
  const stdfs::path dir = stdfs::path(testing::TempDir()) / "fs_eval_quick";
  stdfs::remove_all(dir);
  const std::string log = (dir.string() + ".log");
  const std::string cmd = exe.string() + " all --quick --check --out " + dir.string() + " > " + log + " 2>&1";
  const int rc = std::system(cmd.c_str());
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  ASSERT_EQ(rc, 0) << text.str();
  for (const char* f : {"fig7.csv", "fig7_ball.png", "fig7_ball_teammates.png", "fig7_modular.png",
                        "fig7_modular_direct.png", "hidden.csv", "hidden.png", "samples.csv", "samples.png",
                        "noise.csv", "smooth.csv", "smooth.png", "update.csv", "observe.csv", "quality.csv",
                        "summary.md"})
    EXPECT_TRUE(stdfs::exists(dir / f) && stdfs::file_size(dir / f) > 40) << f;

  const auto hidden = load(dir / "hidden.csv");
  ASSERT_GE(hidden.rows_n(), 2);
  const int mean = hidden.column("mean_error_m");
  const int units = hidden.column("hidden");
  for (int r = 0; r < hidden.rows_n(); ++r) {
    EXPECT_GT(hidden.at(r, mean), 0.0);
    // One unit underfits (metres of error); from 4 units on the error is below a few metres.
    EXPECT_LT(hidden.at(r, mean), hidden.at(r, units) >= 4 ? 5.0 : 20.0);
  }
  EXPECT_LT(hidden.at(hidden.rows_n() - 1, mean), hidden.at(0, mean));  // 16 hidden units beat 1

  const auto noise = load(dir / "noise.csv");
  ASSERT_EQ(noise.rows_n(), 5);
  const int nm = noise.column("mean_error_m");
  EXPECT_GT(noise.at(4, nm), noise.at(0, nm) - 0.02);

  const auto update = load(dir / "update.csv");
  ASSERT_EQ(update.rows_n(), 2);
  const int um = update.column("mean_error_m");
  EXPECT_GT(update.at(1, um), 0.8 * update.at(0, um));  // off (row 1) not far better than on

  const auto quality = load(dir / "quality.csv");
  ASSERT_EQ(quality.rows_n(), 2);
  EXPECT_GT(quality.at(1, quality.column("mean_error_m")), quality.at(0, quality.column("mean_error_m")));

  // An unknown experiment is a clear error with a non-zero exit.
  const std::string bad = exe.string() + " nonsense --out " + (dir / "bad").string() + " > " + log + " 2>&1";
  EXPECT_NE(std::system(bad.c_str()), 0);
}

}  // namespace

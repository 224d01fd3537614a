// Runs `fs_eval all --quick --check`: every experiment writes its files and its figures fall in sane ranges.
#include <gtest/gtest.h>

#include <unistd.h>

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
// The source tree (FS_TEST_DATA = <source>/tests/data): its shipped formations/data.
stdfs::path source_dir() {
  const char* d = std::getenv("FS_TEST_DATA");
  return stdfs::path(d ? d : "tests/data").parent_path().parent_path();
}

std::string slurp(const stdfs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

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
  const stdfs::path dir = stdfs::path(testing::TempDir()) / ("fs_eval_quick_" + std::to_string(::getpid()));  // checkouts share /tmp
  stdfs::remove_all(dir);
  const std::string log = (dir.string() + ".log");
  // The project's shipped data, named explicitly: the test's working directory is not the source tree.
  const stdfs::path data = source_dir() / "formations/data/normal.csv";
  ASSERT_TRUE(stdfs::exists(data)) << data;
  const std::string cmd = exe.string() + " all --quick --check --data " + data.string() + " --out " + dir.string() +
                          " > " + log + " 2>&1";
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

  ASSERT_TRUE(stdfs::exists(dir / "checks.txt"));
  EXPECT_EQ(slurp(dir / "checks.txt"), "") << "fs_eval's own range checks failed";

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
  const int qm = quality.column("mean_error_m");
  EXPECT_GT(quality.at(0, qm), 0.2);  // the expert data has ~0.4 m placement noise: no net fits it exactly
  EXPECT_LT(quality.at(0, qm), 3.0);
  EXPECT_GT(quality.at(1, qm), 1.5 * quality.at(0, qm));  // the novice set is clearly worse

  const auto summary = slurp(dir / "summary.md");
  EXPECT_NE(summary.find("normal.csv"), std::string::npos) << "summary does not name the data";
  EXPECT_NE(slurp(dir / "quality.md").find("normal_expert.csv"), std::string::npos);
  EXPECT_NE(slurp(dir / "quality.md").find("normal_novice.csv"), std::string::npos);

  // Fig. 7: four variants, vacant space and cover within the half-field, few reversals, agents near the shape.
  const auto fig7 = load(dir / "fig7.csv");
  ASSERT_EQ(fig7.rows_n(), 4);
  for (int r = 0; r < 4; ++r) {
    EXPECT_GT(fig7.at(r, fig7.column("empty_circle_mean_m")), 3.0);
    EXPECT_LT(fig7.at(r, fig7.column("empty_circle_mean_m")), 34.0);
    EXPECT_GE(fig7.at(r, fig7.column("empty_circle_max_m")), fig7.at(r, fig7.column("empty_circle_mean_m")));
    EXPECT_GE(fig7.at(r, fig7.column("cover_dist_mean_m")), 0.0);
    EXPECT_LT(fig7.at(r, fig7.column("cover_dist_mean_m")), 40.0);
    EXPECT_GE(fig7.at(r, fig7.column("reversals_per_agent_100c")), 0.0);
    EXPECT_LT(fig7.at(r, fig7.column("reversals_per_agent_100c")), 50.0);
    EXPECT_LT(fig7.at(r, fig7.column("shape_error_m")), 20.0);
  }
  // The modular formation (row 2) keeps close to the taught shape.
  EXPECT_LT(fig7.at(2, fig7.column("shape_error_m")), 8.0);

  // Fig. 9: errors positive and bounded, all samples not worse than the fewest.
  const auto samples = load(dir / "samples.csv");
  ASSERT_GE(samples.rows_n(), 2);
  const int sm = samples.column("mean_error_m");
  for (int r = 0; r < samples.rows_n(); ++r) {
    EXPECT_GT(samples.at(r, sm), 0.0);
    EXPECT_LT(samples.at(r, sm), 10.0);
    EXPECT_GE(samples.at(r, samples.column("max_error_m")), samples.at(r, sm));
  }
  EXPECT_LE(samples.at(samples.rows_n() - 1, sm), samples.at(0, sm) * 1.05);

  // Fig. 10: two noise levels; the distance per cycle within the 0.5 m cap; noise does not smooth the motion.
  const auto smooth = load(dir / "smooth.csv");
  ASSERT_EQ(smooth.rows_n(), 2);
  for (int r = 0; r < 2; ++r) {
    EXPECT_GT(smooth.at(r, smooth.column("distance_mean_m")), 0.0);
    EXPECT_LE(smooth.at(r, smooth.column("distance_mean_m")), 0.5);
    EXPECT_GE(smooth.at(r, smooth.column("angle_change_mean_deg")), 0.0);
    EXPECT_LT(smooth.at(r, smooth.column("angle_change_mean_deg")), 90.0);
  }
  EXPECT_GE(smooth.at(1, smooth.column("angle_change_mean_deg")), smooth.at(0, smooth.column("angle_change_mean_deg")) - 1.0);

  // SBSP learned back: targets within 0.5 m even at quick sizes; the motion nets still near the targets.
  const auto observe = load(dir / "observe.csv");
  ASSERT_EQ(observe.rows_n(), 3);
  const int om = observe.column("mean_error_m");
  EXPECT_GT(observe.at(0, om), 0.0);
  EXPECT_LT(observe.at(0, om), 0.5);
  EXPECT_GT(observe.at(1, om), 0.0);
  EXPECT_LT(observe.at(1, om), 5.0);
  EXPECT_LT(observe.at(2, om), 5.0);

  // An unknown experiment is a clear error with a non-zero exit.
  const std::string bad = exe.string() + " nonsense --out " + (dir / "bad").string() + " > " + log + " 2>&1";
  EXPECT_NE(std::system(bad.c_str()), 0);
}

}  // namespace

// Runs `fs_eval all --quick --check`: every experiment writes its files and its figures fall in sane ranges.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "fs/learn/snapshot_table.h"

namespace {

namespace stdfs = std::filesystem;

std::string bin_dir() {
  if (const char* d = std::getenv("FS_BIN_DIR"); d && *d) return d;
  std::error_code ec;
  const auto self = stdfs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("build/bin") : self.parent_path().string();
}

// A results CSV read with the snapshot reader (plain numeric columns).
fs::learn::SnapshotTable load(const stdfs::path& p) {
  auto t = fs::learn::SnapshotTable::load_csv(p.string());
  EXPECT_TRUE(t.ok()) << p << ": " << (t.ok() ? "" : t.error().message);
  return t.ok() ? *t : fs::learn::SnapshotTable{};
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
    EXPECT_TRUE(stdfs::exists(dir / f) && stdfs::file_size(dir / f) > 100) << f;

  const auto hidden = load(dir / "hidden.csv");
  ASSERT_GE(hidden.rows(), 2);
  const int mean = hidden.column("mean_error_m");
  for (int r = 0; r < hidden.rows(); ++r) {
    EXPECT_GT(hidden.at(r, mean), 0.0);
    EXPECT_LT(hidden.at(r, mean), 5.0);
  }
  EXPECT_LT(hidden.at(hidden.rows() - 1, mean), hidden.at(0, mean));  // 16 hidden units beat 1

  const auto noise = load(dir / "noise.csv");
  ASSERT_EQ(noise.rows(), 5);
  const int nm = noise.column("mean_error_m");
  EXPECT_GT(noise.at(4, nm), noise.at(0, nm) - 0.02);

  const auto update = load(dir / "update.csv");
  ASSERT_EQ(update.rows(), 2);
  const int um = update.column("mean_error_m");
  EXPECT_GT(update.at(1, um), 0.8 * update.at(0, um));  // off (row 1) not far better than on

  const auto quality = load(dir / "quality.csv");
  ASSERT_EQ(quality.rows(), 2);
  EXPECT_GT(quality.at(1, quality.column("mean_error_m")), quality.at(0, quality.column("mean_error_m")));

  // An unknown experiment is a clear error with a non-zero exit.
  const std::string bad = exe.string() + " nonsense --out " + (dir / "bad").string() + " > " + log + " 2>&1";
  EXPECT_NE(std::system(bad.c_str()), 0);
}

}  // namespace

// Runs the fs_tune binary on a tiny problem: it must write a loadable weight file and print the table.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "fs/assign/mark_weights.h"

namespace fs::assign {
namespace {

namespace stdfs = std::filesystem;

// FS_BIN_DIR when set, else the directory of this test binary (build/bin, where fs_tune is built too).
std::string bin_dir() {
  if (const char* d = std::getenv("FS_BIN_DIR"); d && *d) return d;
  std::error_code ec;
  const auto self = stdfs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("build/bin") : self.parent_path().string();
}

TEST(FsTuneTool, WritesLoadableWeightsAndPrintsTheComparison) {
  const std::string bin = bin_dir();
  if (!stdfs::exists(stdfs::path(bin) / "fs_tune")) GTEST_SKIP() << "fs_tune not built in " << bin;
  const char* bin_dir = bin.c_str();
  const stdfs::path dir = stdfs::path(testing::TempDir()) / ("fs_tune_tool." + std::to_string(::getpid()));  // /tmp is shared by checkouts
  stdfs::remove_all(dir);
  stdfs::create_directories(dir);
  const std::string out = (dir / "w.json").string(), log = (dir / "log.txt").string();
  const std::string cmd =
      (stdfs::path(bin_dir) / "fs_tune").string() +
      " --scenarios-kind kinematic --scenarios 4 --particles 3 --iterations 2 --test-scenarios 4 --threads 2"
      " --seed 3 --out " + out +
      " > " + log + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  auto w = load_mark_weights(out);
  ASSERT_TRUE(w.ok()) << w.error().message;
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  for (const char* needle :
       {"iteration   2", "| PSO weights", "| hand weights", "| greedy nearest", "wrote "})
    EXPECT_NE(text.str().find(needle), std::string::npos) << needle << "\n" << text.str();
  // Bad arguments: clear error, non-zero exit, no output file.
  const std::string bad = (stdfs::path(bin_dir) / "fs_tune").string() + " --particles 0 --out " +
                          (dir / "never.json").string() + " > " + log + " 2>&1";
  EXPECT_NE(std::system(bad.c_str()), 0);
  EXPECT_FALSE(stdfs::exists(dir / "never.json"));
  const std::string bad_kind = (stdfs::path(bin_dir) / "fs_tune").string() + " --scenarios-kind fluid --out " +
                               (dir / "never.json").string() + " > " + log + " 2>&1";
  EXPECT_NE(std::system(bad_kind.c_str()), 0);
  EXPECT_FALSE(stdfs::exists(dir / "never.json"));
}

// The default kind: attacks on the in-process engine with fs_agent defenders (tiny: ~2 s CPU).
TEST(FsTuneTool, EngineScenariosAreTheDefault) {
  const std::string bin = bin_dir();
  if (!stdfs::exists(stdfs::path(bin) / "fs_tune")) GTEST_SKIP() << "fs_tune not built in " << bin;
  const stdfs::path dir = stdfs::path(testing::TempDir()) / ("fs_tune_tool_engine." + std::to_string(::getpid()));
  stdfs::remove_all(dir);
  stdfs::create_directories(dir);
  const std::string out = (dir / "w.json").string(), log = (dir / "log.txt").string();
  const std::string cmd = (stdfs::path(bin) / "fs_tune").string() +
                          " --scenarios 2 --particles 2 --iterations 1 --test-scenarios 2 --threads 2 --seed 3 --out " +
                          out + " > " + log + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  ASSERT_TRUE(load_mark_weights(out).ok());
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  for (const char* needle : {"engine scenarios", "iteration   1", "held-out: 2 / 2", "2 engine attacks",
                             "| PSO weights", "| hand weights", "| greedy nearest", "goals"})
    EXPECT_NE(text.str().find(needle), std::string::npos) << needle << "\n" << text.str();
}

}  // namespace
}  // namespace fs::assign

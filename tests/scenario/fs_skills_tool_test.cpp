// fs_skills' goalie-shot figure from the command line: the line it prints and the options it refuses.
#include <gtest/gtest.h>

#include <unistd.h>

#include <regex>
#include <string>
#include <vector>

#include "../support/child_process.h"

namespace fs::testing {
namespace {

int run_skills(const std::vector<std::string>& args, std::string* out) {
  const std::string file = "/tmp/fs_skills_tool_" + std::to_string(::getpid()) + ".out";
  Child c(bin_dir() + "/fs_skills", args, file);
  const int code = c.wait(std::chrono::seconds(60));
  *out = slurp(file);
  std::filesystem::remove(file);
  return code;
}

TEST(FsSkillsTool, GoalieShotsAfterAPassPrintOneFigureLine) {
  std::string out;
  ASSERT_EQ(run_skills({"--intercept", "0", "--kick", "0", "--goalie-shots", "30", "--after-pass", "--seed", "3"}, &out),
            0)
      << out;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(out, m,
                                std::regex(R"(goalie shots \(30 after a pass, aimed by reach, seed 3\): saved ([0-9.]+) % )"
                                           R"(\(caught (\d+), goals (\d+), back passes 0, (\d+) drawn again\))")))
      << out;
  const double saved = std::stod(m[1]);
  EXPECT_NEAR(saved, 100.0 * (30 - std::stoi(m[3])) / 30.0, 0.051);
  EXPECT_GE(std::stoi(m[3]), 1);
  ASSERT_EQ(run_skills({"--intercept", "0", "--kick", "0", "--goalie-shots", "30", "--after-pass", "--shot-aim",
                        "open-corner", "--seed", "3"},
                       &out),
            0)
      << out;
  EXPECT_NE(out.find("after a pass, open corner, seed 3"), std::string::npos) << out;
}

TEST(FsSkillsTool, AnUnknownAimOrANegativeCountIsRefused) {
  std::string out;
  EXPECT_NE(run_skills({"--goalie-shots", "10", "--shot-aim", "far-post"}, &out), 0);
  EXPECT_NE(out.find("--shot-aim"), std::string::npos) << out;
  EXPECT_NE(run_skills({"--goalie-shots", "-1"}, &out), 0);
  EXPECT_EQ(out.find("goalie shots"), std::string::npos) << out;
}

}  // namespace
}  // namespace fs::testing

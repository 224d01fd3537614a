#include "fs/assign/mark_weights.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace fs::assign {
namespace {

namespace stdfs = std::filesystem;

stdfs::path temp_dir(const std::string& name) {
  const stdfs::path dir = stdfs::path(testing::TempDir()) / ("fs_mark_weights_" + name);
  stdfs::remove_all(dir);
  stdfs::create_directories(dir);
  return dir;
}

void write(const stdfs::path& p, const std::string& text) { std::ofstream(p) << text; }

TEST(MarkWeights, SaveLoadRoundTripIsExactAndLeavesNoTemporary) {
  const auto dir = temp_dir("roundtrip");
  const MarkWeights w{-1.25, 0.1 / 3.0, -0.0625, 12.5, 0.7};
  ASSERT_TRUE(save_mark_weights(w, (dir / "w.json").string(), "a comment").ok());
  auto loaded = load_mark_weights((dir / "w.json").string());
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_EQ(*loaded, w);
  int files = 0;
  for ([[maybe_unused]] const auto& e : stdfs::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1);
}

TEST(MarkWeights, SaveReplacesAnExistingFile) {
  const auto dir = temp_dir("replace");
  const auto path = (dir / "w.json").string();
  ASSERT_TRUE(save_mark_weights(MarkWeights{}, path).ok());
  const MarkWeights w2{-2, -2, -2, 2, 1};
  ASSERT_TRUE(save_mark_weights(w2, path).ok());
  EXPECT_EQ(*load_mark_weights(path), w2);
}

TEST(MarkWeights, SaveErrorsKeepTheOldFile) {
  const auto dir = temp_dir("save_errors");
  const auto path = (dir / "w.json").string();
  ASSERT_TRUE(save_mark_weights(MarkWeights{}, path).ok());
  MarkWeights bad;
  bad.danger = std::nan("");
  auto s = save_mark_weights(bad, path);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().message, "MarkWeights.danger = nan: must be finite");
  EXPECT_EQ(*load_mark_weights(path), MarkWeights{});
  s = save_mark_weights(MarkWeights{}, (dir / "no" / "such" / "dir.json").string());
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("cannot create"), std::string::npos) << s.error().message;
}

TEST(MarkWeights, LoadErrorsNameFileAndField) {
  const auto dir = temp_dir("load_errors");
  const auto path = (dir / "w.json").string();
  const std::string src = "mark weights '" + path + "': ";

  auto r = load_mark_weights((dir / "missing.json").string());
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message,
            "mark weights '" + (dir / "missing.json").string() + "': cannot open: No such file or directory");

  write(path, "{\"format\": \"fs-mark-weights\", ");
  r = load_mark_weights(path);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message.rfind(src + "not valid JSON", 0), 0u) << r.error().message;

  write(
      path,
      R"({"format":"fs-mark-weights","version":1,"weights":{"agent_to_opponent":-1,"opponent_to_goal":0,"opponent_to_ball":0}})");
  r = load_mark_weights(path);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, src + "missing field 'weights.danger'");

  write(
      path,
      R"({"format":"fs-mark-weights","version":1,"weights":{"agent_to_opponent":-1,"opponent_to_goal":0,"opponent_to_ball":0,"danger":"high"}})");
  r = load_mark_weights(path);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, src + "field 'weights.danger' must be a number");

  write(
      path,
      R"({"format":"fs-mark-weights","version":1,"weights":{"agent_to_opponent":-1,"opponent_to_goal":0,"opponent_to_ball":0,"danger":1,"dangr":2}})");
  r = load_mark_weights(path);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, src + "unknown field 'weights.dangr'");

  write(path, R"({"format":"something-else","version":1,"weights":{}})");
  r = load_mark_weights(path);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, src + "field 'format' must be \"fs-mark-weights\"");

  write(path, R"({"format":"fs-mark-weights","version":2,"weights":{}})");
  r = load_mark_weights(path);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, src + "field 'version' must be 1");

  write(path, R"([1, 2])");
  r = load_mark_weights(path);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, src + "top level must be a JSON object");
}

}  // namespace
}  // namespace fs::assign

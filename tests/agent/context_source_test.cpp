#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "fs/agent/context_source.h"

namespace fs::agent {
namespace {

world::WorldModel world_with(rcss::PlayMode mode, world::SideId side, Vector2D ball_global) {
  world::WorldModel wm;
  wm.on_init(side, 6, mode, "T", false);
  wm.update_body({});
  world::FullstatePercept fs;
  fs.play_mode = mode;
  fs.ball_pos = ball_global;
  world::FullstatePlayer me;
  me.side = side;
  me.unum = 6;
  me.pos = ball_global + Vector2D{-2.0, 0.0};
  fs.players.push_back(me);
  wm.update_fullstate(fs);
  return wm;
}

TEST(ContextSource, BuiltInMappingFollowsThePlayMode) {
  ContextSource s;
  EXPECT_FALSE(s.uses_machine());
  EXPECT_EQ(s.update(world_with(rcss::PlayMode::BeforeKickOff, world::SideId::Left, {})), "before_kick_off");
  EXPECT_EQ(s.update(world_with(rcss::PlayMode::PlayOn, world::SideId::Left, {})), "play_on");
  EXPECT_EQ(s.update(world_with(rcss::PlayMode::KickIn_Right, world::SideId::Right, {})), "our_set_play");
  EXPECT_EQ(s.update(world_with(rcss::PlayMode::KickIn_Right, world::SideId::Left, {})), "their_set_play");
}

TEST(ContextSource, GameStateIsInOurFrameWithBallControl) {
  // Right side: global ball (20, 5) is (-20, -5) in our frame; we are 2 m from it, nobody else known.
  const auto g = ContextSource::game_state(world_with(rcss::PlayMode::PlayOn, world::SideId::Right, {20.0, 5.0}));
  EXPECT_NEAR(g.ball.x, -20.0, 1e-9);
  EXPECT_NEAR(g.ball.y, -5.0, 1e-9);
  EXPECT_EQ(g.our_side, rcss::Side::Right);
  EXPECT_EQ(g.ball_control, context::BallControl::Ours);
}

TEST(ContextSource, LoadsTheProjectsContextModel) {
  // The repository's formations/contexts.json (FS_TEST_DATA = <source>/tests/data).
  const char* data = std::getenv("FS_TEST_DATA");
  const std::filesystem::path file = std::filesystem::path(data ? data : "tests/data") / "../../formations/contexts.json";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "no " << file;
  auto s = ContextSource::load(file.string());
  ASSERT_TRUE(s.ok()) << s.error().to_string();
  EXPECT_TRUE(s->uses_machine());
  const std::string first = s->update(world_with(rcss::PlayMode::PlayOn, world::SideId::Left, {30.0, 0.0}));
  EXPECT_FALSE(first.empty());
  auto bad = ContextSource::load("/nonexistent/contexts.json");
  EXPECT_FALSE(bad.ok());
}

TEST(ContextSource, NormalOnlyBaselineNeverLeavesNormal) {
  // formations/contexts-normal-only.json (tools/start.sh --formation learned-base): one context, no transitions.
  const char* data = std::getenv("FS_TEST_DATA");
  const std::filesystem::path file =
      std::filesystem::path(data ? data : "tests/data") / "../../formations/contexts-normal-only.json";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "no " << file;
  auto s = ContextSource::load(file.string());
  ASSERT_TRUE(s.ok()) << s.error().to_string();
  EXPECT_TRUE(s->uses_machine());
  for (const auto mode : {rcss::PlayMode::BeforeKickOff, rcss::PlayMode::PlayOn, rcss::PlayMode::KickIn_Left,
                          rcss::PlayMode::CornerKick_Right, rcss::PlayMode::PlayOn})
    for (const double x : {-45.0, 0.0, 45.0})
      EXPECT_EQ(s->update(world_with(mode, world::SideId::Left, {x, 10.0})), "normal");
}

TEST(ContextSource, ShippedContextFilesLoad) {
  // Every contexts*.json in formations/ (the default, the learned-base baseline, the wider mark context of the
  // marking comparison) must stay loadable: series and docs refer to them by name.
  const char* data = std::getenv("FS_TEST_DATA");
  const std::filesystem::path dir = std::filesystem::path(data ? data : "tests/data") / "../../formations";
  if (!std::filesystem::exists(dir / "contexts.json")) GTEST_SKIP() << "no " << dir;
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("contexts", 0) != 0 || e.path().extension() != ".json") continue;
    ++files;
    auto s = ContextSource::load(e.path().string());
    EXPECT_TRUE(s.ok()) << name << ": " << s.error().to_string();
  }
  EXPECT_GE(files, 3);
}

}  // namespace
}  // namespace fs::agent

#include "fs/viz/replay_page.h"

#include <gtest/gtest.h>

#include "fs/viz/field_scenes.h"
#include "fs/viz/rcg_parser.h"
#include "test_data.h"

namespace fs::viz {
namespace {

TEST(ReplayPage, GameJsonHoldsFramesModesTeamsAndOverlay) {
  auto log = load_rcg(test::data_dir() / "rcss19_probe_excerpt.rcg");
  ASSERT_TRUE(log.ok());
  OverlayTable ov;
  ASSERT_TRUE(ov.add_csv("cycle,side,unum,context,target_x,target_y,mark_side,mark_unum,leader\n"
                         "9,l,2,attack,1.5,-2,r,1,1\n",
                         "m")
                  .ok());
  const auto j = ReplayPage::game_json(*log, &ov, "probe.rcg");
  EXPECT_EQ(j["format"], "fs_view/1");
  EXPECT_EQ(j["version"], 6);
  ASSERT_EQ(j["frames"].size(), 1u);
  const auto& f = j["frames"][0];
  EXPECT_EQ(f[0], 9);
  EXPECT_DOUBLE_EQ(f[1].get<double>(), 1.517);  // rounded to 1 mm
  EXPECT_EQ(f[3].size(), 3u);                   // l1, l2, r1 connected; the 19 idle players (state 0) left out
  EXPECT_EQ(f[3][0][5], 9);                     // goalie state bits
  EXPECT_EQ(j["playmodes"][2][1], "free_kick_fault_l");
  EXPECT_EQ(j["teams"][0][1], "TestTeam");
  const auto& row = j["overlay"]["9"][0];
  EXPECT_EQ(row[0], "l");
  EXPECT_EQ(row[2], "attack");
  EXPECT_DOUBLE_EQ(row[3].get<double>(), 1.5);
  EXPECT_EQ(row[5], "r");
  EXPECT_EQ(row[7], 1);
  EXPECT_TRUE(ReplayPage::game_json(*log, nullptr, "x")["overlay"].is_null());
}

TEST(ReplayPage, HtmlIsSelfContainedAndEscapesTheData) {
  GameLog log;
  log.frames.push_back(ShowFrame{});
  log.teams.push_back({0, "</script><b>", "R&D", 0, 0});
  const std::string page = ReplayPage::html(ReplayPage::game_json(log, nullptr, "a<b>.rcg"), "a<b>.rcg");
  EXPECT_NE(page.find("<title>fs_view: a&lt;b&gt;.rcg</title>"), std::string::npos);
  EXPECT_EQ(page.find("</script><b>"), std::string::npos);  // cannot close the data element early
  EXPECT_NE(page.find("\\u003c/script>\\u003cb>"), std::string::npos);
  EXPECT_EQ(page.find("@FS_GAME_JSON@"), std::string::npos);
  EXPECT_EQ(page.find("/*@FS_VIEWER_JS@*/"), std::string::npos);
  EXPECT_NE(page.find("function drawField"), std::string::npos);  // viewer.js embedded
  EXPECT_NE(page.find("#controls"), std::string::npos);           // viewer.css embedded
  EXPECT_EQ(page.find("http://"), std::string::npos);             // no network references
  EXPECT_EQ(page.find("https://"), std::string::npos);
  const std::string served = ReplayPage::html(nullptr, "big.rcg");
  EXPECT_NE(served.find(">null</script>"), std::string::npos);  // page fetches data.json instead
}

TEST(FieldScenes, CyclePictureDrawsTheBallOfThatCycle) {
  auto log = load_rcg(test::data_dir() / "synthetic_game.rcg.gz");
  ASSERT_TRUE(log.ok());
  auto canvas = render_cycle_picture(*log, 60, nullptr);
  ASSERT_TRUE(canvas.ok()) << canvas.error().message;
  const Vector2D ball = log->frames[60].ball.pos;
  const cv::Point2d p = canvas->to_pixel(ball);
  EXPECT_EQ(canvas->image().at<cv::Vec3b>(int(p.y), int(p.x)), cv::Vec3b(255, 255, 255));
  const cv::Point2d other = canvas->to_pixel(log->frames[10].ball.pos);
  EXPECT_NE(canvas->image().at<cv::Vec3b>(int(other.y), int(other.x)), cv::Vec3b(255, 255, 255));
  EXPECT_FALSE(render_cycle_picture(GameLog{}, 0, nullptr).ok());
}

TEST(FieldScenes, TracesPictureNeedsFramesInRange) {
  auto log = load_rcg(test::data_dir() / "synthetic_game.rcg.gz");
  ASSERT_TRUE(log.ok());
  EXPECT_TRUE(render_traces_picture(*log, 10, 50).ok());
  EXPECT_FALSE(render_traces_picture(*log, 500, 600).ok());
  EXPECT_FALSE(render_traces_picture(*log, 50, 10).ok());
}

}  // namespace
}  // namespace fs::viz

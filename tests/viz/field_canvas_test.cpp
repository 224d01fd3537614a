#include "fs/viz/field_canvas.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "fs/viz/line_plot.h"

namespace fs::viz {
namespace {

std::filesystem::path temp_png(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("fs_viz_" + name + "_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + ".png");
}

PlayerMark mark(char side, Vector2D pos, std::optional<double> body = std::nullopt, bool goalie = false) {
  PlayerMark m;
  m.side = side;
  m.pos = pos;
  m.body_deg = body;
  m.goalie = goalie;
  return m;
}

FieldCanvasOptions canvas_options(double scale, double margin) {
  FieldCanvasOptions o;
  o.scale_px_per_m = scale;
  o.margin_m = margin;
  return o;
}

cv::Vec3b at(const cv::Mat& img, cv::Point2d p) {
  return img.at<cv::Vec3b>(static_cast<int>(p.y), static_cast<int>(p.x));
}

TEST(FieldCanvas, SizeFollowsScaleAndMargin) {
  FieldCanvas c(canvas_options(8.0, 5.0));
  EXPECT_EQ(c.width_px(), 920);
  EXPECT_EQ(c.height_px(), 624);
  FieldCanvas d(canvas_options(4.0, 0.0));
  EXPECT_EQ(d.width_px(), 420);
  EXPECT_EQ(d.height_px(), 272);
  EXPECT_DOUBLE_EQ(d.to_pixel({0, 0}).x, 210.0);
  EXPECT_DOUBLE_EQ(d.to_pixel({-52.5, -34}).y, 0.0);
}

TEST(FieldCanvas, RejectsBadOptions) {
  EXPECT_FALSE(canvas_options(0, 5).validate().ok());
  EXPECT_NE(canvas_options(8, -1).validate().error().message.find("margin_m"), std::string::npos);
  EXPECT_THROW(FieldCanvas(canvas_options(1000, 5)), std::invalid_argument);
}

TEST(FieldCanvas, DrawsLinesWhereTheFieldHasThem) {
  FieldCanvas c;
  const auto white = [](cv::Vec3b v) { return v[0] > 200 && v[1] > 200 && v[2] > 200; };
  EXPECT_TRUE(white(at(c.image(), c.to_pixel({0, 20}))));            // halfway line
  EXPECT_TRUE(white(at(c.image(), c.to_pixel({9.15, 0}))));          // centre circle
  EXPECT_TRUE(white(at(c.image(), c.to_pixel({-36, 10}))));          // left penalty area front line
  EXPECT_FALSE(white(at(c.image(), c.to_pixel({20, 20}))));          // open grass
  const cv::Vec3b goal = at(c.image(), c.to_pixel({53.7, 0}));       // inside the right goal
  EXPECT_LT(goal[1], 100);
}

TEST(FieldCanvas, BallAndPlayersLandOnTheirPixels) {
  FieldCanvas c;
  c.draw_ball({10, -5});
  c.draw_player(mark('l', {-20, 15}));
  c.draw_player(mark('r', {30, 10}, std::nullopt, true));
  const cv::Vec3b ball = at(c.image(), c.to_pixel({10, -5}));
  EXPECT_EQ(ball, cv::Vec3b(255, 255, 255));
  const cv::Vec3b ball_out = at(c.image(), c.to_pixel({12, -5}));  // 2 m away: grass
  EXPECT_NE(ball_out, cv::Vec3b(255, 255, 255));
  const Rgb l = TeamColors::kLeft, rg = TeamColors::kRightGoalie;
  EXPECT_EQ(at(c.image(), c.to_pixel({-20, 15})), cv::Vec3b(l.b, l.g, l.r));
  EXPECT_EQ(at(c.image(), c.to_pixel({30, 10})), cv::Vec3b(rg.b, rg.g, rg.r));
}

TEST(FieldCanvas, BodyTickPointsAlongTheBody) {
  FieldCanvas c;
  c.draw_player(mark('l', {0, 20}, 90.0));  // facing +y (down)
  const auto dark = [](cv::Vec3b v) { return v[0] < 80 && v[1] < 80 && v[2] < 80; };
  EXPECT_TRUE(dark(at(c.image(), c.to_pixel({0, 21.8}))));   // tick just outside the circle, below
  EXPECT_FALSE(dark(at(c.image(), c.to_pixel({0, 18.2}))));  // nothing above
}

TEST(FieldCanvas, SavesPngAtomically) {
  FieldCanvas c(canvas_options(5.0, 5.0));
  c.draw_trace({{-30, 0}, {-20, 5}, {-10, 0}}, TraceStyle{Rgb{0, 0, 255}});
  c.draw_arrow({0, 0}, {10, 10}, {255, 0, 0});
  c.draw_text({-50, -30}, "label");
  c.draw_legend({{"left", TeamColors::kLeft}, {"right", TeamColors::kRight}});
  const auto path = temp_png("field");
  ASSERT_TRUE(c.save_png(path).ok());
  const cv::Mat back = cv::imread(path.string());
  ASSERT_FALSE(back.empty());
  EXPECT_EQ(back.cols, c.width_px());
  EXPECT_EQ(back.rows, c.height_px());
  EXPECT_EQ(cv::norm(back, c.image(), cv::NORM_INF), 0.0);  // lossless
  for (const auto& e : std::filesystem::directory_iterator(path.parent_path()))
    EXPECT_EQ(e.path().string().find(path.string() + ".tmp"), std::string::npos) << "left " << e.path();
  std::filesystem::remove(path);
  EXPECT_FALSE(c.save_png("/nonexistent-dir/x.png").ok());
}

TEST(FieldCanvas, TraceEndMarksAreFilledAtTheEnd) {
  FieldCanvas c;
  const Rgb blue{0, 0, 255};
  c.draw_trace({{-30, 0}, {-20, 0}, {-10, 0}}, TraceStyle{blue});
  EXPECT_EQ(at(c.image(), c.to_pixel({-10, 0})), cv::Vec3b(255, 0, 0));
  // The faded start segment is closer to the grass than the end segment.
  const cv::Vec3b start = at(c.image(), c.to_pixel({-28, 0}));
  const cv::Vec3b end = at(c.image(), c.to_pixel({-12, 0}));
  EXPECT_GT(end[0], start[0]);
}

TEST(LinePlot, MapsDataToPixelsAndDrawsSeries) {
  LinePlotOptions o;
  o.width_px = 640;
  o.height_px = 400;
  o.title = "err vs hidden";
  o.x_label = "hidden";
  o.y_label = "MSE";
  LinePlot plot(o);
  ASSERT_TRUE(plot.add_series("tanh", {2, 4, 8, 16}, {0.9, 0.5, 0.4, 0.38}, {0.05, 0.04, 0.03, 0.02}).ok());
  ASSERT_TRUE(plot.add_series("logistic", {2, 4, 8, 16}, {1.0, 0.6, 0.45, 0.41}).ok());
  const cv::Mat img = plot.render();
  EXPECT_EQ(img.cols, 640);
  EXPECT_EQ(img.rows, 400);
  // The first series' colour sits on its second data point.
  const cv::Point2d p = plot.data_to_pixel(4, 0.5);
  const Rgb c = plot.series()[0].color;
  EXPECT_EQ(img.at<cv::Vec3b>(int(std::lround(p.y)), int(std::lround(p.x))), cv::Vec3b(c.b, c.g, c.r));
  // Higher y is higher up.
  EXPECT_LT(plot.data_to_pixel(4, 0.9).y, plot.data_to_pixel(4, 0.4).y);
  const auto path = temp_png("plot");
  ASSERT_TRUE(plot.save_png(path).ok());
  EXPECT_EQ(cv::imread(path.string()).cols, 640);
  std::filesystem::remove(path);
}

TEST(LinePlot, RejectsBadSeries) {
  LinePlot plot;
  EXPECT_FALSE(plot.add_series("a", {1, 2}, {1}).ok());
  EXPECT_FALSE(plot.add_series("b", {1}, {NAN}).ok());
  EXPECT_FALSE(plot.add_series("c", {1}, {1}, {-1}).ok());
  LinePlotOptions lo;
  lo.log_y = true;
  LinePlot logp(lo);
  EXPECT_NE(logp.add_series("d", {1}, {0}).error().message.find("log y"), std::string::npos);
  EXPECT_TRUE(logp.add_series("e", {1, 2}, {1e-3, 10}).ok());
  EXPECT_FALSE(logp.render().empty());
  LinePlotOptions tiny;
  tiny.width_px = 10;
  EXPECT_THROW(LinePlot{tiny}, std::invalid_argument);
  EXPECT_FALSE(LinePlot().render().empty());  // empty axes
}

}  // namespace
}  // namespace fs::viz

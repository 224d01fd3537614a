// EditorView and Preview: pixel <-> field mapping, what the picture shows (players, ball, preview markers,
// status bar), and the Delaunay preview following the rows.
#include <gtest/gtest.h>

#include "fs/edit/editor_view.h"
#include "test_files.h"

namespace fs::edit {
namespace {

Session session_of(int n, const std::string& name) {
  const auto dir = test::scratch(name);
  const std::string csv = (dir / "v.csv").string();
  EXPECT_TRUE(test::rows(n).save_csv(csv).ok());
  auto s = Session::create(*Document::open(csv));
  EXPECT_TRUE(s.ok());
  return std::move(*s);
}

cv::Vec3b at(const cv::Mat& img, cv::Point2d p) { return img.at<cv::Vec3b>(static_cast<int>(p.y), static_cast<int>(p.x)); }

double distance(cv::Vec3b a, viz::Rgb b) { return cv::norm(cv::Vec3d(a) - cv::Vec3d(b.b, b.g, b.r)); }

TEST(EditorView, MapsPixelsToTheFieldAndBack) {
  const EditorView v;
  EXPECT_EQ(v.width_px(), 920);
  EXPECT_EQ(v.height_px(), 624 + EditorView::kStatusBarPx);
  for (const Vector2D p : {Vector2D{0, 0}, Vector2D{-52.5, 34}, Vector2D{13.3, -7.9}}) {
    const cv::Point2d px = v.to_pixel(p);
    const Vector2D back = v.to_field(static_cast<int>(px.x), static_cast<int>(px.y));
    EXPECT_NEAR(back.x, p.x, 0.5 / 8 + 1e-9);
    EXPECT_NEAR(back.y, p.y, 0.5 / 8 + 1e-9);
  }
  EXPECT_NEAR(v.to_field(460, 312).x, 0.0625, 1e-9);  // pixel centre (460.5, 312.5): 1/16 m past the centre spot
}

TEST(EditorView, DrawsPlayersBallPreviewAndStatus) {
  Session s = session_of(5, "view");
  Preview p;
  p.update(s.editor(), s.rows_revision());
  ASSERT_EQ(p.delaunay_samples(), 5);
  // the ball moved off the sample: Delaunay's positions differ from the snapshot's
  s.mouse_down(s.editor().current().ball);
  s.mouse_up({-10.0, 1.0});
  const EditorView v;
  const cv::Mat img = v.render(s, p);
  ASSERT_EQ(img.cols, v.width_px());
  ASSERT_EQ(img.rows, v.height_px());
  const learn::Snapshot& cur = s.editor().current();
  for (int u = 2; u <= learn::kNumAgents; ++u) {
    const cv::Point2d c = v.to_pixel(cur.players[u - 1]) + cv::Point2d(0, -7);  // above the number
    EXPECT_LT(distance(at(img, c), viz::TeamColors::kLeft), 40.0) << "player " << u;
  }
  EXPECT_GT(at(img, v.to_pixel(cur.ball))[0], 230);  // white ball
  const auto d = p.delaunay(cur.ball);
  ASSERT_TRUE(d.has_value());
  // the samples are affine in the ball, so inside them the interpolation is exact
  for (int u = 1; u <= learn::kNumAgents; ++u) {
    EXPECT_NEAR((*d)[u - 1].x, -50.0 + 9.0 * u + cur.ball.x / 4, 1e-6) << u;
    EXPECT_NEAR((*d)[u - 1].y, (u % 2 ? 1.0 : -1.0) * 2.0 * u + cur.ball.y / 2, 1e-6) << u;
  }
  int orange = 0;
  for (int u = 1; u <= learn::kNumAgents; ++u) {
    const cv::Point2d c = v.to_pixel((*d)[u - 1]) + cv::Point2d(4, 4);  // on the cross's arm
    orange += distance(at(img, c), EditorView::kDelaunayColor) < 60.0;
  }
  EXPECT_GE(orange, 9);
  // status bar: dark, with light text
  const cv::Mat bar = img(cv::Rect(0, 624, img.cols, EditorView::kStatusBarPx));
  EXPECT_LT(cv::mean(bar)[1], 80);
  EXPECT_GT(cv::countNonZero(bar.reshape(1) > 200), 200);
  // preview off: no orange crosses
  s.run(Command::kTogglePreview);
  const cv::Mat off = v.render(s, p);
  int still = 0;
  for (int u = 1; u <= learn::kNumAgents; ++u)
    still += distance(at(off, v.to_pixel((*d)[u - 1]) + cv::Point2d(4, 4)), EditorView::kDelaunayColor) < 60.0;
  EXPECT_EQ(still, 0);
}

TEST(Preview, DelaunayFollowsTheRowsAndNetsLoadOrFailClearly) {
  Session s = session_of(2, "preview");
  Preview p;
  p.update(s.editor(), s.rows_revision());
  EXPECT_FALSE(p.delaunay({0, 0}).has_value());  // 2 rows: no triangle
  s.run(Command::kMirror);
  s.run(Command::kAdd);
  p.update(s.editor(), s.rows_revision());
  ASSERT_EQ(p.delaunay_samples(), 3);
  const learn::Snapshot& r2 = s.editor().row(2);
  EXPECT_NEAR((*p.delaunay(r2.ball))[4].y, r2.players[4].y, 1e-9);  // at a sample: the sample
  EXPECT_FALSE(p.nets({0, 0}).has_value());
  const auto bad = p.load_nets("/nonexistent/w.fsw");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("w.fsw"), std::string::npos);
  const auto w = test::test_data("x").parent_path().parent_path().parent_path() / "formations/weights/normal.fsw";
  ASSERT_TRUE(p.load_nets(w.string()).ok()) << w;
  const auto t = p.nets({0, 0});
  ASSERT_TRUE(t.has_value());
  EXPECT_LT((*t)[0].x, -40.0);  // the goalie stays home
  EXPECT_EQ(p.nets_name(), "normal.fsw");
}

}  // namespace
}  // namespace fs::edit

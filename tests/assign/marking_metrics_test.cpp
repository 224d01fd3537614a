#include "fs/assign/marking_metrics.h"

#include <gtest/gtest.h>

namespace fs::assign {
namespace {

// Opponent A at (-40, 0) (dangerous, marking point (-41.5, 0)); opponent B at (-10, 30) (not dangerous,
// marking point 1.5 m toward our goal).
MarkingFrame frame(std::vector<Vector2D> ours) {
  return MarkingFrame{std::move(ours), {{-40, 0}, {-10, 30}}, {-40, 0}};
}

TEST(MarkingMetrics, CountsMarkersWithinTheRadius) {
  MarkingMetricOptions o;
  const auto f = frame({{-41.5, 1.9}, {-41.5, -2.1}, {-30, 0}});
  EXPECT_EQ(marker_count(f, 0, o), 1);
  EXPECT_EQ(marker_count(f, 1, o), 0);
  EXPECT_EQ(most_dangerous_opponent(f, o), 0);
  EXPECT_GE(danger_priority({-40, 0}, o.geometry), o.danger_threshold);
  EXPECT_LT(danger_priority({-10, 30}, o.geometry), o.danger_threshold);
}

TEST(MarkingMetrics, TimeToMarkUnmarkedAndDoubleMarking) {
  MarkingMetricOptions o;
  const Vector2D b_mark = marking_point({-10, 30}, o.geometry);
  std::vector<MarkingFrame> frames = {
      frame({{-30, 0}, {0, 0}}),        // t0: nobody marked
      frame({{-36, 0}, {0, 0}}),        // t1: still not
      frame({{-41, 0}, {-41.5, 0.5}}),  // t2: A marked twice
      frame({{-41, 0}, b_mark}),        // t3: A and B marked once each
  };
  EXPECT_EQ(time_to_mark_most_dangerous(frames, o), 2);
  EXPECT_EQ(unmarked_dangerous_per_cycle(frames, o), (std::vector<int>{1, 1, 0, 0}));
  EXPECT_EQ(double_marked_per_cycle(frames, o), (std::vector<int>{0, 0, 1, 0}));
  const MarkingMetrics m = compute_marking_metrics(frames, o);
  EXPECT_EQ(m.cycles, 4);
  EXPECT_EQ(m.time_to_mark_most_dangerous, 2);
  EXPECT_DOUBLE_EQ(m.mean_unmarked_dangerous, 0.5);
  EXPECT_DOUBLE_EQ(m.mean_double_marked, 0.25);
  EXPECT_DOUBLE_EQ(m.all_marked_fraction, 0.25);
  EXPECT_TRUE(m.all_marked_at_end);
}

TEST(MarkingMetrics, NeverMarkedCountsTheWholeRun) {
  MarkingMetricOptions o;
  std::vector<MarkingFrame> frames(5, frame({{0, 0}}));
  EXPECT_EQ(time_to_mark_most_dangerous(frames, o), 5);
  EXPECT_EQ(compute_marking_metrics({}, o).time_to_mark_most_dangerous, 0);
  // One of ours against two opponents: "all marked" means the one markable opponent is marked.
  std::vector<MarkingFrame> one = {frame({{-41.5, 0}})};
  EXPECT_TRUE(compute_marking_metrics(one, o).all_marked_at_end);
}

TEST(MarkingMetrics, ValidateNamesTheField) {
  MarkingMetricOptions o;
  o.mark_radius = 0;
  ASSERT_FALSE(o.validate().ok());
  EXPECT_EQ(o.validate().error().message,
            "MarkingMetricOptions.mark_radius = 0.000000: must be finite and > 0");
  o = {};
  o.danger_threshold = 1.5;
  EXPECT_EQ(o.validate().error().message,
            "MarkingMetricOptions.danger_threshold = 1.500000: must be in [0, 1]");
}

}  // namespace
}  // namespace fs::assign

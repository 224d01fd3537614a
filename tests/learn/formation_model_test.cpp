#include "fs/learn/formation_model.h"

#include <gtest/gtest.h>

#include "fs/learn/delaunay_formation.h"
#include "fs/learn/formation_eval.h"
#include "fs/learn/formation_trainer.h"
#include "test_util.h"

namespace fs::learn {
namespace {

TrainResult train_small(const std::string& scheme, Activation a, int ensemble = 1) {
  const SnapshotTable t = test::synthetic_table(60);
  TrainOptions o;
  o.hidden = 5;
  o.activation = a;
  o.ensemble = ensemble;
  o.lm.max_epochs = 8;
  o.threads = 2;
  auto r = train_formation(*Scheme::builtin(scheme), t, SnapshotTable(t.columns()), o);
  EXPECT_TRUE(r.ok()) << r.error().message;
  return std::move(*r);
}

TEST(FormationModel, MatchesTheDoublePrecisionNetsFollowingTheDag) {
  for (Activation a : {Activation::kTanh, Activation::kLogistic}) {
    const TrainResult r = train_small("modular", a, 2);
    auto m = FormationModel::create(r.weights);
    ASSERT_TRUE(m.ok()) << m.error().message;
    EXPECT_TRUE(m->extra_features().empty());
    for (Vector2D ball : {Vector2D{0, 0}, Vector2D{-40, 20}, Vector2D{51, -33}}) {
      const Targets want = test::reference_targets(r.weights, ball), got = m->targets({ball});
      for (int u = 1; u <= kNumAgents; ++u) {
        EXPECT_NEAR(got[u - 1].x, want[u - 1].x, 2e-3) << "agent " << u;
        EXPECT_NEAR(got[u - 1].y, want[u - 1].y, 2e-3) << "agent " << u;
        EXPECT_EQ(m->target(u, {ball}), got[u - 1]);
      }
    }
  }
}

TEST(FormationModel, ObservedColumnFeaturesComeThroughExtra) {
  const TrainResult r = train_small("modular_direct", Activation::kTanh);
  auto m = FormationModel::create(r.weights);
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(m->extra_features(), (std::vector<std::string>{"p4_x", "p4_y", "p7_x", "p7_y", "p10_x", "p10_y"}));
  const std::vector<double> a{-30, 10, 0, 0, 20, 0}, b{-30, -10, 0, 0, 20, 0};
  // Agent 5 follows agent 4's observed position: moving it changes 5, not the leader 4.
  EXPECT_NE(m->target(5, {{0, 0}, a}), m->target(5, {{0, 0}, b}));
  EXPECT_EQ(m->target(4, {{0, 0}, a}), m->target(4, {{0, 0}, b}));
}

TEST(DelaunayFormation, InterpolatesInsideAndTakesTheNearestSampleOutside) {
  std::vector<std::string> cols{"ball_x", "ball_y"};
  for (int u = 1; u <= kNumAgents; ++u) {
    cols.push_back(agent_column(u, 'x'));
    cols.push_back(agent_column(u, 'y'));
  }
  SnapshotTable t(cols);
  // Four corners of a square; agent u at (ball_x + u, ball_y): linear, so interpolation is exact inside.
  for (Vector2D b : {Vector2D{0, 0}, Vector2D{10, 0}, Vector2D{0, 10}, Vector2D{10, 10}}) {
    std::vector<double> row{b.x, b.y};
    for (int u = 1; u <= kNumAgents; ++u) {
      row.push_back(b.x + u);
      row.push_back(b.y);
    }
    t.add_row(row);
  }
  auto d = DelaunayFormation::create(t);
  ASSERT_TRUE(d.ok()) << d.error().message;
  EXPECT_EQ(d->num_triangles(), 2);
  const Targets in = d->targets({{3.0, 7.5}});
  for (int u = 1; u <= kNumAgents; ++u) {
    EXPECT_NEAR(in[u - 1].x, 3.0 + u, 1e-9);
    EXPECT_NEAR(in[u - 1].y, 7.5, 1e-9);
  }
  const Targets out = d->targets({{30.0, 12.0}});  // outside the hull: nearest sample (10, 10)
  EXPECT_NEAR(out[0].x, 11.0, 1e-12);
  EXPECT_NEAR(out[0].y, 10.0, 1e-12);
  auto e = evaluate(*d, t);
  ASSERT_TRUE(e.ok());
  EXPECT_NEAR(e->all.mean_error_m, 0.0, 1e-9);
}

TEST(Evaluate, ComputesEquationOneAndSkipsMissing) {
  // A constant function against two rows: errors 3-4-5 triangles.
  struct Const : FormationFunction {
    std::vector<std::string> none;
    Targets targets(const FormationFeatures&) const override { return Targets{}; }
    const std::vector<std::string>& extra_features() const override { return none; }
    std::string kind() const override { return "const"; }
  } f;
  std::string csv = "ball_x,ball_y";
  for (int u = 1; u <= kNumAgents; ++u) csv += ",p" + std::to_string(u) + "_x,p" + std::to_string(u) + "_y";
  csv += "\n0,0";
  for (int u = 1; u <= kNumAgents; ++u) csv += ",3,4";
  csv += "\n0,0,,";  // agent 1's target missing in row 2
  for (int u = 2; u <= kNumAgents; ++u) csv += u == 2 ? ",6,8" : ",0,0";
  csv += "\n,1";
  for (int u = 1; u <= kNumAgents; ++u) csv += ",0,0";
  csv += "\n";
  auto t = SnapshotTable::parse_csv(csv);
  ASSERT_TRUE(t.ok()) << t.error().message;
  auto e = evaluate(f, *t);
  ASSERT_TRUE(e.ok());
  EXPECT_EQ(e->skipped_rows, 1);  // no ball
  EXPECT_EQ(e->all.samples, 2);
  EXPECT_EQ(e->all.pairs, 21);
  EXPECT_NEAR(e->all.mean_error_m, (11 * 5.0 + 10.0) / 21.0, 1e-12);
  EXPECT_NEAR(e->all.max_error_m, (5.0 + 10.0) / 2.0, 1e-12);
  EXPECT_NEAR(e->all.sse, 11 * 25.0 + 100.0, 1e-9);
  EXPECT_NEAR(e->agents[1].mean_error_m, 7.5, 1e-12);
}

}  // namespace
}  // namespace fs::learn

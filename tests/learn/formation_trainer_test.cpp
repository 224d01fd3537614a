#include "fs/learn/formation_trainer.h"

#include <gtest/gtest.h>

#include "fs/learn/formation_eval.h"
#include "fs/learn/formation_model.h"
#include "test_util.h"

namespace fs::learn {
namespace {

TrainOptions quick(bool update) {
  TrainOptions o;
  o.hidden = 4;
  o.lm.max_epochs = 10;
  o.update = update;
  o.threads = 2;
  return o;
}

TEST(FormationTrainer, DataSetUpdateReplacesLeadersColumnsWithTheirEstimates) {
  const SnapshotTable t = test::synthetic_table(50);
  const Scheme s = *Scheme::builtin("modular");
  auto on = train_formation(s, t, SnapshotTable(t.columns()), quick(true));
  auto off = train_formation(s, t, SnapshotTable(t.columns()), quick(false));
  ASSERT_TRUE(on.ok() && off.ok());
  auto model = FormationModel::create(on->weights);
  ASSERT_TRUE(model.ok());
  const int p4x = t.column("p4_x"), p5x = t.column("p5_x");
  double moved = 0;
  for (int r = 0; r < t.rows(); ++r) {
    const Vector2D ball{t.at(r, 0), t.at(r, 1)};
    // With the update, the follower 5 was trained on leader 4's estimate; without, on the data.
    EXPECT_NEAR(on->working_train.at(r, p4x), model->target(4, {ball}).x, 1e-3);
    EXPECT_EQ(off->working_train.at(r, p4x), t.at(r, p4x));
    moved += std::abs(on->working_train.at(r, p4x) - t.at(r, p4x));
  }
  EXPECT_GT(moved / t.rows(), 1e-3);  // the estimates differ from the data, so the inputs changed
  EXPECT_NE(on->weights.agents[5 - 1].nets[0].params(), off->weights.agents[5 - 1].nets[0].params());
  EXPECT_NE(on->working_train.at(0, p5x), t.at(0, p5x));  // every trained agent is updated
}

TEST(FormationTrainer, ReportsOrderLevelsAndDroppedRowsForMissingValues) {
  SnapshotTable t = test::synthetic_table(40);
  t.at(3, t.column("p4_x")) = std::numeric_limits<double>::quiet_NaN();  // agent 4's target missing
  t.at(5, t.column("ball_y")) = std::numeric_limits<double>::quiet_NaN();  // input missing for everyone
  auto r = train_formation(*Scheme::builtin("modular"), t, SnapshotTable(t.columns()), quick(false));
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r->agents.size(), 11u);
  EXPECT_EQ(r->agents[0].unum, 1);
  EXPECT_EQ(r->agents[1].unum, 4);
  for (const auto& a : r->agents) {
    const int expect_dropped = a.unum == 4 ? 2 : (a.unum == 2 || a.unum == 3 || a.unum == 5 ? 2 : 1);
    EXPECT_EQ(a.dropped_rows, expect_dropped) << "agent " << a.unum;  // followers of 4 read p4 too
    EXPECT_EQ(a.train_rows + a.dropped_rows, 40);
  }
}

TEST(FormationTrainer, MirrorAugmentationDoublesTheRowsAndIsItsOwnInverse) {
  const SnapshotTable t = test::synthetic_table(10);
  const SnapshotTable m = mirror_table(t, helios_pairs());
  const SnapshotTable mm = mirror_table(m, helios_pairs());
  EXPECT_EQ(mm.values(), t.values());
  EXPECT_EQ(m.at(0, t.column("ball_y")), -t.at(0, t.column("ball_y")));
  EXPECT_EQ(m.at(0, t.column("p2_x")), t.at(0, t.column("p3_x")));
  EXPECT_EQ(m.at(0, t.column("p2_y")), -t.at(0, t.column("p3_y")));
  TrainOptions o = quick(true);
  o.mirror = true;
  auto r = train_formation(*Scheme::builtin("ball"), t, SnapshotTable(t.columns()), o);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->agents[0].train_rows, 20);
}

TEST(FormationTrainer, EnsembleAndRestartsAreKeptAndTrainingLowersTheError) {
  const SnapshotTable t = test::synthetic_table(80);
  const Split sp = split_table(t, {});
  EXPECT_EQ(sp.train.rows() + sp.val.rows() + sp.test.rows(), 80);
  EXPECT_EQ(sp.test.rows(), 16);
  TrainOptions o = quick(true);
  o.ensemble = 2;
  o.restarts = 2;
  o.hidden = 6;
  o.lm.max_epochs = 60;
  auto r = train_formation(*Scheme::builtin("modular"), sp.train, sp.val, o);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->weights.agents[6].nets.size(), 2u);
  auto m = FormationModel::create(r->weights);
  auto e = evaluate(*m, sp.test);
  ASSERT_TRUE(e.ok());
  EXPECT_LT(e->all.mean_error_m, 1.5);  // the targets move by tens of metres over the pitch
}

TEST(FormationTrainer, SplitIsSeededAndTheTestPartFixed) {
  const SnapshotTable t = test::synthetic_table(50);
  SplitOptions a, b;
  b.val_seed = 99;
  const Split s1 = split_table(t, a), s2 = split_table(t, b);
  EXPECT_EQ(s1.test.values(), s2.test.values());  // fixed test part
  EXPECT_NE(s1.val.values(), s2.val.values());
  TrainOptions bad;
  bad.pairs[1] = 4;
  EXPECT_FALSE(bad.validate().ok());
}

}  // namespace
}  // namespace fs::learn

namespace fs::learn {
namespace {

TEST(FormationTrainer, TwinsStayInOnePartOfTheSplit) {
  SnapshotTable t = test::synthetic_table(30);
  const SnapshotTable m = mirror_table(t, helios_pairs());
  t = *t.concat(m);  // every row has its mirror twin
  const auto groups = twin_groups(t);
  EXPECT_EQ(groups.size(), 30u);
  const Split sp = split_table(t, {});
  auto has_twin = [](const SnapshotTable& part) {
    for (int r = 0; r < part.rows(); ++r) {
      bool found = false;
      for (int k = 0; k < part.rows() && !found; ++k)
        found = part.at(k, 0) == part.at(r, 0) && part.at(k, 1) == -part.at(r, 1);
      if (!found) return false;
    }
    return true;
  };
  EXPECT_TRUE(has_twin(sp.test));
  EXPECT_TRUE(has_twin(sp.val));
  EXPECT_TRUE(has_twin(sp.train));
  EXPECT_EQ(sp.train.rows() + sp.val.rows() + sp.test.rows(), 60);
}

}  // namespace
}  // namespace fs::learn

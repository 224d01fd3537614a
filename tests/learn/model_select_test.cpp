// Model selection (fs_train's default recipe) and the kNN baseline.
#include "fs/learn/model_select.h"

#include <gtest/gtest.h>

#include <random>

#include "fs/learn/delaunay_formation.h"
#include "fs/learn/formation_eval.h"
#include "fs/learn/formation_model.h"
#include "fs/learn/knn_formation.h"
#include "test_util.h"

namespace fs::learn {
namespace {

// The synthetic formation with a placement error of sigma metres on every player (an expert's drag error).
SnapshotTable noisy(int n, double sigma, unsigned seed) {
  SnapshotTable t = test::synthetic_table(n, seed);
  std::mt19937 rng(seed + 1000);
  std::normal_distribution<double> e(0.0, sigma);
  for (int r = 0; r < t.rows(); ++r)
    for (int c = 2; c < t.cols(); ++c) t.at(r, c) += e(rng);
  return t;
}

double test_error(const FormationWeights& w, const SnapshotTable& t) {
  auto m = FormationModel::create(w);
  EXPECT_TRUE(m.ok());
  return evaluate(*m, t)->all.mean_error_m;
}

TEST(ModelSelect, PicksARecipeThatBeatsThePlainOneOnSmallNoisyData) {
  const SnapshotTable data = noisy(40, 1.0, 3), fresh = test::synthetic_table(300, 11);
  const Split sp = split_table(data, {});
  const Scheme scheme = *Scheme::builtin("ball");
  TrainOptions base;
  base.threads = 2;
  std::vector<Recipe> grid = default_candidates(base);
  for (Recipe& r : grid) r.options.lm.max_epochs = std::min(r.options.lm.max_epochs, 100);  // a quicker test
  SelectOptions so;
  so.ensemble = 2;
  auto sel = select_model(scheme, sp.train, sp.val, base, so, grid);
  ASSERT_TRUE(sel.ok()) << sel.error().message;
  ASSERT_EQ(sel->scores.size(), grid.size());
  EXPECT_NE(sel->method.find("cross-validation"), std::string::npos);  // a 4-row validation part is too small
  EXPECT_EQ(sel->final_options.ensemble, 2);
  auto chosen = train_recipe(scheme, sp.train, sp.val, sel->final_options);
  auto plain = train_recipe(scheme, sp.train, sp.val, paper_recipe(base));
  ASSERT_TRUE(chosen.ok() && plain.ok());
  // Judged on fresh noiseless positions over the whole pitch, not on the rows the selection saw.
  const double e_chosen = test_error(chosen->weights, fresh), e_plain = test_error(plain->weights, fresh);
  EXPECT_LT(e_chosen, 0.8 * e_plain) << sel->summary();
  EXPECT_NE(sel->candidates[static_cast<size_t>(sel->chosen)].name, "h36 (paper)");
}

TEST(ModelSelect, ScoresOnTheValidationPartWhenItIsLargeAndTheBetterCandidateWins) {
  const SnapshotTable data = noisy(120, 0.5, 5);
  const Split sp = split_table(data, {0.5, 0.4});
  TrainOptions base;
  std::vector<Recipe> two;
  TrainOptions tiny = paper_recipe(base);
  tiny.hidden = 1;  // one tanh unit cannot follow the sine in the targets
  two.push_back({"h1", tiny});
  TrainOptions ok = paper_recipe(base);
  ok.hidden = 8;
  two.push_back({"h8", ok});
  SelectOptions so;
  so.min_val_rows = 40;
  auto sel = select_model(*Scheme::builtin("ball"), sp.train, sp.val, base, so, two);
  ASSERT_TRUE(sel.ok()) << sel.error().message;
  EXPECT_EQ(sel->method, "validation part (48 rows)");
  EXPECT_EQ(sel->chosen, 1);
  EXPECT_LT(sel->scores[1], sel->scores[0]);
  EXPECT_EQ(sel->final_options.hidden, 8);
  EXPECT_EQ(sel->final_options.ensemble, 5);  // 60 training rows: small
  so.ensemble_max_rows = 60;
  EXPECT_EQ(select_model(*Scheme::builtin("ball"), sp.train, sp.val, base, so, two)->final_options.ensemble, 1);
}

TEST(ModelSelect, PaperRecipeIsTheTrainOptionsDefaults) {
  TrainOptions changed;
  changed.hidden = 5;
  changed.mirror = true;
  changed.ensemble = 3;
  changed.lm.bayesian = true;
  changed.lm.max_fail = 0;
  changed.threads = 1;
  const TrainOptions p = paper_recipe(changed), d;
  EXPECT_EQ(p.hidden, 36);
  EXPECT_EQ(p.hidden, d.hidden);
  EXPECT_EQ(p.mirror, d.mirror);
  EXPECT_EQ(p.ensemble, d.ensemble);
  EXPECT_EQ(p.lm.bayesian, d.lm.bayesian);
  EXPECT_EQ(p.lm.max_fail, 6);
  EXPECT_EQ(p.lm.max_epochs, 1000);
  EXPECT_EQ(p.threads, 1);  // not a model option: kept
  EXPECT_FALSE(learns_from_validation(p));
  EXPECT_TRUE(learns_from_validation(changed));
}

TEST(KnnFormation, AveragesTheKNearestSamples) {
  SnapshotTable t = test::synthetic_table(3);
  auto k1 = KnnFormation::create(t, 1), k2 = KnnFormation::create(t, 2);
  ASSERT_TRUE(k1.ok() && k2.ok());
  const Vector2D b0{t.at(0, 0), t.at(0, 1)};
  const Targets at0 = k1->targets({b0});
  EXPECT_EQ(at0[3].x, t.at(0, t.column("p4_x")));
  // The two nearest ball points to sample 0's are sample 0 and the nearer of the others.
  const auto d = [&](int r) { return std::hypot(t.at(r, 0) - b0.x, t.at(r, 1) - b0.y); };
  const int other = d(1) < d(2) ? 1 : 2;
  EXPECT_NEAR(k2->targets({b0})[6].y, 0.5 * (t.at(0, t.column("p7_y")) + t.at(other, t.column("p7_y"))), 1e-12);
  EXPECT_FALSE(KnnFormation::create(t, 4).ok());
  EXPECT_FALSE(KnnFormation::create(t, 0).ok());
  t.at(2, t.column("p9_x")) = std::numeric_limits<double>::quiet_NaN();  // incomplete rows are not used
  EXPECT_FALSE(KnnFormation::create(t, 3).ok());
}

TEST(EvaluateMatched, PairsTheFieldPlayersWhateverTheirNumbers) {
  const SnapshotTable t = test::synthetic_table(30);
  SnapshotTable renumbered = t;  // the same shape with agents 2 and 9 numbered the other way round
  for (char c : {'x', 'y'})
    for (int r = 0; r < t.rows(); ++r) {
      renumbered.at(r, t.column(agent_column(2, c))) = t.at(r, t.column(agent_column(9, c)));
      renumbered.at(r, t.column(agent_column(9, c))) = t.at(r, t.column(agent_column(2, c)));
    }
  auto dl = DelaunayFormation::create(renumbered);
  ASSERT_TRUE(dl.ok());
  auto plain = evaluate(*dl, t), matched = evaluate_matched(*dl, t);
  ASSERT_TRUE(plain.ok() && matched.ok());
  EXPECT_GT(plain->all.mean_error_m, 5.0);       // 2 and 9 stand tens of metres apart
  EXPECT_LT(matched->all.mean_error_m, 1e-9);    // Delaunay reproduces its samples
  EXPECT_EQ(matched->all.samples, 30);
  SnapshotTable moved = t;
  moved.at(0, t.column("p1_x")) += 3.0;  // the goalie is never swapped with a field player
  EXPECT_NEAR(evaluate_matched(*dl, moved)->all.mean_error_m, 3.0 / (30 * 11), 1e-9);
}

}  // namespace
}  // namespace fs::learn

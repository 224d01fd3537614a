// The shipped formations (formations/: data, weights, reports): the data pipeline (rule draft, then the expert's
// fs_edit scripts formations/edits/<context>.txt) reproduces the committed data byte for byte,
// tools/train_all.sh reproduces the committed weight files byte for byte, every context's weights load, and the
// learned positions keep the expert rules they were trained on.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "fs/learn/formation_model.h"
#include "fs/learn/simd_infer.h"
#include "fs/learn/simd_kernels.h"
#include "test_util.h"

namespace fs::learn {
namespace {

namespace fsys = std::filesystem;

// The source tree: FS_TEST_DATA is <source>/tests/data.
fsys::path source_dir() {
  const char* d = std::getenv("FS_TEST_DATA");
  return fsys::path(d ? d : "tests/data").parent_path().parent_path();
}
std::string bin(const std::string& name) {
  const char* d = std::getenv("FS_BIN_DIR");
  return std::string(d ? d : "build/bin") + "/" + name;
}
std::string fs_train_bin() { return bin("fs_train"); }
int sh(const std::string& cmd) {
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}
std::string slurp(const fsys::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
nlohmann::json contexts_json() {
  std::ifstream in(source_dir() / "formations/contexts.json");
  return nlohmann::json::parse(in);
}
FormationModel load_shipped(const std::string& context) {
  auto m = FormationModel::load((source_dir() / "formations/weights" / (context + ".fsw")).string());
  EXPECT_TRUE(m.ok()) << (m.ok() ? "" : m.error().message);
  return std::move(*m);
}

TEST(ShippedFormations, EveryContextHasDataWeightsAndReport) {
  const auto cj = contexts_json();
  ASSERT_EQ(cj["contexts"].size(), 14u);
  std::vector<std::string> paths;
  for (const auto& c : cj["contexts"]) paths.push_back((source_dir() / "formations" / c["weights"].get<std::string>()).string());
  // as fs_player's LearnedFormation loads them: one set, one model per context, ball-only features
  auto set = FormationSet::load(paths);
  ASSERT_TRUE(set.ok()) << set.error().message;
  EXPECT_EQ(set->contexts().size(), 14u);
  for (const auto& name : set->contexts()) EXPECT_TRUE(set->find(name)->extra_features().empty()) << name;
  for (const auto& c : cj["contexts"]) {
    const std::string name = c["name"];
    SCOPED_TRACE(name);
    auto m = FormationModel::load((source_dir() / "formations" / c["weights"].get<std::string>()).string());
    ASSERT_TRUE(m.ok()) << m.error().message;
    EXPECT_EQ(m->context(), name);
    auto data = SnapshotTable::load_csv((source_dir() / "formations/data" / (name + ".csv")).string());
    ASSERT_TRUE(data.ok()) << data.error().message;
    EXPECT_GE(data->rows(), 100);
    EXPECT_TRUE(data->has_standard_columns());
    const auto rep = nlohmann::json::parse(slurp(source_dir() / "formations/reports" / (name + ".json")));
    // the nets reproduce the expert within a few placement errors
    EXPECT_LT(rep["test"]["mean_error_m"].get<double>(), 2.0);
  }
}

// Every shipped context's compiled inference on each kernel the CPU has (AVX2, portable) against its
// double-precision nets over the pitch: the AVX2 kernel within 1e-4 m (worst: corner_theirs 8.7e-5 m), the
// portable one (Eigen's tanh) within 1.5e-4 m (corner_ours 1.14e-4 m).
TEST(ShippedFormations, WeightsGiveTheDoubleNetsTargetsOnEveryKernel) {
  const auto cj = contexts_json();
  int checked = 0;
  for (const auto& c : cj["contexts"]) {
    auto m = FormationModel::load((source_dir() / "formations" / c["weights"].get<std::string>()).string());
    ASSERT_TRUE(m.ok()) << m.error().message;
    if (!m->extra_features().empty()) continue;
    for (const int path : {1, 2}) {  // AVX2, portable
      simd::force_portable(path == 2);
      if (path == 1 && !simd::use_avx2()) continue;
      double worst = 0.0;
      for (double bx = -52; bx <= 52; bx += 8.0)
        for (double by = -34; by <= 34; by += 5.0) {
          const Targets want = test::reference_targets(m->weights(), {bx, by}), got = m->targets({Vector2D{bx, by}});
          for (int i = 0; i < kNumAgents; ++i) worst = std::max(worst, (got[i] - want[i]).length());
        }
      EXPECT_LT(worst, path == 2 ? 1.5e-4 : 1e-4) << m->context() << ", kernel " << path;
      ++checked;
    }
  }
  simd::force_portable(false);
  EXPECT_GE(checked, 14);
}

TEST(ShippedFormations, DataPipelineReproducesTheCommittedData) {
  if (sh("python3 --version >/dev/null 2>&1") != 0) GTEST_SKIP() << "python3 not available";
  if (!fsys::exists(bin("fs_edit"))) GTEST_SKIP() << "fs_edit not built";
  const fsys::path out = test::tmp_path("data"), draft = test::tmp_path("draft");
  ASSERT_EQ(sh("FS_EDIT=" + bin("fs_edit") + " " + (source_dir() / "tools/make_data.sh").string() + " -o " + out.string() +
               " --draft " + draft.string() + " >/dev/null"),
            0);
  int compared = 0, edited = 0;
  for (const auto& e : fsys::directory_iterator(source_dir() / "formations/data")) {
    if (e.path().extension() != ".csv") continue;
    SCOPED_TRACE(e.path().filename().string());
    EXPECT_EQ(slurp(out / e.path().filename()), slurp(e.path()));
    ++compared;
    const fsys::path script = source_dir() / "formations/edits" / e.path().filename().replace_extension(".txt");
    if (fsys::exists(script)) {
      ++edited;
      // the edits changed the draft: the committed data is not the generator's output
      EXPECT_NE(slurp(draft / e.path().filename()), slurp(e.path()));
    }
  }
  EXPECT_EQ(compared, 16);
  EXPECT_EQ(edited, 14);  // every shipped context of contexts.json went through fs_edit
  fsys::remove_all(out);
  fsys::remove_all(draft);
}

// The largest distance between two models' targets over a grid of ball positions covering the field.
double worst_target_distance(const FormationModel& a, const FormationModel& b) {
  double worst = 0.0;
  for (double bx = -50; bx <= 50; bx += 5)
    for (double by = -32; by <= 32; by += 4) {
      const auto ta = a.targets({Vector2D{bx, by}});
      const auto tb = b.targets({Vector2D{bx, by}});
      for (int i = 0; i < kNumAgents; ++i) worst = std::max(worst, (ta[i] - tb[i]).length());
    }
  return worst;
}

// With the AVX2 kernels (the project's VMs) the retrained files are the shipped bytes: two small contexts (the
// double training path) and normal (the float path, >= 256 rows). The portable kernels round differently: the
// double path's weights then agree to ~1e-10 (compared by their targets), the float path takes another
// trajectory (not compared).
TEST(ShippedFormations, TrainAllReproducesTheShippedWeights) {
  const bool avx2 = simd::use_avx2();
  std::vector<std::string> contexts{"corner_ours", "goal_kick_theirs"};
  if (avx2) contexts.push_back("normal");
  else std::printf("portable kernels: targets compared instead of bytes, normal.fsw not compared\n");
  std::string only;
  for (const std::string& c : contexts) only += " -c " + c;
  const fsys::path out = test::tmp_path("train_all");
  ASSERT_EQ(sh("FS_TRAIN=" + fs_train_bin() + " " + (source_dir() / "tools/train_all.sh").string() + " -o " +
               out.string() + only + " >/dev/null"),
            0);
  for (const std::string& ctx : contexts) {
    SCOPED_TRACE(ctx);
    const fsys::path fresh = out / "weights" / (ctx + ".fsw");
    ASSERT_TRUE(fsys::exists(fresh));
    if (avx2) {
      EXPECT_TRUE(slurp(fresh) == slurp(source_dir() / "formations/weights" / (ctx + ".fsw")))
          << "shipped weights are stale: run tools/train_all.sh";
    } else {
      auto model = FormationModel::load(fresh.string());
      ASSERT_TRUE(model.ok()) << model.error().message;
      EXPECT_LT(worst_target_distance(*model, load_shipped(ctx)), 1e-4) << "shipped weights are stale";
    }
    EXPECT_TRUE(fsys::exists(out / "reports" / (ctx + ".json")));
  }
  fsys::remove_all(out);
}

TEST(ShippedFormations, LearnedPositionsKeepTheExpertRules) {
  const FormationModel normal = load_shipped("normal");
  const FormationModel defense = load_shipped("defense");
  const FormationModel attack = load_shipped("attack");
  const FormationModel kick_in_theirs = load_shipped("kick_in_theirs");
  const FormationModel run_away = load_shipped("run_away");
  for (double bx = -40; bx <= 40; bx += 10)
    for (double by = -30; by <= 30; by += 10) {
      SCOPED_TRACE(::testing::Message() << "ball " << bx << "," << by);
      const Vector2D ball{bx, by};
      const auto n = normal.targets({ball});
      // goalie near our goal, on the ball's side
      EXPECT_LT(n[0].x, -45.0);
      EXPECT_LE(std::abs(n[0].y), 7.5);
      if (std::abs(by) > 5) {
        EXPECT_GT(n[0].y * by, 0.0);
      }
      // back line (2-5) goal-side of the ball; holding midfielder 6 between back line and ball
      for (int u = 2; u <= 5; ++u) EXPECT_LT(n[u - 1].x, bx - 1.0) << "agent " << u;
      // defense is deeper and narrower than attack
      const auto d = defense.targets({ball});
      const auto a = attack.targets({ball});
      double dx = 0, ax = 0;
      for (int i = 1; i < kNumAgents; ++i) dx += d[i].x, ax += a[i].x;
      EXPECT_LT(dx, ax);
      EXPECT_LT(std::abs(d[7].y - d[8].y), std::abs(a[7].y - a[8].y));  // wide mids 8, 9
      if (bx < 10) {
        // run away: every defender between ball and own goal
        const auto r = run_away.targets({ball});
        for (int u = 2; u <= 5; ++u) EXPECT_LT(r[u - 1].x, bx) << "agent " << u;
      }
    }
  // opponents' kick-in: nobody within ~9 m of the ball (9.15 m rule; learned, so with a tolerance)
  for (double bx = -45; bx <= 45; bx += 5)
    for (double by : {-34.0, 34.0}) {
      const auto k = kick_in_theirs.targets({Vector2D{bx, by}});
      for (int i = 1; i < kNumAgents; ++i) EXPECT_GT((k[i] - Vector2D{bx, by}).length(), 7.5) << bx << "," << by;
    }
}

// formations/observed-helios: the nets learned from helios-base's logged positions (formations/README.md), one
// context the player loads with --formations; rotated into our frame, so its goalie guards x = -52.5.
TEST(ShippedFormations, ObservedHeliosIsOneBallOnlyContextInOurFrame) {
  const fsys::path dir = source_dir() / "formations/observed-helios";
  const auto cj = nlohmann::json::parse(slurp(dir / "contexts.json"));
  ASSERT_EQ(cj["contexts"].size(), 1u);
  auto set = FormationSet::load({(dir / cj["contexts"][0]["weights"].get<std::string>()).string()});
  ASSERT_TRUE(set.ok()) << set.error().message;
  const auto* m = set->find(cj["contexts"][0]["name"].get<std::string>());
  ASSERT_NE(m, nullptr);
  EXPECT_TRUE(m->extra_features().empty());
  EXPECT_EQ(nlohmann::json::parse(m->weights().meta_json)["recipe"], "auto");
  for (double bx : {-30.0, 0.0, 30.0}) {
    const Targets t = m->targets({{bx, 0.0}});
    for (int u = 2; u <= kNumAgents; ++u) EXPECT_LT(t[0].x, t[u - 1].x) << "ball x " << bx << ", agent " << u;
    EXPECT_LT(t[0].x, -30.0);
    EXPECT_GT(t[10].x, t[1].x + 10.0);  // the centre forward well ahead of a centre back
  }
  EXPECT_GT(m->targets({{30.0, 0.0}})[10].x, m->targets({{-30.0, 0.0}})[10].x + 10.0);  // the shape follows the ball
}

}  // namespace
}  // namespace fs::learn

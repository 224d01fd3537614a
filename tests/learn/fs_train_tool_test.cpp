// Runs the fs_train binary: import, train (report JSON with nets and Delaunay side by side), eval, errors.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "fs/learn/compare_app.h"
#include "fs/learn/formation_trainer.h"
#include "test_util.h"

namespace fs::learn {
namespace {

// FS_BIN_DIR, else the directory of this test binary (fs_train is built next to it in build/bin).
std::string bin() {
  if (const char* d = std::getenv("FS_BIN_DIR")) return std::string(d) + "/fs_train";
  char buf[4096];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  std::string self = n > 0 ? std::string(buf, static_cast<size_t>(n)) : std::string("build/bin/x");
  return self.substr(0, self.rfind('/')) + "/fs_train";
}
int run(const std::string& args, const std::string& env = "") {
  const std::string log = test::tmp_path("fs_train.log");
  const int rc = std::system((env + " " + bin() + " " + args + " >" + log + " 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

TEST(FsTrainTool, ImportTrainEvalAndReport) {
  const std::string csv = test::tmp_path("tiny.csv"), w = test::tmp_path("tiny.fsw"), rep = test::tmp_path("rep.json"),
                    ev = test::tmp_path("ev.json");
  ASSERT_EQ(run("import " + test::test_data("tiny-v2.conf") + " " + csv), 0);
  ASSERT_TRUE(std::ifstream(csv + ".roles.json").good());
  const SnapshotTable syn = test::synthetic_table(60);
  ASSERT_TRUE(syn.save_csv(csv).ok());
  ASSERT_EQ(run("train --data " + csv + " --scheme modular --out " + w + " --report " + rep +
                " --hidden 4 --epochs 5 -q --context normal"), 0);
  std::ifstream in(rep);
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["test"]["samples"], 12);
  EXPECT_TRUE(j["delaunay"]["test"].contains("mean_error_m"));
  EXPECT_EQ(j["order"], (std::vector<int>{1, 4, 5, 3, 2, 7, 6, 8, 10, 9, 11}));
  EXPECT_EQ(j["agents"].size(), 11u);
  ASSERT_EQ(run("eval --weights " + w + " --data " + csv + " --report " + ev), 0);
  std::ifstream ein(ev);
  const auto e = nlohmann::json::parse(ein);
  EXPECT_EQ(e["test"]["samples"], 60);
  EXPECT_EQ(e["context"], "normal");
  for (const auto& p : {csv, csv + ".roles.json", w, rep, ev}) std::remove(p.c_str());
}

TEST(FsTrainTool, BadInputFailsAndWritesNothing) {
  const std::string csv = test::tmp_path("bad.csv"), w = test::tmp_path("bad.fsw");
  std::ofstream(csv) << "ball_x,ball_y\n1,nan\n";
  EXPECT_NE(run("train --data " + csv + " --out " + w), 0);
  EXPECT_FALSE(std::ifstream(w).good());
  EXPECT_NE(run("import " + test::test_data("bad-index-v2.conf") + " " + csv + ".out"), 0);
  EXPECT_FALSE(std::ifstream(csv + ".out").good());
  EXPECT_NE(run("eval --weights /nonexistent.fsw --data " + csv), 0);
  EXPECT_EQ(run("--help"), 0);
  std::remove(csv.c_str());
}

TEST(FsTrainTool, ImportRcgWritesSnapshotsAndRejectsBadOptions) {
  const char* d = std::getenv("FS_TEST_DATA");
  const std::string rcg = std::string(d ? d : "tests/data") + "/sim/rcssserver19_excerpt.rcg";
  const std::string csv = test::tmp_path("rcg.csv");
  ASSERT_EQ(run("import-rcg " + rcg + " --side TestTeam --playmode kick_off_l,play_on " + csv), 0);
  auto t = SnapshotTable::load_csv(csv);
  ASSERT_TRUE(t.ok()) << t.error().message;
  EXPECT_TRUE(t->has_standard_columns());
  EXPECT_GT(t->rows(), 0);
  std::remove(csv.c_str());
  EXPECT_NE(run("import-rcg " + rcg + " --playmode no_such_mode " + csv), 0);
  EXPECT_NE(run("import-rcg " + rcg + " --side Nobody " + csv), 0);
  EXPECT_NE(run("import-rcg " + rcg + " --every 0 " + csv), 0);
  EXPECT_FALSE(std::ifstream(csv).good());
}

}  // namespace
}  // namespace fs::learn

namespace fs::learn {
namespace {

nlohmann::json meta_of(const std::string& weights) {
  auto w = FormationWeights::load(weights);
  EXPECT_TRUE(w.ok());
  return nlohmann::json::parse(w->meta_json);
}

TEST(FsTrainTool, DefaultChoosesTheRecipeAndStoresTheChoice) {
  const std::string csv = test::tmp_path("auto.csv"), w = test::tmp_path("auto.fsw"), rep = test::tmp_path("auto.json");
  ASSERT_TRUE(test::synthetic_table(30).save_csv(csv).ok());
  ASSERT_EQ(run("train --data " + csv + " --out " + w + " --report " + rep + " -q"), 0);
  const auto m = meta_of(w);
  EXPECT_EQ(m["recipe"], "auto");
  ASSERT_TRUE(m.contains("selection"));
  EXPECT_EQ(m["selection"]["candidates"].size(), 6u);
  const std::string name = m["selection"]["recipe"];  // "h<hidden> ..."
  EXPECT_EQ(m["hidden"], std::stoi(name.substr(1)));
  std::ifstream in(rep);
  EXPECT_EQ(nlohmann::json::parse(in)["selection"]["recipe"], m["selection"]["recipe"]);
  // A model option given by hand means the paper's recipe with that change; auto with one is refused.
  ASSERT_EQ(run("train --data " + csv + " --out " + w + " --hidden 4 --epochs 5 -q"), 0);
  EXPECT_EQ(meta_of(w)["recipe"], "paper");
  EXPECT_EQ(meta_of(w)["hidden"], 4);
  EXPECT_FALSE(meta_of(w).contains("selection"));
  EXPECT_NE(run("train --data " + csv + " --out " + w + ".x --recipe auto --hidden 4"), 0);
  EXPECT_FALSE(std::ifstream(w + ".x").good());
  for (const auto& p : {csv, w, rep}) std::remove(p.c_str());
}

TEST(FsTrainTool, PaperRecipeReproducesTheTrainOptionsDefaults) {
  const std::string csv = test::tmp_path("paper.csv"), w = test::tmp_path("paper.fsw");
  const SnapshotTable t = test::synthetic_table(50);
  ASSERT_TRUE(t.save_csv(csv).ok());
  ASSERT_EQ(run("train --data " + csv + " --out " + w + " --recipe paper -q"), 0);
  auto tool = FormationWeights::load(w);
  ASSERT_TRUE(tool.ok());
  const Split sp = split_table(t, {});
  TrainOptions o;  // the options fs_train used before it chose its recipe
  auto lib = train_formation(*Scheme::builtin("ball"), sp.train, sp.val, o);
  ASSERT_TRUE(lib.ok());
  for (int u = 0; u < kNumAgents; ++u) {
    ASSERT_EQ(tool->agents[u].nets.size(), 1u);
    EXPECT_EQ(tool->agents[u].nets[0].hidden(), 36);
    EXPECT_EQ(tool->agents[u].nets[0].params(), lib->weights.agents[u].nets[0].params()) << "agent " << u + 1;
  }
  EXPECT_EQ(meta_of(w)["recipe"], "paper");
  std::remove(csv.c_str());
  std::remove(w.c_str());
}

TEST(FsTrainTool, CompareSkipsWithoutSharedDataAndPrintsTheTable) {
  const std::string rep = test::tmp_path("cmp.json"), csv = test::tmp_path("cmp.csv");
  // No input and no shared data: exit 77 (skipped), nothing written.
  EXPECT_EQ(run("compare --report " + rep, "FS_SHARED_DIR=/nonexistent/shared"), kCompareSkipped);
  EXPECT_FALSE(std::ifstream(rep).good());
  EXPECT_EQ(run("compare /nonexistent/helios --report " + rep), kCompareSkipped);
  ASSERT_TRUE(test::synthetic_table(20).save_csv(csv).ok());
  ASSERT_EQ(run("compare " + csv + " --seeds 1 -q --report " + rep), 0);
  std::ifstream in(rep);
  const auto j = nlohmann::json::parse(in);
  ASSERT_EQ(j.size(), 1u);
  for (const auto& r : j) {
    for (const char* k : {"auto_m", "paper_m", "delaunay_m", "knn_m"}) EXPECT_GT(r[k].get<double>(), 0.0) << k;
    EXPECT_EQ(r["test_rows"], 4);
  }
  EXPECT_EQ(j[0]["seed"], 1);
  std::ifstream log(test::tmp_path("fs_train.log"));
  const std::string out((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  EXPECT_NE(out.find("| fs_learn_test_"), std::string::npos) << out;
  for (const auto& p : {rep, csv}) std::remove(p.c_str());
}

}  // namespace
}  // namespace fs::learn

// The learned formation end to end: SBSP snapshots (fs_player --dump-sbsp) -> fs_learn training -> weight file
// -> LearnedFormation in the agent, per context with the static fallback.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "fs/agent/learned_formation.h"
#include "fs/agent/sbsp_dump.h"
#include "fs/learn/formation_trainer.h"
#include "fs/learn/scheme.h"
#include "fs/learn/snapshot_table.h"

namespace fs::agent {
namespace {

namespace fsys = std::filesystem;

fsys::path temp_dir(const std::string& name) {
  const fsys::path p = fsys::temp_directory_path() / ("fs_agent_test_" + name + "_" + std::to_string(::getpid()));
  fsys::remove_all(p);
  fsys::create_directories(p / "weights");
  return p;
}

TEST(LearnedFormation, ReproducesTheSbspTeamItWasTrainedOn) {
  std::ostringstream csv;
  dump_sbsp(csv, 200, 5);
  auto table = learn::SnapshotTable::parse_csv(csv.str());
  ASSERT_TRUE(table.ok()) << table.error().to_string();
  auto scheme = learn::Scheme::builtin("ball");
  ASSERT_TRUE(scheme.ok());
  learn::TrainOptions opt;
  opt.hidden = 8;
  opt.lm.max_epochs = 60;
  opt.context = "play_on";
  opt.threads = 1;
  const learn::Split split = learn::split_table(*table, learn::SplitOptions{});
  auto trained = learn::train_formation(*scheme, split.train, split.val, opt);
  ASSERT_TRUE(trained.ok()) << trained.error().to_string();
  const fsys::path dir = temp_dir("learned");
  ASSERT_TRUE(trained->weights.save((dir / "weights" / "play_on.fsw").string()).ok());

  std::vector<std::string> loaded;
  auto f = LearnedFormation::load(dir.string(), &loaded);
  ASSERT_TRUE(f.ok()) << f.error().to_string();
  EXPECT_EQ(loaded, std::vector<std::string>{"play_on"});
  const SbspFormation sbsp;
  double worst = 0.0;
  for (Vector2D ball : {Vector2D{-30.0, 10.0}, Vector2D{0.0, 0.0}, Vector2D{25.0, -20.0}}) {
    const Targets learned = (*f)->targets_for(ball, "play_on");
    const Targets truth = sbsp.targets_for(ball, "play_on");
    for (int i = 0; i < 11; ++i) worst = std::max(worst, learned[i].dist(truth[i]));
  }
  EXPECT_LT(worst, 3.0);
  // A context without a model falls back to the static formation.
  EXPECT_EQ((*f)->targets_for({10.0, 10.0}, "our_set_play")[9], static_positions()[9]);
  fsys::remove_all(dir);
}

TEST(LearnedFormation, ErrorsNameTheProblem) {
  auto missing = LearnedFormation::load("/nonexistent/formations");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("/nonexistent/formations"), std::string::npos);
  const fsys::path dir = temp_dir("corrupt");
  auto none = LearnedFormation::load(dir.string());
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().message.find("no weight files"), std::string::npos);
  std::ofstream(dir / "weights" / "bad.fsw") << "not a weight file\n";
  auto corrupt = LearnedFormation::load(dir.string());
  ASSERT_FALSE(corrupt.ok());
  EXPECT_NE(corrupt.error().to_string().find("bad.fsw"), std::string::npos) << corrupt.error().to_string();
  fsys::remove_all(dir);
}

}  // namespace
}  // namespace fs::agent

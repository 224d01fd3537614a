#include "fs/learn/formation_weights.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdio>
#include <fstream>

#include "fs/learn/atomic_file.h"
#include "fs/learn/formation_model.h"
#include "fs/learn/formation_trainer.h"
#include "test_util.h"

namespace fs::learn {
namespace {

FormationWeights small_weights() {
  const SnapshotTable t = test::synthetic_table(40);
  TrainOptions o;
  o.hidden = 4;
  o.lm.max_epochs = 5;
  o.threads = 1;
  o.context = "normal";
  auto r = train_formation(*Scheme::builtin("modular"), t, SnapshotTable(t.columns()), o);
  EXPECT_TRUE(r.ok()) << r.error().message;
  return r->weights;
}

TEST(FormationWeights, RoundTripKeepsEveryWeightAndPrediction) {
  const FormationWeights w = small_weights();
  const std::string p = test::tmp_path("rt.fsw");
  ASSERT_TRUE(w.save(p).ok());
  auto back = FormationWeights::load(p);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->context, "normal");
  EXPECT_EQ(back->scheme.order(), w.scheme.order());
  for (int u = 0; u < kNumAgents; ++u) {
    ASSERT_EQ(back->agents[u].nets.size(), w.agents[u].nets.size());
    EXPECT_EQ(back->agents[u].nets[0].params(), w.agents[u].nets[0].params());
    EXPECT_EQ(back->agents[u].nets[0].input_scaling().gain, w.agents[u].nets[0].input_scaling().gain);
  }
  auto m1 = FormationModel::create(w);
  auto m2 = FormationModel::load(p);
  ASSERT_TRUE(m2.ok());
  const Targets a = m1->targets({{10.0, -5.0}}), b = m2->targets({{10.0, -5.0}});
  for (int u = 0; u < kNumAgents; ++u) EXPECT_EQ(a[u], b[u]);
  std::remove(p.c_str());
}

std::string with_crc(const std::string& magic, const std::string& body) {
  char crc[16];
  std::snprintf(crc, sizeof crc, "%08x",
                static_cast<unsigned>(crc32(0L, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size()))));
  return magic + "\n" + body + "\nCRC32 " + crc + "\n";
}

TEST(FormationWeights, CorruptFilesGiveClearErrors) {
  const std::string good = small_weights().serialize();
  auto expect_err = [](const std::string& text, const std::string& needle) {
    auto r = FormationWeights::parse(text, "w.fsw");
    ASSERT_FALSE(r.ok()) << "accepted corrupt file";
    EXPECT_NE(r.error().message.find(needle), std::string::npos) << r.error().message;
  };
  expect_err(good.substr(0, good.size() / 2), "truncated");
  expect_err(good.substr(0, good.size() - 5), "checksum");
  std::string flipped = good;
  flipped[good.size() / 2] ^= 0x01;
  expect_err(flipped, "checksum mismatch");
  std::string v2 = good;
  v2.replace(v2.find(" 1\n"), 3, " 2\n");
  expect_err(v2, "version 2");
  expect_err("", "empty");
  expect_err("hello\n", "not a formation weight file");
  // Wrong shape with a valid checksum: a net with 3 inputs for a ball-only agent.
  const size_t b0 = good.find('\n') + 1, b1 = good.find('\n', b0);
  std::string body = good.substr(b0, b1 - b0);
  const size_t at = body.find("\"inputs\":2");
  ASSERT_NE(at, std::string::npos);
  body.replace(at, 10, "\"inputs\":3");
  expect_err(with_crc("FSFORMATION-WEIGHTS 1", body), "values, expected");
  auto missing = FormationModel::load("/nonexistent/w.fsw");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("/nonexistent/w.fsw"), std::string::npos);
}

TEST(FormationWeights, FailedSaveLeavesNothing) {
  FormationWeights w = small_weights();
  w.agents[3].nets.clear();  // invalid: refused before writing
  const std::string p = test::tmp_path("bad.fsw");
  EXPECT_FALSE(w.save(p).ok());
  EXPECT_FALSE(std::ifstream(p).good());
}

}  // namespace
}  // namespace fs::learn

// Document (fs_edit's file side): opening CSV, new and HELIOS files, where saves go, mirror pairs from the
// side file, the autosave side file being reported and recovered, the overwrite refusal.
#include <gtest/gtest.h>

#include <fstream>

#include "fs/edit/document.h"
#include "fs/learn/atomic_file.h"
#include "test_files.h"

namespace fs::edit {
namespace {

TEST(Document, AutosavePathIsASideFileNextToTheCsv) {
  EXPECT_EQ(Document::autosave_path_for("/d/normal.csv"), "/d/normal.autosave.csv");
  EXPECT_EQ(Document::autosave_path_for("normal.csv"), "normal.autosave.csv");
  EXPECT_EQ(Document::autosave_path_for("/d/data"), "/d/data.autosave.csv");
}

TEST(Document, OpensACsvAndANewFile) {
  const auto dir = test::scratch("doc_open");
  const std::string csv = (dir / "a.csv").string();
  ASSERT_TRUE(test::rows(3).save_csv(csv).ok());
  auto d = Document::open(csv);
  ASSERT_TRUE(d.ok()) << d.error().message;
  EXPECT_EQ(d->table().rows(), 3);
  EXPECT_EQ(d->saved_table().rows(), 3);
  EXPECT_EQ(d->save_path(), csv);
  EXPECT_FALSE(d->changed_on_disk());
  EXPECT_EQ(d->pairs()[1], 3);  // default pairs 2-3, ...
  auto n = Document::open((dir / "new.csv").string());
  ASSERT_TRUE(n.ok());
  EXPECT_EQ(n->table().rows(), 0);
  ASSERT_TRUE(n->save(test::rows(2), false).ok());
  EXPECT_EQ(learn::SnapshotTable::load_csv((dir / "new.csv").string())->rows(), 2);
  // every row deleted and saved: the header alone reopens as an empty table
  ASSERT_TRUE(n->save(test::rows(0), false).ok());
  auto none = Document::open((dir / "new.csv").string());
  ASSERT_TRUE(none.ok()) << none.error().message;
  EXPECT_EQ(none->table().rows(), 0);
  // bad input: a clear error naming the file
  std::ofstream(dir / "bad.csv") << "ball_x,ball_y\n1,zz\n";
  auto bad = Document::open((dir / "bad.csv").string());
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("bad.csv"), std::string::npos) << bad.error().message;
}

TEST(Document, OpensHeliosFilesThroughTheImporterAndSavesToACsv) {
  const auto dir = test::scratch("doc_helios");
  const auto conf = dir / "tiny-v3.conf";
  std::filesystem::copy_file(test::test_data("learn/tiny-v3.conf"), conf);
  auto d = Document::open(conf.string());
  ASSERT_TRUE(d.ok()) << d.error().message;
  EXPECT_EQ(d->table().rows(), 4);
  EXPECT_EQ(d->saved_table().rows(), 0);  // nothing saved as CSV yet
  EXPECT_EQ(d->save_path(), (dir / "tiny-v3.csv").string());
  EXPECT_EQ(d->pairs()[6], 8);  // the file's roles: 7 <-> 8
  EXPECT_EQ(d->pairs()[5], 6);  // 6 is a centre role
  const std::string conf_text = *learn::read_file(conf.string());
  ASSERT_TRUE(d->save(d->table(), false).ok());
  EXPECT_EQ(*learn::read_file(conf.string()), conf_text);  // the .conf is never written
  EXPECT_EQ(learn::SnapshotTable::load_csv(d->save_path())->rows(), 4);
  // a second import must not overwrite the CSV now at its save path without force
  auto again = Document::open(conf.string());
  ASSERT_TRUE(again.ok());
  EXPECT_TRUE(again->changed_on_disk());
  EXPECT_FALSE(again->save(test::rows(1), false).ok());
  EXPECT_EQ(learn::SnapshotTable::load_csv(d->save_path())->rows(), 4);
  EXPECT_TRUE(again->save(test::rows(1), true).ok());
}

TEST(Document, PairsComeFromTheRolesSideFile) {
  const auto dir = test::scratch("doc_pairs");
  const std::string csv = (dir / "a.csv").string();
  ASSERT_TRUE(test::rows(3).save_csv(csv).ok());
  auto h = Document::open(test::test_data("learn/tiny-v3.conf").string(), {.save_as = (dir / "x.csv").string()});
  ASSERT_TRUE(h.ok());
  // the side file fs_train import-helios writes
  std::ofstream(csv + ".roles.json") << R"({"roles":[{"number":1,"pair":0},{"number":2,"pair":3},{"number":3,"pair":2},
    {"number":4,"pair":5},{"number":5,"pair":4},{"number":6,"pair":0},{"number":7,"pair":8},{"number":8,"pair":7},
    {"number":9,"pair":10},{"number":10,"pair":9},{"number":11,"pair":0}]})";
  auto d = Document::open(csv);
  ASSERT_TRUE(d.ok()) << d.error().message;
  EXPECT_EQ(d->pairs()[6], 8);
  EXPECT_EQ(d->pairs()[10], 11);
  EXPECT_EQ(d->pairs_source(), csv + ".roles.json");
  std::ofstream(dir / "broken.json") << R"({"roles":[{"number":2,"pair":3}]})";
  EXPECT_FALSE(Document::open(csv, {.pairs_file = (dir / "broken.json").string()}).ok());
}

TEST(Document, ReportsALeftoverAutosaveAndRecoversIt) {
  const auto dir = test::scratch("doc_recover");
  const std::string csv = (dir / "a.csv").string();
  ASSERT_TRUE(test::rows(3).save_csv(csv).ok());
  auto d = Document::open(csv);
  ASSERT_TRUE(d.ok());
  ASSERT_TRUE(d->autosave(test::rows(5)).ok());
  auto again = Document::open(csv);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again->table().rows(), 3);
  ASSERT_FALSE(again->notes().empty());
  EXPECT_NE(again->notes().back().find("--recover"), std::string::npos) << again->notes().back();
  auto rec = Document::open(csv, {.recover = true});
  ASSERT_TRUE(rec.ok());
  EXPECT_EQ(rec->table().rows(), 5);
  EXPECT_EQ(rec->saved_table().rows(), 3);  // still unsaved
  ASSERT_TRUE(rec->save(rec->table(), false).ok());
  EXPECT_FALSE(std::filesystem::exists(rec->autosave_path()));
  EXPECT_FALSE(Document::open(csv, {.recover = true}).ok());  // nothing left to recover
}

}  // namespace
}  // namespace fs::edit

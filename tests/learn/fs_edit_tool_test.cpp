// Runs the fs_edit binary in scripted mode: edits saved, PNG rendered (with a preview of trained nets), a newer
// output file is not silently overwritten, a bad script fails without writing, --record refuses an existing file.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include "fs/learn/atomic_file.h"
#include "test_util.h"

namespace fs::learn {
namespace {

int run_edit(const std::string& args) {
  const char* d = std::getenv("FS_BIN_DIR");
  const std::string log = test::tmp_path("fs_edit.log");
  const int rc = std::system((std::string(d ? d : "build/bin") + "/fs_edit " + args + " >" + log + " 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

TEST(FsEditTool, ScriptSavesRendersAndRefusesNewerOutput) {
  namespace fsys = std::filesystem;
  const std::string in = test::tmp_path("ed_in.csv"), out = test::tmp_path("ed_out.csv"),
                    script = test::tmp_path("ed.txt"), png = test::tmp_path("ed.png");
  ASSERT_TRUE(test::synthetic_table(4).save_csv(in).ok());
  std::ofstream(script) << "ball 20 10\nmove 10 25 12\nadd\ndelete\nstep -3\nmirror\nreplace\n";
  ASSERT_EQ(run_edit("--data " + in + " --script " + script + " --out " + out + " --render " + png), 0);
  auto t = SnapshotTable::load_csv(out);
  ASSERT_TRUE(t.ok()) << t.error().message;
  EXPECT_EQ(t->rows(), 4);  // added one, deleted it
  EXPECT_GT(fsys::file_size(png), 1000u);
  // out is now newer than in: a second run must not overwrite it silently
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const auto before = fsys::last_write_time(out);
  EXPECT_NE(run_edit("--data " + in + " --script " + script + " --out " + out), 0);
  EXPECT_EQ(fsys::last_write_time(out), before);
  EXPECT_EQ(run_edit("--data " + in + " --script " + script + " --out " + out + " --force"), 0);
  // preview of shipped nets
  const char* d = std::getenv("FS_TEST_DATA");
  const fsys::path w = fsys::path(d ? d : "tests/data").parent_path().parent_path() / "formations/weights/normal.fsw";
  EXPECT_EQ(run_edit("--script " + script + " --render " + png + " --weights " + w.string() + " --data " + in), 0);
  // a bad script: error, nothing written
  const std::string out2 = test::tmp_path("ed_out2.csv");
  std::ofstream(script) << "ball 1 2\nteleport 3\n";
  EXPECT_NE(run_edit("--data " + in + " --script " + script + " --out " + out2), 0);
  EXPECT_FALSE(fsys::exists(out2));
  // a missing --data file is an error, not an empty table
  std::ofstream(script) << "add\n";
  EXPECT_NE(run_edit("--data " + test::tmp_path("no_such.csv") + " --script " + script + " --out " + out2), 0);
  EXPECT_FALSE(fsys::exists(out2));
  // a HELIOS file opens through the importer; snap is a script operation too
  std::ofstream(script) << "snap\nadd\n";
  EXPECT_EQ(run_edit("--data " + test::test_data("tiny-v3.conf") + " --script " + script + " --out " + out2), 0);
  auto h = SnapshotTable::load_csv(out2);
  ASSERT_TRUE(h.ok()) << h.error().message;
  EXPECT_EQ(h->rows(), 5);
  fsys::remove(out2);
  // --record never overwrites an earlier session's record (refused before any window opens), and is not for
  // the scripted mode
  const std::string record = test::tmp_path("ed_record.txt");
  std::ofstream(record) << "move 7 1 2\n";
  EXPECT_EQ(run_edit(in + " --record " + record), 1);
  EXPECT_EQ(*read_file(record), "move 7 1 2\n");
  fsys::remove(record);
  EXPECT_EQ(run_edit("--data " + in + " --script " + script + " --record " + record), 1);
  EXPECT_FALSE(fsys::exists(record));
  for (const auto& p : {in, out, script, png}) fsys::remove(p);
}

}  // namespace
}  // namespace fs::learn

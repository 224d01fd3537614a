#pragma once
/// @file
/// fs_train compare: the table of fs_train's default (auto) recipe against the paper's recipe, the Delaunay
/// baseline and a kNN baseline (k chosen on held-out rows), mean position error (eq. 1) on the test part,
/// mean and standard deviation over seeds, per data file. Inputs: HELIOS formation files (.conf, imported in
/// memory), snapshot CSVs (mirror pairs from a `.roles.json` beside them), or directories holding HELIOS'
/// expert files (normal, offense, defense, goalie, both set plays, kick-in, both indirect free kicks).
/// Or one fixed split given as files (--train/--val/--test): the seeds then vary only the nets' initialisation.

#include <cstdint>
#include <string>
#include <vector>

#include "fs/common/result.h"
#include "fs/learn/formation_trainer.h"

namespace fs::learn {

/// Exit status of `fs_train compare` when none of its inputs exists (a directory that is absent is skipped).
inline constexpr int kCompareSkipped = 77;

struct CompareCommand {
  std::vector<std::string> inputs;   ///< files or directories; empty = $FS_SHARED_DIR/data/helios
  std::string train, val, test;      ///< a fixed split instead of `inputs`
  std::vector<std::uint64_t> seeds = {1, 2, 3, 4, 5};
  SplitOptions split;                ///< fractions; twins_together off with --random-split
  std::string scheme = "ball";
  int threads = 2;
  std::string report;                ///< JSON of every run, written atomically
  bool quiet = false;
  /// Set by run_compare: no input existed (the caller exits with kCompareSkipped).
  bool skipped = false;
};

/// The HELIOS expert files found in `dir` (JSON or text name variants), in the table's order.
std::vector<std::string> helios_expert_files(const std::string& dir);

Status run_compare(CompareCommand& cmd);

}  // namespace fs::learn

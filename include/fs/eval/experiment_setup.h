#pragma once
/// @file
/// Shared set-up of the paper's experiments (§6, §6.1) run by `fs_eval`: options, the data set, the constant
/// test split, training one formation with fs_learn, evaluation with ball noise, and the output files
/// (CSV written atomically, a Markdown summary per experiment). Positions in metres, rcssserver's global frame.

#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "fs/common/result.h"
#include "fs/learn/formation_eval.h"
#include "fs/learn/formation_model.h"
#include "fs/learn/formation_trainer.h"
#include "fs/learn/scheme.h"
#include "fs/learn/snapshot_table.h"

namespace fs::eval {

struct EvalOptions {
  std::string out_dir = "docs/results";  ///< directory for CSV, PNG and summaries (created)
  std::string data;                      ///< expert snapshot CSV ("" = first of default_data_candidates())
  std::string expert;                    ///< expert CSV for `quality` ("" = normal_expert.csv beside the data, else the data)
  std::string novice;                    ///< novice CSV for `quality` ("" = normal_novice.csv beside the data, else
                                         ///< the expert data + placement noise)
  bool quick = false;                    ///< tiny sizes (seconds), for ctest
  std::uint64_t seed = 1;                ///< master seed (training seeds are seed, seed+1, ...)
  int seeds = 3;                         ///< repetitions averaged in hidden/samples/noise/update
  int hidden = 36;                       ///< hidden units where an experiment does not vary them (paper: 36)
  int max_epochs = 200;                  ///< LM epoch limit (early stopping usually stops far earlier)
  int threads = 2;                       ///< training threads
  std::function<void(const std::string&)> progress;  ///< progress lines (may be empty)
  Status validate() const;
  /// out_dir/file.
  std::string out_path(const std::string& file) const;
  /// Sends a progress line (if a progress sink is set).
  void say(const std::string& line) const;
};

/// Where the default data set is looked for, in order: formations/data/normal.csv, then
/// $FS_SHARED_DIR/data/bench/normal-955.csv (or /work/shared/...). Empty entries skipped.
std::vector<std::string> default_data_candidates();

/// The loaded data set with its constant 70/10/20 split.
struct ExperimentData {
  std::string source;         ///< path, or "sbsp-dump(N, seed)"
  learn::SnapshotTable all;
  learn::Split split;
};

/// `name` in the directory of the data file `source` when that file exists, else "".
std::string sibling_file(const std::string& source, const std::string& name);

/// Loads `path` (or the defaults; with none present, an SBSP observation dump of 955 rows) and splits it
/// with the paper's proportions and a fixed test seed.
Result<ExperimentData> load_experiment_data(const std::string& path, std::uint64_t seed);

/// SBSP observation data: fs_agent's dump_sbsp (the formation fs_player --dump-sbsp writes) parsed.
Result<learn::SnapshotTable> sbsp_table(int rows, std::uint64_t seed);

/// Trains `scheme` on train/val and compiles the model.
Result<learn::FormationModel> train_model(const learn::Scheme& scheme, const learn::SnapshotTable& train,
                                          const learn::SnapshotTable& val, const learn::TrainOptions& options);
/// TrainOptions from EvalOptions (hidden, epochs, threads, early stopping on) with this seed.
learn::TrainOptions train_options(const EvalOptions& o, std::uint64_t seed);

/// Copy of `t` with Gaussian noise of standard deviation `sigma_m` added to ball_x and ball_y.
learn::SnapshotTable with_ball_noise(const learn::SnapshotTable& t, double sigma_m, std::uint64_t seed);
/// Copy of `t` with Gaussian noise of standard deviation `sigma_m` added to every player coordinate except
/// the goalie's (a stand-in for a less careful expert).
learn::SnapshotTable with_placement_noise(const learn::SnapshotTable& t, double sigma_m, std::uint64_t seed);
/// The first `n` rows of `t` after a seeded shuffle.
learn::SnapshotTable subsample(const learn::SnapshotTable& t, int n, std::uint64_t seed);

/// Mean and sample standard deviation.
struct MeanStd {
  double mean = 0, std = 0;
  int n = 0;
};
MeanStd mean_std(const std::vector<double>& v);

/// A CSV table: header + rows of numbers (written with 6 significant digits), atomically.
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  std::string to_string() const;
};
Status write_csv(const std::string& path, const CsvTable& t);
/// Writes text atomically, creating parent directories.
Status write_text(const std::string& path, const std::string& text);

/// What every experiment hands back: its Markdown section (table beside the paper's numbers) and the
/// sanity checks of its figures (empty = all passed).
struct ExperimentReport {
  std::string name;
  std::string markdown;
  std::vector<std::string> failed_checks;
  double seconds = 0;
};

/// Adds `what` to report.failed_checks unless `ok`.
void check(ExperimentReport& r, bool ok, const std::string& what);

}  // namespace fs::eval

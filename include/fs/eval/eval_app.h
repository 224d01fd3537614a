#pragma once
/// @file
/// The work behind `fs_eval`'s subcommands: one experiment by name, or all of them, each writing its files
/// into EvalOptions::out_dir plus `<name>.md` (its Markdown section); `all` also writes `summary.md` (every
/// section in order) and `checks.txt` (the failed sanity checks, empty when all passed); one experiment
/// replaces only its own lines in `checks.txt`.

#include <string>
#include <vector>

#include "fs/eval/experiment_setup.h"

namespace fs::eval {

/// Experiment names in the order `all` runs them.
const std::vector<std::string>& experiment_names();

/// Settings of `--quick` (sizes for seconds, ctest): 1 seed, 8 hidden units, 30 epochs.
EvalOptions quick_options(EvalOptions o);

/// Runs experiment `name` (or "all"); returns the reports. Error for an unknown name or a failed step.
Result<std::vector<ExperimentReport>> run_experiments(const std::string& name, const EvalOptions& o);

}  // namespace fs::eval

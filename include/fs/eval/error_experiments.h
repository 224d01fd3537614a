#pragma once
/// @file
/// The paper's test-error experiments (§6, §6.1), each writing CSV (+ PNG where the paper has a figure) into
/// EvalOptions::out_dir and returning its Markdown section:
///  - hidden  (Fig. 8): hidden units vs mean / max test error, averaged over seeds, early stopping on;
///  - samples (Fig. 9): training samples vs mean / max test error;
///  - noise   (Table 1): Gaussian noise on the test balls (variance in m^2) vs mean error and its variance;
///  - update  (§6): modular scheme with the data-set update on vs off;
///  - observe (§6.1): the SBSP formation learned back from its targets and from its agents observed in motion;
///  - quality (§6.1): expert vs novice data set (normal_expert.csv / normal_novice.csv, or placement noise).
/// Errors are eq. 1 of the paper on the constant test part (fs_learn's evaluate()).

#include "fs/eval/experiment_setup.h"

namespace fs::eval {

Result<ExperimentReport> run_hidden(const EvalOptions& o, const ExperimentData& d);
Result<ExperimentReport> run_samples(const EvalOptions& o, const ExperimentData& d);
Result<ExperimentReport> run_noise(const EvalOptions& o, const ExperimentData& d);
Result<ExperimentReport> run_update(const EvalOptions& o, const ExperimentData& d);
Result<ExperimentReport> run_observe(const EvalOptions& o);
Result<ExperimentReport> run_quality(const EvalOptions& o, const ExperimentData& d);

}  // namespace fs::eval

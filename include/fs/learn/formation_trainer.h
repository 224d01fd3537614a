#pragma once
/// @file
/// FormationTrainer: trains one context's formation from snapshot tables following a Scheme (paper §4.2):
/// agents in the scheme's learning order, each with its own net(s) mapping its sources to its target. With
/// the data-set update on, after an agent is trained its columns in the working train/validation tables are
/// replaced by its estimates, so the agents that follow it learn from what they will see at run time.
/// Agents at the same topological level (or all agents, with the update off) are trained in parallel.
///
/// For small expert files it adds: mirror augmentation from a pair table (ball y negated, each player
/// swapped with its pair), weight decay or Bayesian regularisation (LmOptions), best-of-k restarts on the
/// validation error, and ensembles of m nets (mean output).
///
/// Missing values: an agent's training rows are those where its target and all its inputs are present; the
/// per-agent counts of dropped rows are reported.

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "fs/common/result.h"
#include "fs/learn/formation_weights.h"
#include "fs/learn/lm_trainer.h"
#include "fs/learn/scheme.h"
#include "fs/learn/snapshot_table.h"

namespace fs::learn {

/// Mirror pairs: pair[u-1] = the agent whose mirrored position agent u takes (u itself for centre roles).
using PairTable = std::array<int, kNumAgents>;
/// HELIOS' normal formation pairs (2<->3, 4<->5, 7<->8, 9<->10; 1, 6, 11 centre).
PairTable helios_pairs();

/// Table with every row mirrored (y -> -y, agent u <- pair(u)); other columns are copied unchanged.
SnapshotTable mirror_table(const SnapshotTable& t, const PairTable& pairs);

struct SplitOptions {
  double train_fraction = 0.7;      ///< share of rows for training
  double val_fraction = 0.1;        ///< share for validation (early stopping); the rest is the test part
  std::uint64_t test_seed = 2012;   ///< fixes the test part (the paper's constant test part)
  std::uint64_t val_seed = 1;       ///< shuffles train/validation among the non-test rows
  /// Keep a row and its exact mirror twin (same ball x, negated ball y: HELIOS' editor writes most samples
  /// twice) in the same part, so that neither the nets with mirror augmentation nor the Delaunay baseline
  /// see a test sample's mirror image while learning. Off = the paper's plain random split.
  bool twins_together = true;
  Status validate() const;
};

struct Split {
  SnapshotTable train, val, test;
};
/// Seeded split: the test rows depend only on `test_seed` and the rows (groups of twins when
/// `twins_together`).
Split split_table(const SnapshotTable& t, const SplitOptions& o);
/// Groups of row indices: each row alone, or with its mirror twin (same ball x, ball y negated, y != 0).
std::vector<std::vector<int>> twin_groups(const SnapshotTable& t);

struct TrainOptions {
  int hidden = 36;                         ///< hidden units per net
  Activation activation = Activation::kTanh;
  bool update = true;                      ///< data-set update with the leaders' estimates (paper §4.2)
  std::uint64_t seed = 1;                  ///< weight initialisation seed
  int restarts = 1;                        ///< nets trained per ensemble member; the best on validation kept
  int ensemble = 1;                        ///< nets averaged per agent
  bool mirror = false;                     ///< augment train and validation rows with their mirror images
  PairTable pairs = helios_pairs();        ///< used when `mirror`
  int threads = 2;                         ///< worker threads
  LmOptions lm;                            ///< Levenberg-Marquardt settings
  std::string context = "default";         ///< context name stored in the weights
  std::function<void(const std::string&)> progress;  ///< progress lines (may be empty); called under a lock

  Status validate() const;
};

struct AgentReport {
  int unum = 0;
  int level = 0;
  int train_rows = 0, val_rows = 0;        ///< rows used (after augmentation and dropping)
  int dropped_rows = 0;                    ///< training + validation rows dropped for missing values
  std::vector<LmSummary> nets;             ///< the kept net of each ensemble member
  double seconds = 0;
};

struct TrainResult {
  FormationWeights weights;
  SnapshotTable working_train;      ///< the training rows (incl. mirrored ones) after the data-set updates
  std::vector<AgentReport> agents;  ///< in learning order
  double seconds = 0;
};

/// Trains all agents. `val` may have 0 rows (no early stopping).
Result<TrainResult> train_formation(const Scheme& scheme, const SnapshotTable& train, const SnapshotTable& val,
                                    const TrainOptions& options);

}  // namespace fs::learn

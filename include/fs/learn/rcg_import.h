#pragma once
/// @file
/// Snapshots from rcssserver game logs: for the shows (cycles) of chosen play modes, the ball and one team's
/// 11 players as snapshot rows (`ball_x,ball_y,p1_x,...,p11_y`, plus `time`). A right-side team is rotated
/// by 180 degrees (x -> -x, y -> -y) by default so that, like the project's own data, it attacks toward +x
/// with its goal at x = -52.5. Players not on the field are missing values (empty cells).
/// The log is read with fs::rcss's .rcg reader (text ULG4..ULG6, plain or gzip-compressed).

#include <string>
#include <vector>

#include "fs/common/result.h"
#include "fs/learn/snapshot_table.h"
#include "fs/rcss/play_mode.h"
#include "fs/rcss/rcg_reader.h"

namespace fs::learn {

struct RcgImportOptions {
  std::string team = "l";  ///< "l", "r" or a team name as written in the log's (team ...) line
  std::vector<rcss::PlayMode> play_modes = {rcss::PlayMode::PlayOn};  ///< shows of these modes are kept
  int every = 1;           ///< keep every N-th kept show (>= 1), counted over the kept shows
  bool mirror = true;      ///< rotate a right-side team by 180 deg so it attacks +x
  Status validate() const;
};

/// Parses a comma-separated list of play-mode wire names ("play_on,kick_in_l"); error names the bad one.
Result<std::vector<rcss::PlayMode>> parse_play_modes(const std::string& list);

struct RcgImportSummary {
  std::string team;                  ///< the team's name in the log
  rcss::Side side = rcss::Side::Left;
  bool mirrored = false;
  int shows = 0;                     ///< shows in the log
  int matched = 0;                   ///< shows in a chosen play mode
  int rows = 0;                      ///< rows written (after --every)
  int missing_players = 0;           ///< player slots left empty (not on the field)
};

/// The snapshot table of `log` for `o` (columns: standard + `time`); error when the team is not in the log
/// or no show matches.
Result<SnapshotTable> import_rcg(const rcss::RcgLog& log, const RcgImportOptions& o, RcgImportSummary* summary = nullptr);

/// fs_train import-rcg: reads `rcg`, writes `out_csv` atomically, prints a one-line summary unless `quiet`.
Status run_import_rcg(const std::string& rcg, const std::string& out_csv, const RcgImportOptions& o, bool quiet);

}  // namespace fs::learn

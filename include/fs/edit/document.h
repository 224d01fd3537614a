#pragma once
/// @file
/// Document: the file side of fs_edit's window mode. Opens a snapshot CSV (or a HELIOS / fedit formation file
/// through fs_learn's importer), knows where saves go, and keeps the rules that lose no work:
///  - save writes the CSV atomically, and refuses (unless forced) when the file on disk is no longer what was
///    opened or last saved (content compared, so a touch without a change does not count; a HELIOS import
///    refuses to overwrite any CSV already at its save path);
///  - autosave writes the rows to the side file `FILE.autosave.csv` (atomically); a successful save removes it;
///  - on open, an autosave side file newer than the file (left by a session that did not save) is reported,
///    and `recover` opens it instead (saves still go to FILE, under the same overwrite rule).
/// Mirror pairs come from `pairs_file`, else the side file `FILE.roles.json` (written by
/// `fs_train import-helios`), else the HELIOS file's roles, else the project's 4-4-2 pairs.

#include <cstdint>
#include <string>
#include <vector>

#include "fs/common/result.h"
#include "fs/learn/formation_trainer.h"
#include "fs/learn/snapshot_table.h"

namespace fs::edit {

struct OpenOptions {
  std::string pairs_file;  ///< roles side file or HELIOS JSON file with the mirror pairs (empty: see above)
  std::string save_as;     ///< CSV saves go to (empty: the opened CSV, or a HELIOS file's name with .csv)
  bool recover = false;    ///< open FILE.autosave.csv instead of FILE
};

class Document {
 public:
  /// Opens `path`: `.csv` as a snapshot table (a missing file is a new, empty table), anything else through
  /// the HELIOS importer. Errors name the file and the problem.
  static Result<Document> open(const std::string& path, const OpenOptions& options = {});

  const learn::SnapshotTable& table() const { return table_; }  ///< rows as opened
  /// Rows of the save target as they are on disk (empty when it does not exist): what "not dirty" means.
  const learn::SnapshotTable& saved_table() const { return saved_; }
  const learn::PairTable& pairs() const { return pairs_; }
  const std::string& pairs_source() const { return pairs_source_; }
  const std::string& save_path() const { return save_path_; }
  std::string autosave_path() const { return autosave_path_for(save_path_); }
  /// Messages for the user about the open (HELIOS import, autosave found or recovered).
  const std::vector<std::string>& notes() const { return notes_; }

  /// True when the save target's content is no longer what was opened or last saved (or it appeared since).
  bool changed_on_disk() const;
  /// Writes `table` to save_path() atomically; refuses when changed_on_disk() and not `force`. On success the
  /// autosave side file is removed and the new content becomes the reference for the overwrite check.
  Status save(const learn::SnapshotTable& table, bool force);
  /// Writes `table` to autosave_path() atomically.
  Status autosave(const learn::SnapshotTable& table) const;

  /// `dir/name.csv` -> `dir/name.autosave.csv`; other names get `.autosave.csv` appended.
  static std::string autosave_path_for(const std::string& path);

 private:
  struct Fingerprint {
    bool exists = false;
    std::uintmax_t size = 0;
    std::size_t hash = 0;
    bool operator==(const Fingerprint&) const = default;
  };
  static Fingerprint fingerprint(const std::string& path);

  learn::SnapshotTable table_, saved_;
  learn::PairTable pairs_{};
  std::string pairs_source_, save_path_;
  std::vector<std::string> notes_;
  Fingerprint on_disk_;
};

}  // namespace fs::edit

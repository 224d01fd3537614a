#include "fs/edit/document.h"

#include <algorithm>
#include <filesystem>
#include <functional>
#include <optional>

#include "fs/learn/atomic_file.h"
#include "fs/learn/helios_import.h"
#include "fs/learn/snapshot_editor.h"

namespace fs::edit {
namespace fsys = std::filesystem;

std::string Document::autosave_path_for(const std::string& path) {
  const fsys::path p(path);
  if (p.extension() == ".csv") return (p.parent_path() / (p.stem().string() + ".autosave.csv")).string();
  return path + ".autosave.csv";
}

namespace {

bool header_only(const std::string& path) {
  auto text = learn::read_file(path);
  if (!text) return false;
  int lines = 0;
  std::size_t at = 0;
  while (at < text->size()) {
    const std::size_t end = std::min(text->find('\n', at), text->size());
    lines += text->find_first_not_of(" \t\r", at) < end;
    at = end + 1;
  }
  return lines <= 1;
}

}  // namespace

Document::Fingerprint Document::fingerprint(const std::string& path) {
  Fingerprint f;
  std::error_code ec;
  if (!fsys::exists(path, ec)) return f;
  f.exists = true;
  auto text = learn::read_file(path);
  if (!text) return f;  // unreadable: size 0, hash 0, still "exists"
  f.size = text->size();
  f.hash = std::hash<std::string>{}(*text);
  return f;
}

Result<Document> Document::open(const std::string& path, const OpenOptions& options) {
  Document d;
  std::error_code ec;
  const bool is_csv = fsys::path(path).extension() == ".csv";
  std::optional<learn::PairTable> helios_pairs;
  if (is_csv) {
    d.save_path_ = options.save_as.empty() ? path : options.save_as;
    if (fsys::exists(path, ec)) {
      auto t = learn::SnapshotTable::load_csv(path);
      if (!t && !header_only(path)) return t.error();
      if (t) d.table_ = std::move(*t);  // a header without rows (all rows deleted and saved): an empty table
    } else {
      d.notes_.push_back(path + " does not exist yet: a new table");
    }
  } else {
    auto h = learn::load_helios(path);
    if (!h) return h.error();
    d.table_ = h->samples;
    helios_pairs = h->pairs();
    d.save_path_ = options.save_as.empty() ? fsys::path(path).replace_extension(".csv").string() : options.save_as;
    d.notes_.push_back(path + ": HELIOS " + h->format + " file, " + std::to_string(h->samples.rows()) +
                       " samples; saves go to " + d.save_path_);
  }
  if (d.table_.rows() > 0 && !d.table_.has_standard_columns())
    return Error{path + ": lacks the standard columns ball_x,ball_y,p1_x,...,p11_y"};

  // What "saved" means: the save target as it is now; a HELIOS import has saved nothing yet.
  d.on_disk_ = fingerprint(d.save_path_);
  if (is_csv && d.on_disk_.exists) {
    if (d.save_path_ == path) {
      d.saved_ = d.table_;
    } else if (auto s = learn::SnapshotTable::load_csv(d.save_path_)) {
      d.saved_ = std::move(*s);
    }
  }
  if (!is_csv) d.on_disk_ = Fingerprint{};  // any CSV already at the save path is someone else's

  const std::string side = d.autosave_path();
  if (fsys::exists(side, ec)) {
    const bool newer = !fsys::exists(d.save_path_, ec) || fsys::last_write_time(side) >= fsys::last_write_time(d.save_path_);
    if (options.recover) {
      auto t = learn::SnapshotTable::load_csv(side);
      if (!t) return t.error();
      d.table_ = std::move(*t);
      d.notes_.push_back("recovered " + std::to_string(d.table_.rows()) + " rows from " + side);
    } else if (newer) {
      d.notes_.push_back("autosave " + side + " is newer than " + d.save_path_ + ": --recover opens it");
    }
  } else if (options.recover) {
    return Error{"--recover: no autosave file " + side};
  }

  if (!options.pairs_file.empty()) {
    auto p = learn::load_pairs(options.pairs_file);
    if (!p) return p.error();
    d.pairs_ = *p;
    d.pairs_source_ = options.pairs_file;
  } else if (const std::string roles = path + ".roles.json"; fsys::exists(roles, ec)) {
    auto p = learn::load_pairs(roles);
    if (!p) return p.error();
    d.pairs_ = *p;
    d.pairs_source_ = roles;
  } else if (helios_pairs) {
    d.pairs_ = *helios_pairs;
    d.pairs_source_ = path + " roles";
  } else {
    d.pairs_ = learn::SnapshotEditor::project_pairs();
    d.pairs_source_ = "default 2-3,4-5,6-7,8-9,10-11";
  }
  return d;
}

bool Document::changed_on_disk() const { return !(fingerprint(save_path_) == on_disk_); }

Status Document::save(const learn::SnapshotTable& table, bool force) {
  if (!force && changed_on_disk())
    return Error{save_path_ + " changed on disk since it was opened (or last saved): not saved"};
  if (auto st = table.save_csv(save_path_); !st) return st;
  on_disk_ = fingerprint(save_path_);
  saved_ = table;
  std::error_code ec;
  fsys::remove(autosave_path(), ec);
  return ok_status();
}

Status Document::autosave(const learn::SnapshotTable& table) const { return table.save_csv(autosave_path()); }

}  // namespace fs::edit

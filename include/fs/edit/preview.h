#pragma once
/// @file
/// Preview: what the learned functions make of the shown ball, for fs_edit's live preview: the trained nets
/// of a weight file (learn::FormationModel) and the Delaunay interpolation (learn::DelaunayFormation) of the
/// rows being edited, rebuilt whenever the rows change.

#include <memory>
#include <optional>
#include <string>

#include "fs/common/result.h"
#include "fs/learn/delaunay_formation.h"
#include "fs/learn/formation_model.h"
#include "fs/learn/snapshot_editor.h"

namespace fs::edit {

class Preview {
 public:
  /// Loads the nets of weight file `path`; error when it does not load or needs features besides the ball.
  Status load_nets(const std::string& path);
  /// Rebuilds the Delaunay interpolation from the editor's rows when `rows_revision` changed since the last
  /// call (fewer than 3 rows: no Delaunay preview).
  void update(const learn::SnapshotEditor& editor, int rows_revision);

  std::optional<learn::Targets> nets(Vector2D ball) const;
  std::optional<learn::Targets> delaunay(Vector2D ball) const;
  const std::string& nets_name() const { return nets_name_; }  ///< weight file name, empty without nets
  int delaunay_samples() const { return delaunay_ ? delaunay_->num_samples() : 0; }

 private:
  std::shared_ptr<const learn::FormationModel> nets_;
  std::optional<learn::DelaunayFormation> delaunay_;
  std::string nets_name_;
  int revision_ = -1;
};

}  // namespace fs::edit

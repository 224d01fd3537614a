#include "fs/edit/preview.h"

#include <filesystem>

namespace fs::edit {

Status Preview::load_nets(const std::string& path) {
  auto m = learn::FormationModel::load(path);
  if (!m) return m.error();
  if (!m->extra_features().empty())
    return Error{path + ": its nets read features besides the ball (" + m->extra_features().front() +
                 ", ...); the preview moves only the ball"};
  nets_ = std::make_shared<const learn::FormationModel>(std::move(*m));
  nets_name_ = std::filesystem::path(path).filename().string();
  return ok_status();
}

void Preview::update(const learn::SnapshotEditor& editor, int rows_revision) {
  if (rows_revision == revision_) return;
  revision_ = rows_revision;
  delaunay_.reset();
  if (editor.rows() < 3) return;
  auto d = learn::DelaunayFormation::create(editor.table());
  if (d) delaunay_ = std::move(*d);
}

std::optional<learn::Targets> Preview::nets(Vector2D ball) const {
  if (!nets_) return std::nullopt;
  return nets_->targets({ball});
}

std::optional<learn::Targets> Preview::delaunay(Vector2D ball) const {
  if (!delaunay_) return std::nullopt;
  return delaunay_->targets({ball});
}

}  // namespace fs::edit

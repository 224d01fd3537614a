#include "fs/agent/learned_formation.h"

#include <filesystem>

namespace fs::agent {

Result<std::unique_ptr<LearnedFormation>> LearnedFormation::load(const std::string& dir) {
  if (dir.empty()) return Error{"--formations DIR not given"};
  if (!std::filesystem::is_directory(dir)) return Error{"formations directory '" + dir + "' does not exist"};
  // fs_learn (FormationModel inference) is not merged into this branch yet.
  return Error{"fs_learn not available in this build"};
}

Targets LearnedFormation::targets_for(Vector2D ball, std::string_view context) const {
  return fallback_.targets_for(ball, context);
}

}  // namespace fs::agent

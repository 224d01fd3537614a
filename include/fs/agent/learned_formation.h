#pragma once
/// @file
/// The learned formation: per context one set of per-player networks (fs_learn's FormationModel) mapping
/// features (ball position, leaders first) to the 11 targets. Until fs_learn is merged this class only knows
/// how to say that it cannot load, and `make_formation` falls back to the static formation.

#include <memory>
#include <string>

#include "fs/agent/formation.h"

namespace fs::agent {

class LearnedFormation final : public Formation {
 public:
  /// Loads every context's model from `dir`; errors name the file and the problem.
  static Result<std::unique_ptr<LearnedFormation>> load(const std::string& dir);

  Targets targets_for(Vector2D ball, std::string_view context) const override;
  std::string name() const override { return "learned"; }

 private:
  LearnedFormation() = default;
  StaticFormation fallback_;  // contexts without a model
};

}  // namespace fs::agent

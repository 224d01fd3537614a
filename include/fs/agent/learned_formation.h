#pragma once
/// @file
/// The learned formation: per context one fs_learn `FormationModel` (per-player networks evaluated in the
/// scheme's learning order, leaders first) mapping the ball position to the 11 targets. Models are found
/// through the contexts file (`DIR/contexts.json`: each context names its weight file) or, without one, as
/// `DIR/weights/*.fsw` / `DIR/*.fsw` keyed by the context stored in each file. Contexts without a model use
/// the static formation.

#include <memory>
#include <string>
#include <vector>

#include "fs/agent/formation.h"
#include "fs/learn/formation_model.h"

namespace fs::agent {

class LearnedFormation final : public Formation {
 public:
  /// Loads every context's model from `dir`; errors name the file and the problem. `loaded` (optional)
  /// receives the contexts that got a model.
  static Result<std::unique_ptr<LearnedFormation>> load(const std::string& dir,
                                                        std::vector<std::string>* loaded = nullptr);

  Targets targets_for(Vector2D ball, std::string_view context) const override;
  std::string name() const override { return "learned"; }

 private:
  LearnedFormation() = default;
  learn::FormationSet models_;
  StaticFormation fallback_;
};

}  // namespace fs::agent

#include "fs/agent/learned_formation.h"

#include <filesystem>

#include "fs/context/context_config.h"

namespace fs::agent {

namespace fsys = std::filesystem;

Result<std::unique_ptr<LearnedFormation>> LearnedFormation::load(const std::string& dir,
                                                                 std::vector<std::string>* loaded) {
  if (dir.empty()) return Error{"--formations DIR not given"};
  if (!fsys::is_directory(dir)) return Error{"formations directory '" + dir + "' does not exist"};
  std::vector<std::string> paths;
  const fsys::path contexts = fsys::path(dir) / "contexts.json";
  if (fsys::exists(contexts)) {
    auto cfg = context::load_context_config(contexts.string());
    if (!cfg) return cfg.error();
    for (const auto& c : cfg->contexts) {
      if (c.weights.empty()) continue;
      const fsys::path p = fsys::path(dir) / c.weights;
      if (fsys::exists(p)) paths.push_back(p.string());
    }
  } else {
    for (const fsys::path& sub : {fsys::path(dir) / "weights", fsys::path(dir)}) {
      if (!fsys::is_directory(sub)) continue;
      for (const auto& e : fsys::directory_iterator(sub))
        if (e.path().extension() == ".fsw") paths.push_back(e.path().string());
    }
  }
  if (paths.empty()) return Error{"no weight files (.fsw) found in '" + dir + "'"};
  auto set = learn::FormationSet::load(paths);
  if (!set) return set.error();
  for (const auto& ctx : set->contexts()) {
    const auto* m = set->find(ctx);
    if (m && !m->extra_features().empty())
      return Error{"model of context '" + ctx + "' needs features fs_player does not provide (" +
                   m->extra_features().front() + ", ...)"};
  }
  std::unique_ptr<LearnedFormation> f(new LearnedFormation());
  f->models_ = std::move(*set);
  if (loaded) *loaded = f->models_.contexts();
  return f;
}

Targets LearnedFormation::targets_for(Vector2D ball, std::string_view context) const {
  if (const auto* m = models_.find(std::string(context))) {
    learn::FormationFeatures features;
    features.ball = ball;
    return m->targets(features);
  }
  return fallback_.targets_for(ball, context);
}

}  // namespace fs::agent

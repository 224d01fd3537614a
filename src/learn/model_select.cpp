#include "fs/learn/model_select.h"

#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <random>

#include "fs/learn/formation_eval.h"
#include "fs/learn/formation_model.h"

namespace fs::learn {
namespace {

using Clock = std::chrono::steady_clock;

TrainOptions with(TrainOptions o, int hidden, double decay, bool bayesian, bool mirror) {
  o.hidden = hidden;
  o.lm.weight_decay = decay;
  o.lm.bayesian = bayesian;
  o.mirror = mirror;
  if (bayesian) {  // trainbr: no early stopping; 300 epochs reach the evidence optimum on the HELIOS files
    o.lm.max_fail = 0;
    o.lm.max_epochs = 300;
  }
  return o;
}

// Pooled eq. 1 error over held-out parts: sum of distances / number of (sample, agent) pairs.
struct Pool {
  double sum = 0;
  long pairs = 0;
  void add(const ErrorStats& s) {
    sum += s.mean_error_m * s.pairs;
    pairs += s.pairs;
  }
  double mean() const { return pairs > 0 ? sum / static_cast<double>(pairs) : 0.0; }
};

Result<ErrorStats> held_out_error(const Scheme& scheme, const SnapshotTable& train, const SnapshotTable& val,
                                  const SnapshotTable& held, const TrainOptions& o) {
  auto tr = train_recipe(scheme, train, val, o);
  if (!tr) return tr.error();
  auto model = FormationModel::create(tr->weights);
  if (!model) return model.error();
  auto e = evaluate(*model, held);
  if (!e) return e.error();
  return e->all;
}

}  // namespace

bool learns_from_validation(const TrainOptions& o) { return o.lm.bayesian && o.lm.max_fail == 0; }

Result<TrainResult> train_recipe(const Scheme& scheme, const SnapshotTable& train, const SnapshotTable& val,
                                 const TrainOptions& options) {
  if (learns_from_validation(options) && val.rows() > 0) {
    auto all = train.concat(val);
    if (!all) return all.error();
    return train_formation(scheme, *all, SnapshotTable(train.columns()), options);
  }
  return train_formation(scheme, train, val, options);
}

TrainOptions paper_recipe(const TrainOptions& base) {
  TrainOptions o = base;
  const TrainOptions d;
  o.hidden = d.hidden;
  o.activation = d.activation;
  o.update = d.update;
  o.restarts = d.restarts;
  o.ensemble = d.ensemble;
  o.mirror = d.mirror;
  o.lm = d.lm;
  return o;
}

std::vector<Recipe> default_candidates(const TrainOptions& base) {
  const TrainOptions p = paper_recipe(base);
  return {
      {"h36 (paper)", p},
      {"h16", with(p, 16, 0.0, false, false)},
      {"h8 decay mirror", with(p, 8, 0.01, false, true)},
      {"h8 bayes mirror", with(p, 8, 0.0, true, true)},
      {"h16 bayes", with(p, 16, 0.0, true, false)},
      {"h16 bayes mirror", with(p, 16, 0.0, true, true)},
  };
}

Result<Selection> select_model(const Scheme& scheme, const SnapshotTable& train, const SnapshotTable& val,
                               const TrainOptions& base, const SelectOptions& so, std::vector<Recipe> candidates) {
  const auto t0 = Clock::now();
  if (so.folds < 2) return Error{"SelectOptions.folds = " + std::to_string(so.folds) + ": must be >= 2"};
  Selection sel;
  sel.candidates = candidates.empty() ? default_candidates(base) : std::move(candidates);
  std::vector<Pool> pools(sel.candidates.size());
  auto say = [&](const std::string& s) {
    if (base.progress) base.progress(s);
  };
  for (auto& c : sel.candidates) c.options.progress = nullptr;  // one line per candidate, not per net

  if (val.rows() >= so.min_val_rows) {
    sel.method = "validation part (" + std::to_string(val.rows()) + " rows)";
    for (size_t c = 0; c < sel.candidates.size(); ++c) {
      // A recipe that learns from the validation rows is scored on them only after training without them.
      TrainOptions o = sel.candidates[c].options;
      const SnapshotTable none(train.columns());
      auto e = held_out_error(scheme, train, learns_from_validation(o) ? none : val, val, o);
      if (!e) return e.error();
      pools[c].add(*e);
      say("  candidate " + sel.candidates[c].name + ": " + std::to_string(pools[c].mean()) + " m on validation");
    }
  } else {
    auto all = train.concat(val);
    if (!all) return all.error();
    std::vector<std::vector<int>> groups;
    if (so.split.twins_together) {
      groups = twin_groups(*all);
    } else {
      for (int r = 0; r < all->rows(); ++r) groups.push_back({r});
    }
    const int k = std::min<int>(so.folds, static_cast<int>(groups.size()));
    if (k < 2) return Error{"model selection: fewer than 2 rows"};
    sel.method = std::to_string(k) + "-fold cross-validation (" + std::to_string(all->rows()) + " rows)";
    std::mt19937_64 rng(so.split.val_seed * 7919 + 17);
    for (size_t i = groups.size() - 1; i > 0; --i)  // our own Fisher-Yates: the same folds on every platform
      std::swap(groups[i], groups[static_cast<size_t>(rng() % (i + 1))]);
    SplitOptions inner = so.split;
    const double tf = so.split.train_fraction / (so.split.train_fraction + so.split.val_fraction);
    inner.train_fraction = tf;
    inner.val_fraction = 1.0 - tf;
    for (int f = 0; f < k; ++f) {
      std::vector<int> held, rest;
      for (size_t g = 0; g < groups.size(); ++g)
        for (int r : groups[g]) (static_cast<int>(g % static_cast<size_t>(k)) == f ? held : rest).push_back(r);
      const SnapshotTable ht = all->select(held);
      inner.val_seed = so.split.val_seed + static_cast<std::uint64_t>(f);
      const Split sp = split_table(all->select(rest), inner);  // no test part: the fractions sum to 1
      for (size_t c = 0; c < sel.candidates.size(); ++c) {
        auto e = held_out_error(scheme, sp.train, sp.val, ht, sel.candidates[c].options);
        if (!e) return e.error();
        pools[c].add(*e);
      }
    }
    for (size_t c = 0; c < sel.candidates.size(); ++c)
      say("  candidate " + sel.candidates[c].name + ": " + std::to_string(pools[c].mean()) + " m cross-validated");
  }
  for (size_t c = 0; c < sel.candidates.size(); ++c) {
    sel.scores.push_back(pools[c].mean());
    if (sel.chosen < 0 || sel.scores[c] < sel.scores[static_cast<size_t>(sel.chosen)]) sel.chosen = static_cast<int>(c);
  }
  sel.final_options = sel.candidates[static_cast<size_t>(sel.chosen)].options;
  sel.final_options.progress = base.progress;
  sel.use_val_for_training = learns_from_validation(sel.final_options);
  const int final_rows = train.rows() + (sel.use_val_for_training ? val.rows() : 0);
  if (final_rows < so.ensemble_max_rows) sel.final_options.ensemble = so.ensemble;
  sel.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return sel;
}

std::string Selection::summary() const {
  if (chosen < 0) return "no selection";
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s x%d nets (%.3f m, %s)", candidates[static_cast<size_t>(chosen)].name.c_str(),
                final_options.ensemble, scores[static_cast<size_t>(chosen)], method.c_str());
  return buf;
}

std::string Selection::to_json() const {
  nlohmann::ordered_json j;
  if (chosen >= 0) {
    j["recipe"] = candidates[static_cast<size_t>(chosen)].name;
    j["score_m"] = scores[static_cast<size_t>(chosen)];
  }
  j["method"] = method;
  j["ensemble"] = final_options.ensemble;
  j["validation_rows_trained_on"] = use_val_for_training;
  nlohmann::ordered_json cs = nlohmann::ordered_json::array();
  for (size_t c = 0; c < candidates.size(); ++c) cs.push_back({{"name", candidates[c].name}, {"score_m", scores[c]}});
  j["candidates"] = cs;
  j["seconds"] = seconds;
  return j.dump();
}

}  // namespace fs::learn

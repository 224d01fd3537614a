#include "fs/learn/compare_app.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "fs/learn/atomic_file.h"
#include "fs/learn/delaunay_formation.h"
#include "fs/learn/formation_eval.h"
#include "fs/learn/formation_model.h"
#include "fs/learn/helios_import.h"
#include "fs/learn/knn_formation.h"
#include "fs/learn/model_select.h"

namespace fs::learn {
namespace {

namespace fsys = std::filesystem;
using OrderedJson = nlohmann::ordered_json;

struct Input {
  std::string name;
  SnapshotTable data;
  PairTable pairs = helios_pairs();
};

std::string stem(const std::string& path) {
  std::string n = fsys::path(path).filename().string();
  for (const char* ext : {".json.conf", ".conf", ".csv"})
    if (n.size() > std::string(ext).size() && n.ends_with(ext)) return n.substr(0, n.size() - std::string(ext).size());
  return n;
}

Result<Input> load_input(const std::string& path) {
  Input in;
  in.name = stem(path);
  if (path.ends_with(".conf")) {
    auto f = load_helios(path);
    if (!f) return f.error();
    in.data = std::move(f->samples);
    in.pairs = f->pairs();
    return in;
  }
  auto t = SnapshotTable::load_csv(path);
  if (!t) return t.error();
  in.data = std::move(*t);
  if (fsys::exists(path + ".roles.json")) {
    auto p = load_pairs(path + ".roles.json");
    if (!p) return p.error();
    in.pairs = *p;
  }
  return in;
}

Result<double> test_error(const FormationFunction& f, const SnapshotTable& test) {
  auto e = evaluate(f, test);
  if (!e) return e.error();
  return e->all.mean_error_m;
}

// kNN with k from {1, 2, 3, 5, 8, 13, 21, 34}: scored on the validation part when it is large enough,
// else by leave-one-out over train + validation; rebuilt on train + validation.
Result<KnnFormation> chosen_knn(const SnapshotTable& train, const SnapshotTable& val, int min_val_rows) {
  auto all = train.concat(val);
  if (!all) return all.error();
  std::vector<int> ks;
  for (int k : {1, 2, 3, 5, 8, 13, 21, 34})
    if (k < all->rows()) ks.push_back(k);
  int best_k = 1;
  double best = INFINITY;
  if (val.rows() >= min_val_rows) {
    for (int k : ks) {
      if (k > train.rows()) break;
      auto f = KnnFormation::create(train, k);
      if (!f) return f.error();
      auto e = test_error(*f, val);
      if (!e) return e.error();
      if (*e < best) best = *e, best_k = k;
    }
  } else {
    for (int k : ks) {
      double sum = 0;
      for (int r = 0; r < all->rows(); ++r) {
        std::vector<int> rest;
        for (int q = 0; q < all->rows(); ++q)
          if (q != r) rest.push_back(q);
        auto f = KnnFormation::create(all->select(rest), k);
        if (!f) return f.error();
        auto e = test_error(*f, all->select({r}));
        if (!e) return e.error();
        sum += *e;
      }
      if (sum < best) best = sum, best_k = k;
    }
  }
  return KnnFormation::create(*all, best_k);
}

struct Column {
  std::vector<double> v;
  std::string text() const {
    if (v.empty()) return "-";
    double m = 0, q = 0;
    for (double x : v) m += x;
    m /= static_cast<double>(v.size());
    for (double x : v) q += (x - m) * (x - m);
    const double sd = v.size() > 1 ? std::sqrt(q / static_cast<double>(v.size() - 1)) : 0.0;
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.3f ± %.3f", m, sd);
    return buf;
  }
  double mean() const {
    double m = 0;
    for (double x : v) m += x;
    return v.empty() ? 0.0 : m / static_cast<double>(v.size());
  }
};

}  // namespace

std::vector<std::string> helios_expert_files(const std::string& dir) {
  std::vector<std::string> out;
  for (const char* base : {"normal-formation", "offense-formation", "defense-formation", "goalie-formation",
                           "setplay-our-formation", "setplay-opp-formation", "kickin-our-formation",
                           "indirect-freekick-our-formation", "indirect-freekick-opp-formation"})
    for (const char* ext : {".json.conf", ".conf"}) {
      const fsys::path p = fsys::path(dir) / (std::string(base) + ext);
      if (fsys::exists(p)) {
        out.push_back(p.string());
        break;
      }
    }
  return out;
}

Status run_compare(CompareCommand& cmd) {
  const bool fixed = !cmd.train.empty();
  std::vector<std::string> files;
  if (fixed) {
    if (cmd.test.empty()) return Error{"compare: --train needs --test (and --val for early stopping)"};
    files.push_back(cmd.train);
  } else {
    if (auto st = cmd.split.validate(); !st) return st;
    std::vector<std::string> in = cmd.inputs;
    if (in.empty()) {
      const char* sd = std::getenv("FS_SHARED_DIR");
      in.push_back(std::string(sd ? sd : "/work/shared") + "/data/helios");
    }
    std::map<std::string, bool> seen;  // a stem already taken from an earlier directory
    for (const auto& p : in) {
      if (fsys::is_directory(p)) {
        for (const auto& f : helios_expert_files(p))
          if (!seen[stem(f)]) seen[stem(f)] = true, files.push_back(f);
      } else if (fsys::exists(p)) {
        files.push_back(p);
      } else {
        std::fprintf(stderr, "compare: skipped %s (not found)\n", p.c_str());
      }
    }
    if (files.empty()) {
      cmd.skipped = true;
      std::fprintf(stderr, "compare: skipped, no data file found\n");
      return ok_status();
    }
  }
  auto scheme = Scheme::load(cmd.scheme);
  if (!scheme) return scheme.error();
  const SelectOptions base_select;

  OrderedJson runs = OrderedJson::array();
  std::printf("| file | rows | default (auto) | paper recipe | Delaunay | kNN | default < Delaunay | auto CPU s | chosen |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  std::fflush(stdout);
  for (const auto& file : files) {
    auto in = load_input(file);
    if (!in) return in.error();
    Split fixed_split;
    if (fixed) {
      fixed_split.train = in->data;
      for (auto [path, dst] : {std::pair{cmd.val, &fixed_split.val}, std::pair{cmd.test, &fixed_split.test}}) {
        if (path.empty()) {
          *dst = SnapshotTable(in->data.columns());
          continue;
        }
        auto t = SnapshotTable::load_csv(path);
        if (!t) return t.error();
        *dst = std::move(*t);
      }
    }
    Column a, p, d, k;
    double cpu = 0;
    int wins = 0;
    std::map<std::string, int> chosen;
    for (std::uint64_t seed : cmd.seeds) {
      Split sp = fixed_split;
      if (!fixed) {
        SplitOptions so = cmd.split;
        so.test_seed = so.val_seed = seed;
        sp = split_table(in->data, so);
      }
      TrainOptions base;
      base.threads = cmd.threads;
      base.pairs = in->pairs;
      base.seed = seed;
      base.context = "compare";
      SelectOptions sel_opts = base_select;
      sel_opts.split = cmd.split;
      sel_opts.split.val_seed = seed;
      const std::clock_t c0 = std::clock();
      auto sel = select_model(*scheme, sp.train, sp.val, base, sel_opts);
      if (!sel) return Error{file + ": " + sel.error().message};
      auto tr = train_recipe(*scheme, sp.train, sp.val, sel->final_options);
      if (!tr) return Error{file + ": " + tr.error().message};
      cpu += static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
      auto model = FormationModel::create(tr->weights);
      if (!model) return model.error();
      auto pt = train_recipe(*scheme, sp.train, sp.val, paper_recipe(base));
      if (!pt) return Error{file + ": " + pt.error().message};
      auto pm = FormationModel::create(pt->weights);
      if (!pm) return pm.error();
      auto tv = sp.train.concat(sp.val);
      if (!tv) return tv.error();
      auto dl = DelaunayFormation::create(*tv);
      if (!dl) return Error{file + ": " + dl.error().message};
      auto kn = chosen_knn(sp.train, sp.val, base_select.min_val_rows);
      if (!kn) return Error{file + ": " + kn.error().message};
      auto ea = test_error(*model, sp.test), ep = test_error(*pm, sp.test), ed = test_error(*dl, sp.test),
           ek = test_error(*kn, sp.test);
      for (auto* e : {&ea, &ep, &ed, &ek})
        if (!*e) return e->error();
      a.v.push_back(*ea);
      p.v.push_back(*ep);
      d.v.push_back(*ed);
      k.v.push_back(*ek);
      wins += *ea < *ed ? 1 : 0;
      const std::string recipe = sel->candidates[static_cast<size_t>(sel->chosen)].name;
      ++chosen[recipe + " x" + std::to_string(sel->final_options.ensemble)];
      runs.push_back({{"file", file}, {"seed", seed}, {"train_rows", sp.train.rows()}, {"val_rows", sp.val.rows()},
                      {"test_rows", sp.test.rows()}, {"auto_m", *ea}, {"paper_m", *ep}, {"delaunay_m", *ed},
                      {"knn_m", *ek}, {"knn_k", kn->k()}, {"selection", OrderedJson::parse(sel->to_json())}});
      if (!cmd.quiet)
        std::fprintf(stderr, "%s seed %llu: auto %.3f (%s), paper %.3f, Delaunay %.3f, kNN %.3f (k %d)\n", in->name.c_str(),
                     static_cast<unsigned long long>(seed), *ea, recipe.c_str(), *ep, *ed, *ek, kn->k());
    }
    std::string ch;
    for (const auto& [name, n] : chosen) ch += (ch.empty() ? "" : ", ") + name + (n > 1 ? " (" + std::to_string(n) + ")" : "");
    std::printf("| %s | %d | %s | %s | %s | %s | %d/%zu | %.1f | %s |\n", in->name.c_str(), in->data.rows(), a.text().c_str(),
                p.text().c_str(), d.text().c_str(), k.text().c_str(), wins, cmd.seeds.size(),
                cpu / static_cast<double>(cmd.seeds.size()), ch.c_str());
    std::fflush(stdout);
  }
  if (!cmd.report.empty()) return write_file_atomic(cmd.report, runs.dump(2) + "\n");
  return ok_status();
}

}  // namespace fs::learn

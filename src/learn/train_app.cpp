#include "fs/learn/train_app.h"

#include <chrono>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <nlohmann/json.hpp>

#include "fs/learn/atomic_file.h"
#include "fs/learn/delaunay_formation.h"
#include "fs/learn/formation_model.h"
#include "fs/learn/helios_import.h"

namespace fs::learn {
namespace {

using OrderedJson = nlohmann::ordered_json;

OrderedJson stats_json(const ErrorStats& s) { return OrderedJson::parse(to_json(s)); }

void print_row(const char* part, const char* what, const ErrorStats& s) {
  std::printf("  %-5s %-16s samples %4d  mean %.3f m  std %.3f m  max %.3f m  sse %.1f\n", part, what, s.samples,
              s.mean_error_m, s.std_m, s.max_error_m, s.sse);
}

Result<SnapshotTable> load_for(const std::string& path, const std::string& context) {
  auto t = SnapshotTable::load_csv(path);
  if (!t) return t.error();
  if (!context.empty() && !t->contexts().empty()) return t->with_context(context);
  return t;
}

}  // namespace

ErrorStats merge(const ErrorStats& a, const ErrorStats& b) {
  ErrorStats m;
  m.samples = a.samples + b.samples;
  m.pairs = a.pairs + b.pairs;
  if (m.pairs == 0) return m;
  const double sa = a.mean_error_m * a.pairs, sb = b.mean_error_m * b.pairs;
  const double qa = (a.std_m * a.std_m + a.mean_error_m * a.mean_error_m) * a.pairs;
  const double qb = (b.std_m * b.std_m + b.mean_error_m * b.mean_error_m) * b.pairs;
  m.mean_error_m = (sa + sb) / m.pairs;
  m.std_m = std::sqrt(std::max(0.0, (qa + qb) / m.pairs - m.mean_error_m * m.mean_error_m));
  m.max_error_m = m.samples ? (a.max_error_m * a.samples + b.max_error_m * b.samples) / m.samples : 0.0;
  m.sse = a.sse + b.sse;
  return m;
}

Result<LooResult> leave_one_out(const Scheme& scheme, const SnapshotTable& data, int n, const TrainOptions& options,
                                const SplitOptions& split) {
  LooResult r;
  TrainOptions o = options;
  o.progress = nullptr;
  const double vf = split.val_fraction / (split.train_fraction + split.val_fraction);
  // Leave out each row together with its mirror twin (when split.twins_together) and predict both: a
  // leave-one-out where no sample's mirror image is seen while learning it.
  std::vector<std::vector<int>> groups;
  if (split.twins_together) {
    groups = twin_groups(data);
  } else {
    for (int r = 0; r < data.rows(); ++r) groups.push_back({r});
  }
  int done = 0;
  for (size_t g = 0; g < groups.size() && done < n; ++g) {
    std::vector<int> rest, held;
    for (int r : groups[g])
      if (done < n) {
        held.push_back(r);
        ++done;
      }
    for (int k = 0; k < data.rows(); ++k)
      if (std::find(groups[g].begin(), groups[g].end(), k) == groups[g].end()) rest.push_back(k);
    const SnapshotTable others = data.select(rest), one = data.select(held);
    SplitOptions so = split;
    so.train_fraction = 1.0 - vf;
    so.val_fraction = vf;
    so.val_seed = split.val_seed + g;
    Split sp = split_table(others, so);  // test part is empty: fractions sum to 1
    if (options.lm.bayesian && options.lm.max_fail == 0) {  // no early stopping: learn from every row
      sp.train = others;
      sp.val = SnapshotTable(others.columns());
    }
    auto tr = train_formation(scheme, sp.train, sp.val, o);
    if (!tr) return tr.error();
    auto model = FormationModel::create(tr->weights);
    if (!model) return model.error();
    auto en = evaluate(*model, one);
    if (!en) return en.error();
    r.nets = merge(r.nets, en->all);
    auto dl = DelaunayFormation::create(others);
    if (!dl) return dl.error();
    r.delaunay = merge(r.delaunay, evaluate(*dl, one)->all);
    auto both = others.concat(mirror_table(others, o.pairs));
    auto dm = DelaunayFormation::create(*both);
    if (!dm) return dm.error();
    r.delaunay_mirror = merge(r.delaunay_mirror, evaluate(*dm, one)->all);
    if (options.progress && (g + 1) % 10 == 0)
      options.progress("loo " + std::to_string(done) + "/" + std::to_string(n) + ": nets " +
                       std::to_string(r.nets.mean_error_m) + " m, delaunay " + std::to_string(r.delaunay.mean_error_m) + " m");
  }
  return r;
}

Status run_train(TrainCommand cmd) {
  const auto t0 = std::chrono::steady_clock::now();
  auto data = load_for(cmd.data, cmd.context);
  if (!data) return data.error();
  if (!data->has_standard_columns()) return Error{cmd.data + ": needs columns ball_x, ball_y, p1_x .. p11_y"};
  Split sp;
  if (!cmd.val.empty() || !cmd.test.empty()) {
    sp.train = *data;
    sp.val = SnapshotTable(data->columns());
    sp.test = SnapshotTable(data->columns());
    if (!cmd.val.empty()) {
      auto v = load_for(cmd.val, cmd.context);
      if (!v) return v.error();
      sp.val = std::move(*v);
    }
    if (!cmd.test.empty()) {
      auto t = load_for(cmd.test, cmd.context);
      if (!t) return t.error();
      sp.test = std::move(*t);
    }
    for (const SnapshotTable* t : {&sp.val, &sp.test})
      if (t->rows() > 0 && t->columns() != data->columns()) return Error{"--val/--test files must have the same columns as --data"};
  } else {
    if (auto st = cmd.split.validate(); !st) return st;
    sp = split_table(*data, cmd.split);
  }
  auto scheme = Scheme::load(cmd.scheme);
  if (!scheme) return scheme.error();
  // The importer's roles file beside the data gives the mirror pairs the auto recipe may use.
  if (cmd.recipe == "auto" && cmd.pairs.empty() && std::filesystem::exists(cmd.data + ".roles.json"))
    cmd.pairs = cmd.data + ".roles.json";
  if (!cmd.pairs.empty()) {
    auto p = load_pairs(cmd.pairs);
    if (!p) return p.error();
    cmd.options.pairs = *p;
  }
  if (cmd.context.empty()) cmd.context = scheme->context().empty() ? "default" : scheme->context();
  cmd.options.context = cmd.context;
  if (!cmd.quiet) cmd.options.progress = [](const std::string& s) { std::printf("%s\n", s.c_str()); std::fflush(stdout); };

  std::optional<Selection> sel;
  if (cmd.recipe == "auto") {
    std::printf("choosing the recipe on held-out rows...\n");
    cmd.select.split = cmd.split;
    auto s = select_model(*scheme, sp.train, sp.val, cmd.options, cmd.select);
    if (!s) return s.error();
    sel = std::move(*s);
    cmd.options = sel->final_options;
    std::printf("recipe: %s\n", sel->summary().c_str());
  } else if (cmd.recipe != "paper") {
    return Error{"unknown recipe '" + cmd.recipe + "' (expected auto or paper)"};
  }
  if (learns_from_validation(cmd.options) && sp.val.rows() > 0) {
    // Bayesian regularisation without early stopping (as trainbr): the validation rows join the training.
    auto all = sp.train.concat(sp.val);
    if (!all) return all.error();
    sp.train = std::move(*all);
    sp.val = SnapshotTable(sp.train.columns());
  }
  std::printf("scheme '%s', context '%s': learning order", scheme->name().c_str(), cmd.context.c_str());
  for (int u : scheme->order()) std::printf(" %d", u);
  std::printf("\nrows: train %d, validation %d, test %d; net %d-%d-2 %s; update %s%s\n", sp.train.rows(), sp.val.rows(),
              sp.test.rows(), 2, cmd.options.hidden, to_string(cmd.options.activation).c_str(),
              cmd.options.update ? "on" : "off", cmd.options.mirror ? ", mirror" : "");
  auto tr = train_formation(*scheme, sp.train, sp.val, cmd.options);
  if (!tr) return tr.error();
  {
    auto meta = nlohmann::json::parse(tr->weights.meta_json);
    meta["recipe"] = cmd.recipe;
    if (sel) meta["selection"] = nlohmann::json::parse(sel->to_json());
    tr->weights.meta_json = meta.dump();
  }
  auto model = FormationModel::create(tr->weights);
  if (!model) return model.error();
  auto tv = sp.val.rows() > 0 ? sp.train.concat(sp.val) : Result<SnapshotTable>(sp.train);
  if (!tv) return tv.error();
  auto dl = DelaunayFormation::create(*tv);
  if (!dl) return dl.error();

  // The Delaunay baseline gets the samples the nets saw (train + validation); with --mirror also their mirrors.
  std::optional<DelaunayFormation> dlm;
  if (cmd.options.mirror) {
    auto both = tv->concat(mirror_table(*tv, cmd.options.pairs));
    auto d = DelaunayFormation::create(*both);
    if (!d) return d.error();
    dlm = std::move(*d);
  }

  OrderedJson rep;
  OrderedJson del_part, delm_part;
  std::printf("errors (nets | Delaunay of the train+validation samples%s):\n", dlm ? " | Delaunay + mirrored samples" : "");
  const std::pair<const char*, const SnapshotTable*> parts[] = {{"train", &sp.train}, {"val", &sp.val}, {"test", &sp.test}};
  for (auto [name, tab] : parts) {
    if (tab->rows() == 0) {
      rep[name] = nullptr;
      del_part[name] = nullptr;
      continue;
    }
    auto n = evaluate(*model, *tab);
    if (!n) return n.error();
    auto d = evaluate(*dl, *tab);
    if (!d) return d.error();
    rep[name] = stats_json(n->all);
    del_part[name] = stats_json(d->all);
    print_row(name, "nets", n->all);
    print_row(name, "delaunay", d->all);
    if (dlm) {
      auto m = evaluate(*dlm, *tab);
      delm_part[name] = stats_json(m->all);
      print_row(name, "delaunay+mirror", m->all);
    }
  }
  rep["delaunay"] = del_part;
  if (dlm) rep["delaunay_mirror"] = delm_part;

  OrderedJson agents = OrderedJson::array();
  Result<EvalResult> test_eval = sp.test.rows() > 0 ? evaluate(*model, sp.test) : Result<EvalResult>(EvalResult{});
  Result<EvalResult> train_eval = evaluate(*model, sp.train);
  for (const AgentReport& a : tr->agents) {
    OrderedJson ja;
    ja["agent"] = a.unum;
    ja["level"] = a.level;
    OrderedJson from = OrderedJson::array();
    for (const auto& s : scheme->sources(a.unum)) from.push_back(s.to_string());
    ja["from"] = from;
    ja["train_rows"] = a.train_rows;
    ja["val_rows"] = a.val_rows;
    ja["dropped_rows"] = a.dropped_rows;
    ja["train_mean_error_m"] = train_eval->agents[a.unum - 1].mean_error_m;
    if (sp.test.rows() > 0) ja["test_mean_error_m"] = test_eval->agents[a.unum - 1].mean_error_m;
    OrderedJson nets = OrderedJson::array();
    for (const LmSummary& s : a.nets) {
      OrderedJson jn;
      jn["epochs"] = s.epochs;
      jn["stop"] = to_string(s.status);
      jn["message"] = s.message;
      jn["train_mse_scaled"] = s.final_mse;
      jn["val_mse_scaled"] = s.best_val_mse;
      if (cmd.options.lm.bayesian || cmd.options.lm.weight_decay > 0) {
        jn["lambda"] = s.lambda;
        jn["effective_params"] = s.effective_params;
      }
      nets.push_back(jn);
    }
    ja["nets"] = nets;
    ja["seconds"] = a.seconds;
    agents.push_back(ja);
  }
  rep["agents"] = agents;
  rep["order"] = scheme->order();
  rep["scheme"] = scheme->name();
  rep["context"] = cmd.context;
  rep["train_seconds"] = tr->seconds;
  rep["recipe"] = cmd.recipe;
  if (sel) rep["selection"] = OrderedJson::parse(sel->to_json());

  if (cmd.loo > 0) {
    std::printf("leave-one-out over %d rows...\n", std::min(cmd.loo, data->rows()));
    auto loo = leave_one_out(*scheme, *data, cmd.loo, cmd.options, cmd.split);
    if (!loo) return loo.error();
    print_row("loo", "nets", loo->nets);
    print_row("loo", "delaunay", loo->delaunay);
    print_row("loo", "delaunay+mirror", loo->delaunay_mirror);
    rep["loo"] = {{"nets", stats_json(loo->nets)}, {"delaunay", stats_json(loo->delaunay)},
                  {"delaunay_mirror", stats_json(loo->delaunay_mirror)}};
  }

  if (auto st = tr->weights.save(cmd.out); !st) return st;
  std::printf("weights: %s\n", cmd.out.c_str());
  rep["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!cmd.report.empty()) {
    if (auto st = write_file_atomic(cmd.report, rep.dump(2) + "\n"); !st) return st;
    std::printf("report: %s\n", cmd.report.c_str());
  }
  return ok_status();
}

Status run_eval(const EvalCommand& cmd) {
  auto model = FormationModel::load(cmd.weights);
  if (!model) return model.error();
  auto data = SnapshotTable::load_csv(cmd.data);
  if (!data) return data.error();
  auto eval_fn = cmd.match_roles ? evaluate_matched : evaluate;
  auto n = eval_fn(*model, *data);
  if (!n) return n.error();
  OrderedJson rep;
  rep["data"] = cmd.data;
  rep["match_roles"] = cmd.match_roles;
  rep["weights"] = cmd.weights;
  rep["context"] = model->context();
  rep["test"] = stats_json(n->all);
  print_row("data", "nets", n->all);
  if (!cmd.delaunay_from.empty()) {
    auto src = SnapshotTable::load_csv(cmd.delaunay_from);
    if (!src) return src.error();
    auto dl = DelaunayFormation::create(*src);
    if (!dl) return dl.error();
    auto d = eval_fn(*dl, *data);
    if (!d) return d.error();
    rep["delaunay"] = {{"test", stats_json(d->all)}};
    print_row("data", "delaunay", d->all);
  }
  OrderedJson agents = OrderedJson::array();
  for (int u = 1; u <= kNumAgents && !cmd.match_roles; ++u)  // matched: a role has no fixed counterpart
    agents.push_back({{"agent", u}, {"mean_error_m", n->agents[u - 1].mean_error_m}, {"samples", n->agents[u - 1].samples}});
  rep["agents"] = agents;
  rep["order"] = model->order();
  rep["skipped_rows"] = n->skipped_rows;
  if (!cmd.report.empty()) return write_file_atomic(cmd.report, rep.dump(2) + "\n");
  return ok_status();
}

Status run_import(const std::string& conf, const std::string& out_csv) {
  auto f = load_helios(conf);
  if (!f) return f.error();
  // Both outputs are built first and written atomically, the CSV last: an error leaves no CSV.
  const std::string roles_path = out_csv + ".roles.json";
  if (auto st = write_file_atomic(roles_path, f->roles_json(conf)); !st) return st;
  if (auto st = f->samples.save_csv(out_csv); !st) return st;
  std::printf("%s: %s format, method %s, %d samples -> %s (roles: %s)\n", conf.c_str(), f->format.c_str(),
              f->method.c_str(), f->samples.rows(), out_csv.c_str(), roles_path.c_str());
  return ok_status();
}
}  // namespace fs::learn

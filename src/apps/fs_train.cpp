// fs_train: offline trainer of the learned formation (paper §4, §6.1). Thin main: options and errors here,
// the work in fs_learn. Subcommands: train, eval, compare, import, import-rcg, scheme.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "fs/learn/atomic_file.h"
#include "fs/learn/compare_app.h"
#include "fs/learn/rcg_import.h"
#include "fs/learn/train_app.h"

int main(int argc, char** argv) {
  using namespace fs::learn;
  CLI::App app{"fs_train: learn formation nets from expert snapshots (Levenberg-Marquardt, modular scheme)"};
  app.require_subcommand(1);

  TrainCommand tc;
  auto* train = app.add_subcommand("train", "train one context's nets; writes weights and a report");
  train->add_option("--data", tc.data, "snapshot CSV (split 70/10/20 unless --val/--test are given)")->required();
  train->add_option("--val", tc.val, "explicit validation CSV");
  train->add_option("--test", tc.test, "explicit test CSV");
  train->add_option("--scheme", tc.scheme, "scheme JSON file or built-in name (ball, ball_teammates, modular, modular_direct); default: ball");
  train->add_option("--out", tc.out, "weight file to write")->required();
  train->add_option("--report", tc.report, "report JSON to write");
  train->add_option("--context", tc.context, "context name stored in the weights; selects rows of a 'context' column when present");
  train->add_option("--recipe", tc.recipe,
                    "auto: choose hidden size and regularisation on held-out rows (default); paper: the paper's "
                    "2-36-2 trainlm with early stopping, changed only by the options given")
      ->check(CLI::IsMember({"auto", "paper"}));
  train->add_option("--hidden", tc.options.hidden, "hidden units")->capture_default_str();
  std::string act = "tanh";
  train->add_option("--activation", act, "hidden units: tanh or logistic")->capture_default_str();
  train->add_option("--seed", tc.options.seed, "weight-initialisation seed")->capture_default_str();
  train->add_option("--test-seed", tc.split.test_seed, "seed fixing the test part")->capture_default_str();
  train->add_option("--val-seed", tc.split.val_seed, "seed of the train/validation shuffle")->capture_default_str();
  bool random_split = false;
  train->add_flag("--random-split", random_split, "plain random split (default keeps mirror twins in one part)");
  bool no_update = false;
  train->add_flag("--no-update", no_update, "do not replace leaders' columns by their estimates");
  train->add_option("--epochs", tc.options.lm.max_epochs, "maximum LM epochs")->capture_default_str();
  train->add_option("--max-fail", tc.options.lm.max_fail, "validation failures before stopping (0 = off)")->capture_default_str();
  train->add_option("--restarts", tc.options.restarts, "nets per ensemble member, best on validation kept")->capture_default_str();
  train->add_option("--ensemble", tc.options.ensemble, "nets averaged per agent")->capture_default_str();
  train->add_flag("--mirror", tc.options.mirror, "augment with mirrored samples (pairs from --pairs or HELIOS')");
  train->add_option("--pairs", tc.pairs, "roles side file (from 'import') giving the mirror pairs");
  train->add_option("--weight-decay", tc.options.lm.weight_decay, "lambda in SSE + lambda |w|^2")->capture_default_str();
  train->add_flag("--bayesian", tc.options.lm.bayesian, "Bayesian regularisation (trainbr-style evidence update)");
  train->add_option("-j,--threads", tc.options.threads, "worker threads")->capture_default_str();
  train->add_option("--loo", tc.loo, "also report leave-one-out errors over the whole data (0 = off, N = first N rows)");
  train->add_flag("-q,--quiet", tc.quiet, "no progress lines");

  EvalCommand ec;
  auto* eval = app.add_subcommand("eval", "evaluate weights (and the Delaunay baseline) on a data file");
  eval->add_option("--weights", ec.weights, "weight file")->required();
  eval->add_option("--data", ec.data, "snapshot CSV")->required();
  eval->add_option("--report", ec.report, "report JSON to write");
  eval->add_option("--delaunay-from", ec.delaunay_from, "build the Delaunay baseline from this CSV (its samples)");
  eval->add_flag("--match-roles", ec.match_roles, "pair the field players by least total distance in each row "
                                                  "(formations whose role numbers differ)");

  CompareCommand cc;
  std::string seeds = "5";
  bool cmp_random = false;
  auto* cmp = app.add_subcommand("compare", "table: default recipe vs paper recipe, Delaunay and kNN over seeded splits");
  cmp->add_option("INPUTS", cc.inputs, "HELIOS .conf files, snapshot CSVs or directories of HELIOS' expert files "
                                      "(default $FS_SHARED_DIR/data/helios; exit 77 when none exists)");
  cmp->add_option("--train", cc.train, "a fixed split: training CSV (with --val, --test)");
  cmp->add_option("--val", cc.val, "validation CSV of the fixed split");
  cmp->add_option("--test", cc.test, "test CSV of the fixed split");
  cmp->add_option("--seeds", seeds, "N (seeds 1..N) or a comma-separated list")->capture_default_str();
  cmp->add_flag("--random-split", cmp_random, "plain random split (default keeps mirror twins in one part)");
  cmp->add_option("--scheme", cc.scheme, "scheme file or built-in name")->capture_default_str();
  cmp->add_option("-j,--threads", cc.threads, "worker threads")->capture_default_str();
  cmp->add_option("--report", cc.report, "JSON of every run");
  cmp->add_flag("-q,--quiet", cc.quiet, "no line per run");

  std::string in_conf, out_csv;
  auto* imp = app.add_subcommand("import", "convert a HELIOS/fedit formation file to snapshot CSV (+ .roles.json)");
  imp->add_option("FILE", in_conf, "formation file (.conf: JSON, CSV 2021, v1/v2/v3 text, Static)")->required();
  imp->add_option("OUT", out_csv, "snapshot CSV to write (roles go to OUT.roles.json)")->required();

  std::string rcg_in, rcg_out, rcg_modes = "play_on";
  RcgImportOptions ro;
  bool no_mirror = false, rcg_quiet = false;
  auto* rimp = app.add_subcommand("import-rcg", "snapshots (ball + one team's 11 players) from an rcssserver game log");
  rimp->add_option("GAME", rcg_in, "game log (.rcg text ULG4-6, gzip'd or not)")->required();
  rimp->add_option("OUT", rcg_out, "snapshot CSV to write")->required();
  rimp->add_option("--side", ro.team, "team: l, r or its name in the log")->capture_default_str();
  rimp->add_option("--playmode", rcg_modes, "comma-separated play modes whose cycles are kept (rcssserver names)")->capture_default_str();
  rimp->add_option("--every", ro.every, "keep every N-th matching cycle")->capture_default_str();
  rimp->add_flag("--no-mirror", no_mirror, "keep a right-side team in the global frame (default: rotate 180 deg to attack +x)");
  rimp->add_flag("-q,--quiet", rcg_quiet, "no summary line");

  std::string scheme_name;
  auto* sch = app.add_subcommand("scheme", "validate a scheme (file or built-in name); print it and its learning order");
  sch->add_option("SCHEME", scheme_name, "file or built-in name")->required();

  CLI11_PARSE(app, argc, argv);
  try {
    fs::Status st = fs::ok_status();
    if (*train) {
      auto a = activation_from_string(act);
      if (!a) throw std::runtime_error(a.error().message);
      tc.options.activation = *a;
      tc.options.update = !no_update;
      tc.split.twins_together = !random_split;
      // A model option chooses the recipe by hand: the paper's with that change (as before --recipe existed).
      int given = 0;
      for (const char* o : {"--hidden", "--activation", "--no-update", "--epochs", "--max-fail", "--restarts",
                            "--ensemble", "--mirror", "--weight-decay", "--bayesian"})
        given += static_cast<int>(train->count(o));
      if (given > 0 && train->count("--recipe") == 0) tc.recipe = "paper";
      if (given > 0 && tc.recipe == "auto")
        throw std::runtime_error("--recipe auto chooses the model options itself: drop them or use --recipe paper");
      st = run_train(tc);
    } else if (*cmp) {
      cc.seeds.clear();
      if (seeds.find(',') == std::string::npos) {
        const int n = std::stoi(seeds);
        if (n < 1) throw std::runtime_error("--seeds: expected N >= 1 or a list");
        for (int k = 1; k <= n; ++k) cc.seeds.push_back(static_cast<std::uint64_t>(k));
      } else {
        for (size_t b = 0, e; b < seeds.size(); b = e + 1) {
          e = seeds.find(',', b);
          if (e == std::string::npos) e = seeds.size();
          cc.seeds.push_back(std::stoull(seeds.substr(b, e - b)));
        }
      }
      cc.split.twins_together = !cmp_random;
      st = run_compare(cc);
      if (st && cc.skipped) return kCompareSkipped;
    } else if (*eval) {
      st = run_eval(ec);
    } else if (*imp) {
      st = run_import(in_conf, out_csv);
    } else if (*rimp) {
      auto modes = parse_play_modes(rcg_modes);
      if (!modes) throw std::runtime_error(modes.error().message);
      ro.play_modes = *modes;
      ro.mirror = !no_mirror;
      st = run_import_rcg(rcg_in, rcg_out, ro, rcg_quiet);
    } else if (*sch) {
      auto s = fs::learn::Scheme::load(scheme_name);
      if (!s) throw std::runtime_error(s.error().message);
      std::cout << s->to_json();
      std::cout << "learning order:";
      for (int u : s->order()) std::cout << ' ' << u;
      std::cout << '\n';
    }
    if (!st) {
      std::fprintf(stderr, "fs_train: error: %s\n", st.error().message.c_str());
      return 1;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fs_train: error: %s\n", e.what());
    return 1;
  }
  return 0;
}

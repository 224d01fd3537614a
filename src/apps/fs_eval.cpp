// fs_eval: the paper's experiments, one subcommand each (or `all`), writing CSV + PNG + Markdown.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "fs/eval/eval_app.h"

int main(int argc, char** argv) {
  CLI::App app{"fs_eval: the paper's experiments (Fig. 7-10, Table 1, data-set update, observation, data quality)"};
  fs::eval::EvalOptions o;
  std::string name;
  bool quick = false, check = false, quiet = false;
  app.add_option("experiment", name, "all | fig7 | hidden | samples | noise | smooth | update | observe | quality")
      ->required();
  app.add_option("--out", o.out_dir, "output directory (CSV, PNG, <name>.md)")->capture_default_str();
  app.add_option("--data", o.data,
                 "expert snapshot CSV (default: formations/data/normal.csv, else shared normal-955.csv, else an "
                 "SBSP dump)");
  app.add_option("--expert", o.expert, "expert snapshot CSV for `quality` (default: normal_expert.csv beside "
                                        "the data, else the data)");
  app.add_option("--novice", o.novice, "novice snapshot CSV for `quality` (default: normal_novice.csv beside the "
                                        "data, else the expert data + placement noise)");
  app.add_option("--seed", o.seed, "master seed")->capture_default_str();
  app.add_option("--seeds", o.seeds, "training seeds averaged")->capture_default_str();
  app.add_option("--hidden", o.hidden, "hidden units where not varied")->capture_default_str();
  app.add_option("--epochs", o.max_epochs, "maximum LM epochs")->capture_default_str();
  app.add_option("-j,--threads", o.threads, "training threads")->capture_default_str();
  app.add_flag("--quick", quick, "tiny sizes (seconds): 1 seed, 8 hidden, 30 epochs, fewer points");
  app.add_flag("--check", check, "exit 3 when a figure falls outside its sane range (see checks.txt)");
  app.add_flag("-q,--quiet", quiet, "no progress lines");
  CLI11_PARSE(app, argc, argv);
  try {
    if (quick) {
      const auto keep = o;
      o = fs::eval::quick_options(o);
      o.out_dir = keep.out_dir;
    }
    if (!quiet)
      o.progress = [](const std::string& s) {
        std::fprintf(stderr, "fs_eval: %s\n", s.c_str());
        std::fflush(stderr);
      };
    auto r = fs::eval::run_experiments(name, o);
    if (!r) {
      std::fprintf(stderr, "fs_eval: error: %s\n", r.error().to_string().c_str());
      return 1;
    }
    int failed = 0;
    for (const auto& rep : *r)
      for (const auto& c : rep.failed_checks) {
        std::fprintf(stderr, "fs_eval: CHECK FAILED: %s\n", c.c_str());
        ++failed;
      }
    std::printf("fs_eval: %zu experiment(s) written to %s, %d failed check(s)\n", r->size(), o.out_dir.c_str(), failed);
    return check && failed ? 3 : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fs_eval: error: %s\n", e.what());
    return 1;
  }
}

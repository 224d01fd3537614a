#include "fs/eval/eval_app.h"

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "fs/eval/error_experiments.h"
#include "fs/eval/motion_experiments.h"

namespace fs::eval {

const std::vector<std::string>& experiment_names() {
  static const std::vector<std::string> names{"fig7", "hidden", "samples", "noise", "smooth", "update", "observe", "quality"};
  return names;
}

EvalOptions quick_options(EvalOptions o) {
  o.quick = true;
  o.seeds = 1;
  o.hidden = 8;
  o.max_epochs = 30;
  return o;
}

namespace {
Result<ExperimentReport> run_one(const std::string& name, const EvalOptions& o, const ExperimentData& d) {
  if (name == "fig7") return run_fig7(o, d);
  if (name == "hidden") return run_hidden(o, d);
  if (name == "samples") return run_samples(o, d);
  if (name == "noise") return run_noise(o, d);
  if (name == "smooth") return run_smooth(o, d);
  if (name == "update") return run_update(o, d);
  if (name == "observe") return run_observe(o);
  if (name == "quality") return run_quality(o, d);
  return Error{"unknown experiment '" + name + "' (known: all, fig7, hidden, samples, noise, smooth, update, observe, quality)"};
}
}  // namespace

Result<std::vector<ExperimentReport>> run_experiments(const std::string& name, const EvalOptions& o) {
  if (auto st = o.validate(); !st) return st.error();
  const auto& names = experiment_names();
  if (name != "all" && std::find(names.begin(), names.end(), name) == names.end())
    return Error{"unknown experiment '" + name + "' (known: all, fig7, hidden, samples, noise, smooth, update, observe, quality)"};
  std::error_code ec;
  std::filesystem::create_directories(o.out_dir, ec);
  if (ec) return Error{o.out_dir + ": cannot create the output directory: " + ec.message()};
  auto d = load_experiment_data(o.data, o.seed);
  if (!d) return d.error();
  if (o.progress)
    o.progress("data: " + d->source + " (" + std::to_string(d->all.rows()) + " rows; train " +
               std::to_string(d->split.train.rows()) + ", validation " + std::to_string(d->split.val.rows()) +
               ", test " + std::to_string(d->split.test.rows()) + ")");
  std::vector<ExperimentReport> reports;
  const std::vector<std::string> todo = name == "all" ? names : std::vector<std::string>{name};
  for (const auto& n : todo) {
    if (o.progress) o.progress("== " + n);
    auto r = run_one(n, o, *d);
    if (!r) return Error{n + ": " + r.error().to_string()};
    char secs[64];
    std::snprintf(secs, sizeof secs, "\n(%s: %.1f s)\n", n.c_str(), r->seconds);
    r->markdown += secs;
    if (auto st = write_text((std::filesystem::path(o.out_dir) / (n + ".md")).string(), r->markdown); !st) return st.error();
    if (o.progress) {
      char b[96];
      std::snprintf(b, sizeof b, "%s done in %.1f s, %zu failed checks", n.c_str(), r->seconds, r->failed_checks.size());
      o.progress(b);
    }
    reports.push_back(std::move(*r));
  }
  const auto checks_path = (std::filesystem::path(o.out_dir) / "checks.txt").string();
  if (name != "all") {
    // One experiment rerun: replace its lines in checks.txt, keep the other experiments' (tools/experiments.sh
    // SKIP_RUN=1 then reassembles README.md from the files).
    std::string kept;
    if (std::ifstream in(checks_path); in) {
      for (std::string line; std::getline(in, line);)
        if (line.rfind(name + ": ", 0) != 0) kept += line + "\n";
    }
    for (const auto& c : reports.front().failed_checks) kept += c + "\n";
    if (auto st = write_text(checks_path, kept); !st) return st.error();
  }
  if (name == "all") {
    std::string summary = "Data: `" + d->source + "` (" + std::to_string(d->all.rows()) + " snapshots; train " +
                          std::to_string(d->split.train.rows()) + ", validation " + std::to_string(d->split.val.rows()) +
                          ", test " + std::to_string(d->split.test.rows()) + "). Seeds averaged: " +
                          std::to_string(o.seeds) + ", hidden units (where fixed): " + std::to_string(o.hidden) +
                          ", LM epochs <= " + std::to_string(o.max_epochs) + ", early stopping after 6 validation "
                          "failures" + (o.quick ? ", QUICK sizes" : "") + ".\n\n";
    std::string checks;
    for (const auto& r : reports) {
      summary += r.markdown + "\n";
      for (const auto& c : r.failed_checks) checks += c + "\n";
    }
    if (auto st = write_text((std::filesystem::path(o.out_dir) / "summary.md").string(), summary); !st) return st.error();
    if (auto st = write_text(checks_path, checks); !st) return st.error();
  }
  return reports;
}

}  // namespace fs::eval

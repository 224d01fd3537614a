#include "fs/eval/experiment_setup.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numeric>
#include <sstream>

#include "fs/agent/sbsp_dump.h"
#include "fs/learn/atomic_file.h"

namespace fs::eval {

std::string EvalOptions::out_path(const std::string& file) const {
  return (std::filesystem::path(out_dir) / file).string();
}

void EvalOptions::say(const std::string& line) const {
  if (progress) progress(line);
}

Status EvalOptions::validate() const {
  if (out_dir.empty()) return Error{"EvalOptions.out_dir: must not be empty"};
  if (seeds < 1) return Error{"EvalOptions.seeds = " + std::to_string(seeds) + ": must be >= 1"};
  if (hidden < 1) return Error{"EvalOptions.hidden = " + std::to_string(hidden) + ": must be >= 1"};
  if (max_epochs < 1) return Error{"EvalOptions.max_epochs = " + std::to_string(max_epochs) + ": must be >= 1"};
  if (threads < 1) return Error{"EvalOptions.threads = " + std::to_string(threads) + ": must be >= 1"};
  return ok_status();
}

std::vector<std::string> default_data_candidates() {
  std::vector<std::string> c{"formations/data/normal.csv"};
  if (const char* s = std::getenv("FS_SHARED_DIR"); s && *s) c.push_back(std::string(s) + "/data/bench/normal-955.csv");
  c.push_back("/work/shared/data/bench/normal-955.csv");
  return c;
}

std::string sibling_file(const std::string& source, const std::string& name) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(source, ec)) return "";
  const auto p = std::filesystem::path(source).parent_path() / name;
  return std::filesystem::is_regular_file(p, ec) ? p.string() : "";
}

Result<learn::SnapshotTable> sbsp_table(int rows, std::uint64_t seed) {
  std::ostringstream out;
  agent::dump_sbsp(out, rows, seed);
  return learn::SnapshotTable::parse_csv(out.str(), "sbsp-dump");
}

Result<ExperimentData> load_experiment_data(const std::string& path, std::uint64_t seed) {
  ExperimentData d;
  if (!path.empty()) {
    auto t = learn::SnapshotTable::load_csv(path);
    if (!t) return t.error();
    d.all = std::move(*t);
    d.source = path;
  } else {
    for (const auto& c : default_data_candidates()) {
      if (!std::filesystem::exists(c)) continue;
      auto t = learn::SnapshotTable::load_csv(c);
      if (!t) return t.error();
      d.all = std::move(*t);
      d.source = c;
      break;
    }
    if (d.source.empty()) {
      auto t = sbsp_table(955, seed);
      if (!t) return t.error();
      d.all = std::move(*t);
      d.source = "sbsp-dump(955 rows, seed " + std::to_string(seed) + ")";
    }
  }
  if (!d.all.has_standard_columns())
    return Error{d.source + ": needs the columns ball_x,ball_y,p1_x,...,p11_y"};
  if (d.all.rows() < 30) return Error{d.source + ": " + std::to_string(d.all.rows()) + " rows, need >= 30"};
  learn::SplitOptions so;
  so.test_seed = 2012;
  so.val_seed = seed;
  d.split = learn::split_table(d.all, so);
  return d;
}

learn::TrainOptions train_options(const EvalOptions& o, std::uint64_t seed) {
  learn::TrainOptions t;
  t.hidden = o.hidden;
  t.seed = seed;
  t.threads = o.threads;
  t.lm.max_epochs = o.max_epochs;
  t.lm.max_fail = 6;  // early stopping on (the paper's)
  t.context = "normal";
  return t;
}

Result<learn::FormationModel> train_model(const learn::Scheme& scheme, const learn::SnapshotTable& train,
                                          const learn::SnapshotTable& val, const learn::TrainOptions& options) {
  auto r = learn::train_formation(scheme, train, val, options);
  if (!r) return r.error();
  return learn::FormationModel::create(r->weights);
}

namespace {
void add_noise(learn::SnapshotTable& t, int col, double sigma, std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, sigma);
  for (int r = 0; r < t.rows(); ++r)
    if (!learn::SnapshotTable::missing(t.at(r, col))) t.at(r, col) += n(rng);
}
}  // namespace

learn::SnapshotTable with_ball_noise(const learn::SnapshotTable& t, double sigma_m, std::uint64_t seed) {
  learn::SnapshotTable c = t;
  if (sigma_m <= 0) return c;
  std::mt19937_64 rng(seed);
  add_noise(c, c.column("ball_x"), sigma_m, rng);
  add_noise(c, c.column("ball_y"), sigma_m, rng);
  return c;
}

learn::SnapshotTable with_placement_noise(const learn::SnapshotTable& t, double sigma_m, std::uint64_t seed) {
  learn::SnapshotTable c = t;
  std::mt19937_64 rng(seed);
  for (int u = 2; u <= learn::kNumAgents; ++u) {
    add_noise(c, c.column(learn::agent_column(u, 'x')), sigma_m, rng);
    add_noise(c, c.column(learn::agent_column(u, 'y')), sigma_m, rng);
  }
  return c;
}

learn::SnapshotTable subsample(const learn::SnapshotTable& t, int n, std::uint64_t seed) {
  std::vector<int> idx(t.rows());
  std::iota(idx.begin(), idx.end(), 0);
  std::mt19937_64 rng(seed);
  std::shuffle(idx.begin(), idx.end(), rng);
  idx.resize(std::min<size_t>(idx.size(), static_cast<size_t>(std::max(0, n))));
  return t.select(idx);
}

MeanStd mean_std(const std::vector<double>& v) {
  MeanStd m;
  m.n = static_cast<int>(v.size());
  if (v.empty()) return m;
  for (double x : v) m.mean += x;
  m.mean /= v.size();
  if (v.size() > 1) {
    double q = 0;
    for (double x : v) q += (x - m.mean) * (x - m.mean);
    m.std = std::sqrt(q / (v.size() - 1));
  }
  return m;
}

std::string CsvTable::to_string() const {
  std::string s;
  for (size_t i = 0; i < header.size(); ++i) s += (i ? "," : "") + header[i];
  s += "\n";
  char buf[64];
  for (const auto& row : rows) {
    for (size_t i = 0; i < row.size(); ++i) {
      std::snprintf(buf, sizeof buf, "%s%.6g", i ? "," : "", row[i]);
      s += buf;
    }
    s += "\n";
  }
  return s;
}

Status write_text(const std::string& path, const std::string& text) {
  std::error_code ec;
  const auto parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent, ec);
  if (ec) return Error{path + ": cannot create directory: " + ec.message()};
  return learn::write_file_atomic(path, text);
}

Status write_csv(const std::string& path, const CsvTable& t) { return write_text(path, t.to_string()); }

void check(ExperimentReport& r, bool ok, const std::string& what) {
  if (!ok) r.failed_checks.push_back(r.name + ": " + what);
}

}  // namespace fs::eval

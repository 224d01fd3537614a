#include "fs/assign/particle_swarm.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <random>
#include <stdexcept>
#include <thread>

namespace fs::assign {

namespace {

// Evaluates f at every position, `threads` at a time; each result goes to its own slot so the outcome does
// not depend on scheduling. Returns the first exception's message, if any.
std::string evaluate_all(const PsoObjective& f, const std::vector<std::vector<double>>& x,
                         std::vector<double>& fx, int threads) {
  const int n = static_cast<int>(x.size());
  std::string error;
  std::mutex error_mutex;
  auto work = [&](int t, int stride) {
    for (int i = t; i < n; i += stride) {
      try {
        fx[i] = f(x[i]);
      } catch (const std::exception& e) {
        std::lock_guard lock(error_mutex);
        if (error.empty()) error = e.what();
        fx[i] = std::numeric_limits<double>::infinity();
      }
    }
  };
  const int t_count = std::min(threads, n);
  if (t_count <= 1) {
    work(0, 1);
  } else {
    std::vector<std::thread> pool;
    pool.reserve(static_cast<std::size_t>(t_count));
    for (int t = 0; t < t_count; ++t) pool.emplace_back(work, t, t_count);
    for (auto& th : pool) th.join();
  }
  return error;
}
}  // namespace

Status PsoOptions::validate() const {
  if (lower.empty()) return Error{"PsoOptions.lower: must have at least one dimension"};
  if (upper.size() != lower.size())
    return Error{"PsoOptions.upper: has " + std::to_string(upper.size()) + " dimensions, lower has " +
                 std::to_string(lower.size())};
  for (std::size_t d = 0; d < lower.size(); ++d)
    if (!std::isfinite(lower[d]) || !std::isfinite(upper[d]) || !(upper[d] > lower[d]))
      return Error{"PsoOptions bounds[" + std::to_string(d) + "] = [" + std::to_string(lower[d]) + ", " + std::to_string(upper[d]) +
                   "]: must be finite with lower < upper"};
  if (!initial.empty()) {
    if (initial.size() != lower.size())
      return Error{"PsoOptions.initial: has " + std::to_string(initial.size()) + " dimensions, lower has " +
                   std::to_string(lower.size())};
    for (std::size_t d = 0; d < lower.size(); ++d)
      if (!(initial[d] >= lower[d] && initial[d] <= upper[d]))
        return Error{"PsoOptions.initial[" + std::to_string(d) + "] = " + std::to_string(initial[d]) +
                     ": outside the bounds"};
  }
  if (particles < 1) return Error{"PsoOptions.particles = " + std::to_string(particles) + ": must be >= 1"};
  if (iterations < 0)
    return Error{"PsoOptions.iterations = " + std::to_string(iterations) + ": must be >= 0"};
  if (!(inertia >= 0.0 && inertia < 1.0))
    return Error{"PsoOptions.inertia = " + std::to_string(inertia) + ": must be in [0, 1)"};
  if (!(cognitive >= 0.0) || !std::isfinite(cognitive))
    return Error{"PsoOptions.cognitive = " + std::to_string(cognitive) + ": must be finite and >= 0"};
  if (!(social >= 0.0) || !std::isfinite(social))
    return Error{"PsoOptions.social = " + std::to_string(social) + ": must be finite and >= 0"};
  if (!(max_velocity_fraction > 0.0 && max_velocity_fraction <= 1.0))
    return Error{"PsoOptions.max_velocity_fraction = " + std::to_string(max_velocity_fraction) + ": must be in (0, 1]"};
  if (threads < 1) return Error{"PsoOptions.threads = " + std::to_string(threads) + ": must be >= 1"};
  return ok_status();
}

ParticleSwarm::ParticleSwarm(PsoOptions options) : options_(std::move(options)) {}

Result<PsoSummary> ParticleSwarm::minimize(const PsoObjective& f, const PsoCallback& progress) const {
  const int threads = options_.threads;
  return minimize_batch(
      [&](const std::vector<std::vector<double>>& x) {
        std::vector<double> fx(x.size());
        if (std::string err = evaluate_all(f, x, fx, threads); !err.empty()) throw std::runtime_error(err);
        return fx;
      },
      progress);
}

Result<PsoSummary> ParticleSwarm::minimize_batch(const PsoBatchObjective& f, const PsoCallback& progress) const {
  if (auto s = options_.validate(); !s.ok()) return s.error();
  const PsoOptions& o = options_;
  const int n = o.particles;
  const std::size_t dims = o.lower.size();
  constexpr double kInf = std::numeric_limits<double>::infinity();

  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> vmax(dims);
  for (std::size_t d = 0; d < dims; ++d) vmax[d] = o.max_velocity_fraction * (o.upper[d] - o.lower[d]);

  std::vector<std::vector<double>> x(n, std::vector<double>(dims)), v = x, best_x;
  for (int i = 0; i < n; ++i)
    for (std::size_t d = 0; d < dims; ++d) {
      x[i][d] =
          (i == 0 && !o.initial.empty()) ? o.initial[d] : o.lower[d] + unit(rng) * (o.upper[d] - o.lower[d]);
      v[i][d] = (2.0 * unit(rng) - 1.0) * vmax[d];
    }

  PsoSummary summary;
  std::vector<double> fx(static_cast<std::size_t>(n), kInf), best_f(static_cast<std::size_t>(n), kInf);
  auto evaluate = [&]() -> std::string {
    try {
      std::vector<double> values = f(x);
      if (values.size() != x.size())
        return std::to_string(values.size()) + " values for " + std::to_string(x.size()) + " particles";
      fx = std::move(values);
    } catch (const std::exception& e) {
      return e.what();
    }
    summary.evaluations += n;
    for (double& value : fx)
      if (!std::isfinite(value)) {
        ++summary.non_finite_evaluations;
        value = kInf;
      }
    return std::string();
  };
  if (auto err = evaluate(); !err.empty()) return Error{"PSO objective failed: " + err};
  best_x = x;
  best_f = fx;
  int g = static_cast<int>(std::min_element(best_f.begin(), best_f.end()) - best_f.begin());
  summary.best_per_iteration.push_back(best_f[g]);

  auto report = [&](int iteration) {
    if (!progress) return true;
    PsoProgress p{iteration, summary.evaluations, best_f[g], &best_x[g]};
    return progress(p);
  };
  if (!report(0)) summary.stopped_by_callback = true;

  for (int it = 1; it <= o.iterations && !summary.stopped_by_callback; ++it) {
    // Random numbers are drawn serially in particle order: the run depends on the seed alone.
    for (int i = 0; i < n; ++i)
      for (std::size_t d = 0; d < dims; ++d) {
        const double r1 = unit(rng), r2 = unit(rng);
        double vel = o.inertia * v[i][d] + o.cognitive * r1 * (best_x[i][d] - x[i][d]) +
                     o.social * r2 * (best_x[g][d] - x[i][d]);
        vel = std::clamp(vel, -vmax[d], vmax[d]);
        double pos = x[i][d] + vel;
        if (pos < o.lower[d] || pos > o.upper[d]) {  // stop at the wall (absorbing bounds)
          pos = std::clamp(pos, o.lower[d], o.upper[d]);
          vel = 0.0;
        }
        x[i][d] = pos;
        v[i][d] = vel;
      }
    if (auto err = evaluate(); !err.empty()) return Error{"PSO objective failed: " + err};
    for (int i = 0; i < n; ++i)
      if (fx[i] < best_f[i]) {
        best_f[i] = fx[i];
        best_x[i] = x[i];
      }
    g = static_cast<int>(std::min_element(best_f.begin(), best_f.end()) - best_f.begin());
    summary.iterations = it;
    summary.best_per_iteration.push_back(best_f[g]);
    if (!report(it)) summary.stopped_by_callback = true;
  }
  summary.best_position = best_x[g];
  summary.best_value = best_f[g];
  return summary;
}

}  // namespace fs::assign

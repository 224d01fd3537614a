#include "fs/assign/particle_swarm.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <stdexcept>

namespace fs::assign {
namespace {

double shifted_sphere(const std::vector<double>& x) {
  const double c[3] = {1.5, -2.0, 0.5};
  double s = 0.0;
  for (int d = 0; d < 3; ++d) s += (x[d] - c[d]) * (x[d] - c[d]);
  return s;
}

// Rosenbrock with its minimum moved from (1, 1) to (3, -2).
double shifted_rosenbrock(const std::vector<double>& x) {
  const double a = x[0] - 2.0, b = x[1] + 3.0;
  return 100.0 * (b - a * a) * (b - a * a) + (1.0 - a) * (1.0 - a);
}

PsoOptions box(int dims, double lo, double hi) {
  PsoOptions o;
  o.lower.assign(dims, lo);
  o.upper.assign(dims, hi);
  return o;
}

TEST(ParticleSwarm, FindsTheShiftedSphereMinimum) {
  PsoOptions o = box(3, -5, 5);
  o.particles = 20;
  o.iterations = 150;
  o.seed = 42;
  auto r = ParticleSwarm(o).minimize(shifted_sphere);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_LT(r->best_value, 1e-6);
  EXPECT_NEAR(r->best_position[0], 1.5, 1e-3);
  EXPECT_NEAR(r->best_position[1], -2.0, 1e-3);
  EXPECT_NEAR(r->best_position[2], 0.5, 1e-3);
  EXPECT_EQ(r->evaluations, 20 * 151);
  EXPECT_EQ(r->iterations, 150);
  ASSERT_EQ(r->best_per_iteration.size(), 151u);
  for (std::size_t i = 1; i < r->best_per_iteration.size(); ++i)
    EXPECT_LE(r->best_per_iteration[i], r->best_per_iteration[i - 1]);
}

TEST(ParticleSwarm, FindsTheShiftedRosenbrockMinimum) {
  PsoOptions o = box(2, -5, 5);
  o.particles = 40;
  o.iterations = 400;
  o.seed = 7;
  auto r = ParticleSwarm(o).minimize(shifted_rosenbrock);
  ASSERT_TRUE(r.ok());
  EXPECT_LT(r->best_value, 1e-4);
  EXPECT_NEAR(r->best_position[0], 3.0, 0.05);
  EXPECT_NEAR(r->best_position[1], -2.0, 0.1);
}

TEST(ParticleSwarm, SameSeedSameResultWhateverTheThreadCount) {
  PsoOptions o = box(2, -5, 5);
  o.iterations = 30;
  o.seed = 99;
  auto a = ParticleSwarm(o).minimize(shifted_rosenbrock);
  auto b = ParticleSwarm(o).minimize(shifted_rosenbrock);
  o.threads = 3;
  auto c = ParticleSwarm(o).minimize(shifted_rosenbrock);
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  EXPECT_EQ(a->best_position, b->best_position);
  EXPECT_EQ(a->best_per_iteration, c->best_per_iteration);
  EXPECT_EQ(a->best_position, c->best_position);
  o.seed = 100;
  auto d = ParticleSwarm(o).minimize(shifted_rosenbrock);
  EXPECT_NE(a->best_position, d->best_position);
}

// fs_tune's distributed path: a generation at a time gives the run of one particle at a time, value for value.
TEST(ParticleSwarm, BatchObjectiveGivesTheSameRun) {
  PsoOptions o = box(2, -5, 5);
  o.particles = 6;
  o.iterations = 20;
  o.seed = 11;
  auto one = ParticleSwarm(o).minimize(shifted_rosenbrock);
  std::vector<int> sizes;
  auto batch = ParticleSwarm(o).minimize_batch([&](const std::vector<std::vector<double>>& x) {
    sizes.push_back(static_cast<int>(x.size()));
    std::vector<double> fx;
    for (const auto& p : x) fx.push_back(shifted_rosenbrock(p));
    return fx;
  });
  ASSERT_TRUE(one.ok() && batch.ok());
  EXPECT_EQ(one->best_per_iteration, batch->best_per_iteration);
  EXPECT_EQ(one->best_position, batch->best_position);
  EXPECT_EQ(sizes, std::vector<int>(21, 6));
  auto short_batch = ParticleSwarm(o).minimize_batch(
      [](const std::vector<std::vector<double>>& x) { return std::vector<double>(x.size() - 1, 0.0); });
  ASSERT_FALSE(short_batch.ok());
  EXPECT_EQ(short_batch.error().message, "PSO objective failed: 5 values for 6 particles");
  auto failing = ParticleSwarm(o).minimize_batch(
      [](const std::vector<std::vector<double>>&) -> std::vector<double> { throw std::runtime_error("worker lost"); });
  ASSERT_FALSE(failing.ok());
  EXPECT_EQ(failing.error().message, "PSO objective failed: worker lost");
}

TEST(ParticleSwarm, ParallelEvaluationCallsEveryParticle) {
  PsoOptions o = box(1, -1, 1);
  o.particles = 7;
  o.iterations = 3;
  o.threads = 4;
  std::atomic<int> calls{0};
  auto r = ParticleSwarm(o).minimize([&](const std::vector<double>& x) {
    ++calls;
    return x[0] * x[0];
  });
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(calls.load(), 28);
  EXPECT_EQ(r->evaluations, 28);
}

TEST(ParticleSwarm, InitialPositionAndBounds) {
  PsoOptions o = box(2, 0, 1);
  o.initial = {0.25, 0.75};
  o.iterations = 0;
  o.particles = 1;
  auto r = ParticleSwarm(o).minimize([](const std::vector<double>& x) { return x[0] + x[1]; });
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->best_position, o.initial);
  // The minimum of x + y on [0,1]^2 is the corner: particles stop at the walls and never leave.
  o.iterations = 100;
  o.particles = 10;
  r = ParticleSwarm(o).minimize([](const std::vector<double>& x) {
    if (x[0] < 0 || x[0] > 1 || x[1] < 0 || x[1] > 1) throw std::runtime_error("left the box");
    return x[0] + x[1];
  });
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_LT(r->best_value, 1e-3);
}

TEST(ParticleSwarm, CallbackStopsAndSeesProgress) {
  PsoOptions o = box(2, -5, 5);
  o.iterations = 50;
  int last = -1;
  auto r = ParticleSwarm(o).minimize(shifted_rosenbrock, [&](const PsoProgress& p) {
    EXPECT_EQ(p.iteration, last + 1);
    EXPECT_EQ(p.evaluations, o.particles * (p.iteration + 1));
    EXPECT_EQ(p.best_position->size(), 2u);
    last = p.iteration;
    return p.iteration < 4;
  });
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r->stopped_by_callback);
  EXPECT_EQ(r->iterations, 4);
  EXPECT_EQ(last, 4);
}

TEST(ParticleSwarm, ObjectiveFailuresAndNonFiniteValues) {
  PsoOptions o = box(1, -1, 1);
  o.threads = 2;
  auto r = ParticleSwarm(o).minimize(
      [](const std::vector<double>&) -> double { throw std::runtime_error("boom"); });
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "PSO objective failed: boom");
  o.threads = 1;
  o.iterations = 5;
  r = ParticleSwarm(o).minimize([](const std::vector<double>& x) { return x[0] > 0 ? NAN : -x[0]; });
  ASSERT_TRUE(r.ok());
  EXPECT_GT(r->non_finite_evaluations, 0);
  EXPECT_TRUE(std::isfinite(r->best_value));
  EXPECT_LE(r->best_position[0], 0.0);
}

TEST(ParticleSwarm, ValidateNamesTheField) {
  auto err = [](const PsoOptions& o) {
    return o.validate().ok() ? std::string("ok") : o.validate().error().message;
  };
  PsoOptions o;
  EXPECT_EQ(err(o), "PsoOptions.lower: must have at least one dimension");
  o = box(2, 0, 1);
  EXPECT_EQ(err(o), "ok");
  o.upper = {1};
  EXPECT_EQ(err(o), "PsoOptions.upper: has 1 dimensions, lower has 2");
  o = box(2, 0, 1);
  o.upper[1] = 0;
  EXPECT_EQ(err(o), "PsoOptions bounds[1] = [0.000000, 0.000000]: must be finite with lower < upper");
  o = box(2, 0, 1);
  o.initial = {0.5, 2};
  EXPECT_EQ(err(o), "PsoOptions.initial[1] = 2.000000: outside the bounds");
  o = box(2, 0, 1);
  o.particles = 0;
  EXPECT_EQ(err(o), "PsoOptions.particles = 0: must be >= 1");
  o = box(2, 0, 1);
  o.inertia = 1.0;
  EXPECT_EQ(err(o), "PsoOptions.inertia = 1.000000: must be in [0, 1)");
  o = box(2, 0, 1);
  o.max_velocity_fraction = 0;
  EXPECT_EQ(err(o), "PsoOptions.max_velocity_fraction = 0.000000: must be in (0, 1]");
  o = box(2, 0, 1);
  o.threads = 0;
  EXPECT_EQ(err(o), "PsoOptions.threads = 0: must be >= 1");
  auto r = ParticleSwarm(o).minimize(shifted_sphere);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "PsoOptions.threads = 0: must be >= 1");
}

}  // namespace
}  // namespace fs::assign

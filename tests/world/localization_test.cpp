// Self-localisation against the truth: captured rcssserver 19 see messages with the fullstate of the same
// moment (tests/data/world/localization_cases.txt, excerpts of the shared capture).
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>

#include "fs/rcss/field.h"
#include "fs/rcss/see.h"
#include "fs/world/localization.h"
#include "fs/world/rcss_adapter.h"
#include "fs/world/world_model.h"

namespace fs::world {
namespace {

struct Case {
  SideId side;
  Vector2D truth_global;
  double head_global;
  std::string see;
};

std::vector<Case> load_cases() {
  const char* dir = std::getenv("FS_TEST_DATA");
  std::ifstream in(std::string(dir ? dir : "tests/data") + "/world/localization_cases.txt");
  std::vector<Case> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("case ", 0) != 0) continue;
    std::istringstream ss(line.substr(5));
    char side;
    Case c;
    ss >> side >> c.truth_global.x >> c.truth_global.y >> c.head_global;
    c.side = side == 'r' ? SideId::Right : SideId::Left;
    std::getline(in, c.see);
    out.push_back(c);
  }
  return out;
}

TEST(Localization, CapturedSeesLocaliseWithinHalfAMetreAndTwoDegrees) {
  const auto cases = load_cases();
  ASSERT_EQ(cases.size(), 7u) << "fixture missing: set FS_TEST_DATA";
  double worst_pos = 0.0, worst_dir = 0.0;
  for (const auto& c : cases) {
    auto see = rcss::See::parse(c.see);
    ASSERT_TRUE(see.ok()) << see.error().to_string();
    const SeePercept p = to_percept(*see);
    std::vector<LandmarkObservation> obs;
    const double m = c.side == SideId::Left ? 1.0 : -1.0;
    for (const auto& f : p.flags) obs.push_back({f.global_pos * m, f.dist, f.dir});
    auto pose = localize(obs, std::nullopt);
    ASSERT_TRUE(pose.has_value());
    const Vector2D truth = c.truth_global * m;
    const double truth_head = normalize_deg(c.head_global + (c.side == SideId::Left ? 0.0 : 180.0));
    const double pos_err = pose->pos.dist(truth);
    const double dir_err = std::abs(normalize_deg(pose->head_dir - truth_head));
    worst_pos = std::max(worst_pos, pos_err);
    worst_dir = std::max(worst_dir, dir_err);
    EXPECT_LT(pos_err, 0.5) << c.see.substr(0, 40) << " flags " << obs.size();
    EXPECT_LT(dir_err, 2.0) << c.see.substr(0, 40);
  }
  std::printf("worst localisation error over %zu captured sees: %.3f m, %.3f deg\n", cases.size(), worst_pos,
              worst_dir);
}

TEST(Localization, ExactObservationsRecoverAnOffOriginPose) {
  const Vector2D pos{13.7, -21.2};
  const double head = -117.0;
  std::vector<LandmarkObservation> obs;
  for (const auto& lm : rcss::kLandmarks) {
    const Vector2D r = lm.pos - pos;
    const double dir = normalize_deg(r.dir_deg() - head);
    if (std::abs(dir) < 60.0) obs.push_back({lm.pos, r.length(), dir});
  }
  ASSERT_GE(obs.size(), 3u);
  auto pose = localize(obs, std::nullopt);
  ASSERT_TRUE(pose);
  EXPECT_NEAR(pose->pos.x, pos.x, 1e-6);
  EXPECT_NEAR(pose->pos.y, pos.y, 1e-6);
  EXPECT_NEAR(pose->head_dir, head, 1e-6);
}

TEST(Localization, QuantisedObservationsStaySmall) {
  // rcssserver quantisation (visualsenderplayer.cpp): landmarks' distance in log steps of 0.01, direction rint.
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> ux(-50, 50), uy(-32, 32), uh(-180, 180);
  double worst = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    const Vector2D pos{ux(rng), uy(rng)};
    const double head = uh(rng);
    std::vector<LandmarkObservation> obs;
    for (const auto& lm : rcss::kLandmarks) {
      const Vector2D r = lm.pos - pos;
      const double dir = normalize_deg(r.dir_deg() - head);
      if (std::abs(dir) >= 60.0) continue;
      const double q = std::round(std::exp(std::round(std::log(r.length() + 1e-10) / 0.01) * 0.01) * 10.0) / 10.0;
      obs.push_back({lm.pos, q, std::rint(dir)});
    }
    if (obs.size() < 3) continue;
    auto pose = localize(obs, std::nullopt);
    ASSERT_TRUE(pose);
    worst = std::max(worst, pose->pos.dist(pos));
    EXPECT_LT(std::abs(normalize_deg(pose->head_dir - head)), 2.0);
  }
  EXPECT_LT(worst, 1.0);
}

TEST(Localization, OneFlagNeedsAHeadHint) {
  const std::vector<LandmarkObservation> one = {{{0.0, 0.0}, 10.0, 0.0}};
  EXPECT_FALSE(localize(one, std::nullopt));
  auto pose = localize(one, 0.0);
  ASSERT_TRUE(pose);
  EXPECT_NEAR(pose->pos.x, -10.0, 1e-9);
  EXPECT_FALSE(localize({}, 0.0));
}

}  // namespace
}  // namespace fs::world

#include <gtest/gtest.h>

#include <sstream>

#include "fs/agent/formation.h"
#include "fs/agent/sbsp_dump.h"

namespace fs::agent {
namespace {

TEST(StaticFormation, IgnoresTheBall) {
  StaticFormation f;
  const auto a = f.targets_for({30.0, 20.0}, "play_on");
  const auto b = f.targets_for({-40.0, -10.0}, "play_on");
  for (int i = 0; i < 11; ++i) EXPECT_EQ(a[i], b[i]);
  EXPECT_LT(a[0].x, -45.0);  // goalie at home
}

TEST(SbspFormation, AttractsTowardTheBallWithinEachRolesRectangle) {
  SbspFormation f;
  const auto centre = f.targets_for({0.0, 0.0}, "play_on");
  const auto attack = f.targets_for({40.0, 20.0}, "play_on");
  const auto& roles = default_roles();
  for (int i = 0; i < 11; ++i) {
    EXPECT_EQ(centre[i], roles[i].home);
    EXPECT_GE(attack[i].x, centre[i].x) << "player " << i + 1;
    EXPECT_GE(attack[i].x, roles[i].min.x);
    EXPECT_LE(attack[i].x, roles[i].max.x);
    EXPECT_LE(attack[i].y, roles[i].max.y);
  }
  // Forward 10: home (4,-8) + (0.7*40, 0.35*20) = (32, -1).
  EXPECT_NEAR(attack[9].x, 32.0, 1e-9);
  EXPECT_NEAR(attack[9].y, -1.0, 1e-9);
  // Extreme ball: clipped (right back cannot pass y = 32 nor x = 10).
  const auto far = f.targets_for({52.5, 34.0}, "play_on");
  EXPECT_LE(far[4].x, 15.0);
  EXPECT_LE(far[4].y, 32.0);
}

TEST(ConstrainTarget, KeepsOnsideAndOnThePitch) {
  EXPECT_EQ(constrain_target({30.0, 0.0}, 20.0), (Vector2D{19.5, 0.0}));
  EXPECT_EQ(constrain_target({-30.0, 0.0}, 0.0), (Vector2D{-30.0, 0.0}));  // own half: no offside
  EXPECT_EQ(constrain_target({-60.0, 40.0}, 0.0), (Vector2D{-51.0, 32.0}));
}

TEST(MakeFormation, KnownKindsAndFallback) {
  EXPECT_EQ((*make_formation("static", ""))->name(), "static");
  EXPECT_EQ((*make_formation("sbsp", ""))->name(), "sbsp");
  std::string note;
  auto learned = make_formation("learned", "/nonexistent/dir", &note);
  ASSERT_TRUE(learned.ok());
  EXPECT_EQ((*learned)->name(), "static");
  EXPECT_NE(note.find("/nonexistent/dir"), std::string::npos);
  auto bad = make_formation("4-3-3", "");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("4-3-3"), std::string::npos);
}

TEST(SbspDump, WritesTheProjectCsvReproducibly) {
  std::ostringstream a, b, c;
  EXPECT_EQ(dump_sbsp(a, 50, 3), 50);
  dump_sbsp(b, 50, 3);
  dump_sbsp(c, 50, 4);
  EXPECT_EQ(a.str(), b.str());
  EXPECT_NE(a.str(), c.str());
  std::istringstream in(a.str());
  std::string header, row;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("ball_x,ball_y,p1_x,p1_y,p2_x", 0), 0u);
  EXPECT_NE(header.find("p11_x,p11_y"), std::string::npos);
  int rows = 0;
  SbspFormation sbsp;
  while (std::getline(in, row)) {
    ++rows;
    std::vector<double> v;
    std::stringstream ss(row);
    std::string cell;
    while (std::getline(ss, cell, ',')) v.push_back(std::stod(cell));
    ASSERT_EQ(v.size(), 24u);
    EXPECT_LE(std::abs(v[0]), 52.5);
    const auto t = sbsp.targets_for({v[0], v[1]}, "play_on");
    EXPECT_NEAR(v[2 + 2 * 6], t[6].x, 1e-3);  // rows are SBSP targets of their ball
  }
  EXPECT_EQ(rows, 50);
}

}  // namespace
}  // namespace fs::agent

#include "fs/agent/sbsp_dump.h"

#include <cstdio>
#include <random>

#include "fs/agent/formation.h"

namespace fs::agent {

int dump_sbsp(std::ostream& out, int rows, std::uint64_t seed) {
  out << "ball_x,ball_y";
  for (int i = 1; i <= 11; ++i) out << ",p" << i << "_x,p" << i << "_y";
  out << "\n";
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(-52.5, 52.5), uy(-34.0, 34.0);
  const SbspFormation sbsp;
  char buf[32];
  for (int r = 0; r < rows; ++r) {
    const Vector2D ball{ux(rng), uy(rng)};
    const Targets t = sbsp.targets_for(ball, "play_on");
    std::snprintf(buf, sizeof buf, "%.4f,%.4f", ball.x, ball.y);
    out << buf;
    for (const auto& p : t) {
      std::snprintf(buf, sizeof buf, ",%.4f,%.4f", p.x, p.y);
      out << buf;
    }
    out << "\n";
  }
  return rows;
}

}  // namespace fs::agent

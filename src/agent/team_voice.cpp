#include "fs/agent/team_voice.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace fs::agent {

namespace {

constexpr std::string_view kAlphabet = "0123456789abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ-.+*/?<>_";
constexpr std::uint64_t kBase = kAlphabet.size();  // 71
static_assert(kAlphabet.size() == 71);

// Quantised ranges: x in [-57.5, 57.5] by 0.1 (1151 steps), y in [-39, 39] by 0.1 (781), velocity components in
// [-3, 3] by 0.05 (121); the sender by 0.5 m (231 x 157).
constexpr double kMaxX = 57.5, kMaxY = 39.0, kMaxV = 3.0;
constexpr std::uint64_t kNx = 1151, kNy = 781, kNv = 121, kSx = 231, kSy = 157;

std::uint64_t quantise(double v, double max, double step, std::uint64_t n) {
  const double q = std::round((std::clamp(v, -max, max) + max) / step);
  return std::min<std::uint64_t>(static_cast<std::uint64_t>(std::max(q, 0.0)), n - 1);
}
double restore(std::uint64_t q, double max, double step) { return static_cast<double>(q) * step - max; }

void put(std::string& out, std::uint64_t value, int digits) {
  std::string d(static_cast<std::size_t>(digits), '0');
  for (int i = digits - 1; i >= 0; --i) {
    d[static_cast<std::size_t>(i)] = kAlphabet[value % kBase];
    value /= kBase;
  }
  out += d;
}

std::optional<std::uint64_t> take(std::string_view s) {
  std::uint64_t v = 0;
  for (char c : s) {
    const auto i = kAlphabet.find(c);
    if (i == std::string_view::npos) return std::nullopt;
    v = v * kBase + i;
  }
  return v;
}

}  // namespace

std::string encode(const BallMessage& m) {
  std::uint64_t ball = quantise(m.ball_pos.x, kMaxX, 0.1, kNx);
  ball = ball * kNy + quantise(m.ball_pos.y, kMaxY, 0.1, kNy);
  ball = ball * kNv + quantise(m.ball_vel.x, kMaxV, 0.05, kNv);
  ball = ball * kNv + quantise(m.ball_vel.y, kMaxV, 0.05, kNv);
  const std::uint64_t self = quantise(m.sender_pos.x, kMaxX, 0.5, kSx) * kSy + quantise(m.sender_pos.y, kMaxY, 0.5, kSy);
  std::string out = "b";
  put(out, ball, 6);
  put(out, self, 3);
  return out;
}

std::optional<BallMessage> decode(std::string_view text) {
  if (text.size() != 10 || text[0] != 'b') return std::nullopt;
  auto ball = take(text.substr(1, 6));
  auto self = take(text.substr(7, 3));
  if (!ball || !self || *ball >= kNx * kNy * kNv * kNv || *self >= kSx * kSy) return std::nullopt;
  BallMessage m;
  std::uint64_t b = *ball;
  m.ball_vel.y = restore(b % kNv, kMaxV, 0.05);
  b /= kNv;
  m.ball_vel.x = restore(b % kNv, kMaxV, 0.05);
  b /= kNv;
  m.ball_pos.y = restore(b % kNy, kMaxY, 0.1);
  m.ball_pos.x = restore(b / kNy, kMaxX, 0.1);
  m.sender_pos = {restore(*self / kSy, kMaxX, 0.5), restore(*self % kSy, kMaxY, 0.5)};
  return m;
}

std::optional<std::string> compose(const world::WorldModel& wm) {
  const auto& ball = wm.ball();
  if (!wm.self().pos || !ball.pos || ball.pos_count != 0 || ball.vel_count > 1) return std::nullopt;
  const double mine = wm.self().pos->dist(*ball.pos);
  for (int u = 1; u <= 11; ++u) {
    if (u == wm.unum()) continue;
    const auto& m = wm.teammates()[u];
    if (m.known(3) && m.pos->dist(*ball.pos) < mine) return std::nullopt;
  }
  return encode({*ball.pos, ball.vel, *wm.self().pos});
}

void apply(world::WorldModel& wm, int sender, const BallMessage& m) {
  wm.hear_ball(m.ball_pos, m.ball_vel);
  wm.hear_teammate(sender, m.sender_pos);
}

}  // namespace fs::agent

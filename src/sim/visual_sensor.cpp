// See messages (rcssserver src/visualsenderplayer.cpp VisualSenderPlayerV1..V13, high quality).
#include <cmath>

#include "fs/rcss/field.h"
#include "fs/sim/sensors.h"

namespace fs::sim {

namespace {
constexpr double kDirQStep = 0.1;  // quantize_step_dir

/// Order in which rcssserver lists the landmarks in a see (observed in captures), as kLandmarks indices.
const std::array<int, 55>& see_order() {
  static const std::array<int, 55> order = [] {
    const char* names[] = {
        "f c", "f c t", "f c b", "f r t", "f r b", "f l t", "f l b", "f g r b", "g r", "f g r t", "f g l b", "g l",
        "f g l t", "f p r b", "f p r c", "f p r t", "f p l b", "f p l c", "f p l t", "f t 0", "f t r 10", "f t r 20",
        "f t r 30", "f t r 40", "f t r 50", "f t l 10", "f t l 20", "f t l 30", "f t l 40", "f t l 50", "f b 0",
        "f b r 10", "f b r 20", "f b r 30", "f b r 40", "f b r 50", "f b l 10", "f b l 20", "f b l 30", "f b l 40",
        "f b l 50", "f r 0", "f r t 10", "f r t 20", "f r t 30", "f r b 10", "f r b 20", "f r b 30", "f l 0",
        "f l t 10", "f l t 20", "f l t 30", "f l b 10", "f l b 20", "f l b 30"};
    std::array<int, 55> o{};
    for (int i = 0; i < 55; ++i) o[i] = *rcss::landmark_index(names[i]);
    return o;
  }();
  return order;
}

/// rcssserver rad2Deg: rounded to an int (so never "-0").
double rint_deg(double deg) { return static_cast<double>(static_cast<int>(std::lrint(deg))); }
}  // namespace

Sensors::Sensors(std::uint64_t seed) : rng_(seed ^ 0x5eed5eedULL) {}

double Sensors::drand01() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }

bool Sensors::decide(double prob) {
  if (prob <= 0.0) return false;
  if (prob >= 1.0) return true;
  return drand01() < prob;
}

double Sensors::quantize_dist(double dist, double step) {
  return std::rint(std::exp(std::rint(std::log(dist + kEps) / step) * step) / 0.1) * 0.1;
}

bool Sensors::see_due(const PlayerState& p) {
  const int interval = p.view_width == ViewWidth::Narrow ? 1 : p.view_width == ViewWidth::Normal ? 2 : 3;
  int& c = see_count_[Engine::index(p.side, p.unum)];
  if (c <= 0) {
    c = interval - 1;
    return true;
  }
  --c;
  return false;
}

int Sensors::see_interval_ms(const PlayerState& p, const rcss::ServerParam& sp) {
  int ms = p.view_width == ViewWidth::Narrow ? sp.send_step / 2 : p.view_width == ViewWidth::Normal ? sp.send_step
                                                                                                      : sp.send_step * 2;
  if (p.view_quality == ViewQuality::Low) ms /= 2;
  return ms;
}

void Sensors::see(const Engine& e, Side side, int unum, rcss::See& out) {
  out.time = e.time();
  out.objects.clear();
  const PlayerState* selfp = e.find_player(side, unum);
  if (!selfp) return;
  const PlayerState& me = *selfp;
  const auto& sp = e.server_param();
  const PlayerType& mt = e.player_types()[me.type];
  const double head = me.body + me.neck;
  const double half_angle = me.visible_angle(sp.visible_angle) * 0.5;
  const double vis2 = sp.visible_distance * sp.visible_distance;
  const double qstep = sp.quantize_step, lstep = sp.quantize_step_l;

  // dist/dir change relative to the observer's own motion (calcVel)
  auto set_vel = [&](rcss::SeenObject& o, const Vector2D& vel, const Vector2D& pos, double d, double qd) {
    double dist_chg = 0.0, dir_chg = 0.0;
    if (d != 0.0) {
      const Vector2D v = vel - me.vel;
      const Vector2D u = (pos - me.pos) / d;
      dist_chg = v.x * u.x + v.y * u.y;
      dir_chg = (v.y * u.x - v.x * u.y) / d * kRadToDeg;
      dir_chg = dir_chg == 0.0 ? 0.0 : std::rint(dir_chg / kDirQStep) * kDirQStep;
      dist_chg = qd * (std::rint(dist_chg / d / 0.02) * 0.02);
    }
    o.dist_chg = dist_chg;
    o.dir_chg = dir_chg;
  };

  // flags and goals
  for (int li : see_order()) {
    const rcss::Landmark& lm = rcss::kLandmarks[li];
    const Vector2D rel = lm.pos - me.pos;
    const double ang = normalize_deg(rel.dir_deg() - head);
    const double d2 = rel.length_sq();
    const bool goal = lm.name[0] == 'g';
    rcss::SeenObject o;
    o.name.type = goal ? rcss::ObjectType::Goal : rcss::ObjectType::Flag;
    if (std::fabs(ang) < half_angle && std::sqrt(d2) < mt.flag_max_observation_length) {
      const double d = std::sqrt(d2);
      const double qd = quantize_dist(d, lstep);
      o.name.landmark = li;
      o.dist = qd;
      o.dir = rint_deg(ang);
      const double prob = (qd - mt.flag_chg_far_length) / (mt.flag_chg_too_far_length - mt.flag_chg_far_length);
      if (!decide(prob)) set_vel(o, Vector2D{}, lm.pos, d, qd);
      out.objects.push_back(std::move(o));
    } else if (d2 <= vis2) {
      o.name.close = true;
      o.dist = quantize_dist(std::sqrt(d2), lstep);
      o.dir = rint_deg(ang);
      out.objects.push_back(std::move(o));
    }
  }

  // ball
  {
    const BallState& b = e.ball();
    const Vector2D rel = b.pos - me.pos;
    const double ang = normalize_deg(rel.dir_deg() - head);
    const double d2 = rel.length_sq();
    rcss::SeenObject o;
    o.name.type = rcss::ObjectType::Ball;
    if (std::fabs(ang) < half_angle) {
      const double d = std::sqrt(d2);
      const double qd = quantize_dist(d, qstep);
      o.dist = qd;
      o.dir = rint_deg(ang);
      const double prob = (qd - mt.ball_vel_far_length) / (mt.ball_vel_too_far_length - mt.ball_vel_far_length);
      if (!decide(prob)) set_vel(o, b.vel, b.pos, d, qd);
      out.objects.push_back(std::move(o));
    } else if (d2 <= vis2) {
      o.name.close = true;
      o.dist = quantize_dist(std::sqrt(d2), qstep);
      o.dir = rint_deg(ang);
      out.objects.push_back(std::move(o));
    }
  }

  // players
  for (const PlayerState& p : e.players()) {
    if (!p.enabled || (p.side == me.side && p.unum == me.unum)) continue;
    const Vector2D rel = p.pos - me.pos;
    const double ang = normalize_deg(rel.dir_deg() - head);
    const double d2 = rel.length_sq();
    rcss::SeenObject o;
    o.name.type = rcss::ObjectType::Player;
    if (std::fabs(ang) < half_angle) {
      const double d = std::sqrt(d2);
      const double qd = quantize_dist(d, qstep);
      o.dist = qd;
      o.dir = rint_deg(ang);
      const double tprob = (qd - mt.team_far_length) / (mt.team_too_far_length - mt.team_far_length);
      if (!decide(tprob)) {
        o.name.team = e.team_name(p.side);
        const double uprob = (qd - mt.unum_far_length) / (mt.unum_too_far_length - mt.unum_far_length);
        if (!decide(uprob)) {
          o.name.unum = p.unum;
          o.name.goalie = p.goalie;
          set_vel(o, p.vel, p.pos, d, qd);
          o.body_dir = rint_deg(normalize_deg(p.body - head));
          o.head_dir = rint_deg(normalize_deg(p.body + p.neck - head));
        }
        if (p.arm.pointing()) {
          // VisualSenderPlayerV8::calcPointDir: gaussian noise growing with the distance
          const double rel_dir = normalize_deg((p.arm.target - p.pos).dir_deg() - head);
          double sigma = std::pow(d / mt.team_too_far_length, 4);
          const double min_noise = 2.5 * 0.5;
          sigma = sigma * (180.0 - min_noise) + min_noise;
          std::normal_distribution<double> nd(rel_dir, sigma);
          o.point_dir = rint_deg(normalize_deg(nd(rng_)));
        }
        if (p.tackle_cycles > 0) o.action = rcss::ActionFlag::Tackle;
        else if (p.kicked_this_cycle) o.action = rcss::ActionFlag::Kick;
      }
      out.objects.push_back(std::move(o));
    } else if (d2 <= vis2) {
      o.name.close = true;
      o.dist = quantize_dist(std::sqrt(d2), qstep);
      o.dir = rint_deg(ang);
      out.objects.push_back(std::move(o));
    }
  }

  // lines: the one the line of sight hits (up to two when outside the pitch)
  const bool inside = std::fabs(me.pos.x) < rcss::kPitchHalfLength && std::fabs(me.pos.y) < rcss::kPitchHalfWidth;
  const int max_lines = inside ? 1 : 2;
  int lines = 0;
  for (rcss::LineId id : {rcss::LineId::Left, rcss::LineId::Right, rcss::LineId::Top, rcss::LineId::Bottom}) {
    if (lines >= max_lines) break;
    double normal = 0.0, to_line = 0.0, start = 0.0, stop = 0.0;
    bool vert = true;
    switch (id) {
      case rcss::LineId::Left:
        normal = me.pos.x < -rcss::kPitchHalfLength ? 0.0 : 180.0;
        to_line = -rcss::kPitchHalfLength - me.pos.x;
        start = -rcss::kPitchHalfWidth, stop = rcss::kPitchHalfWidth;
        break;
      case rcss::LineId::Right:
        normal = me.pos.x > rcss::kPitchHalfLength ? 180.0 : 0.0;
        to_line = rcss::kPitchHalfLength - me.pos.x;
        start = -rcss::kPitchHalfWidth, stop = rcss::kPitchHalfWidth;
        break;
      case rcss::LineId::Top:
        normal = me.pos.y < -rcss::kPitchHalfWidth ? 90.0 : -90.0;
        to_line = -rcss::kPitchHalfWidth - me.pos.y;
        start = -rcss::kPitchHalfLength, stop = rcss::kPitchHalfLength;
        vert = false;
        break;
      case rcss::LineId::Bottom:
        normal = me.pos.y > rcss::kPitchHalfWidth ? -90.0 : 90.0;
        to_line = rcss::kPitchHalfWidth - me.pos.y;
        start = -rcss::kPitchHalfLength, stop = rcss::kPitchHalfLength;
        vert = false;
        break;
    }
    const double ang = normalize_deg(normal - head);
    if (std::fabs(ang) >= 90.0) continue;
    double hit = to_line * std::tan(ang * kDegToRad);
    hit = vert ? me.pos.y - hit : me.pos.x + hit;  // rcssserver's convention (y axis "inverted" for vertical lines)
    if (hit < start || hit > stop) continue;
    rcss::SeenObject o;
    o.name.type = rcss::ObjectType::Line;
    o.name.line = id;
    o.dist = quantize_dist(std::fabs(to_line / std::cos(ang * kDegToRad)), lstep);
    const double dir = rint_deg(ang);
    o.dir = dir > 0 ? dir - 90.0 : dir + 90.0;
    out.objects.push_back(std::move(o));
    ++lines;
  }

  // Low quality (only without synch_see): names and directions only (sendLow* in rcssserver).
  if (me.view_quality == ViewQuality::Low && !me.synch_see) {
    for (rcss::SeenObject& o : out.objects) {
      o.dist.reset();
      o.dist_chg.reset();
      o.dir_chg.reset();
      o.body_dir.reset();
      o.head_dir.reset();
      o.point_dir.reset();
      o.action = rcss::ActionFlag::None;
    }
  }
}

}  // namespace fs::sim

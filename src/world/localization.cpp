#include "fs/world/localization.h"

#include <Eigen/Dense>
#include <cmath>

namespace fs::world {

namespace {

double circular_mean_deg(double sx, double sy) { return std::atan2(sy, sx) * kRadToDeg; }

Vector2D position_given_head(std::span<const LandmarkObservation> obs, double head) {
  // Each landmark gives pos = p - polar(d, head + a); weight by 1/d^2 since the noise grows with distance.
  Vector2D sum;
  double wsum = 0.0;
  for (const auto& o : obs) {
    const double w = 1.0 / std::max(1.0, o.dist * o.dist);
    sum += (o.pos - Vector2D::polar(o.dist, head + o.dir)) * w;
    wsum += w;
  }
  return sum / wsum;
}

}  // namespace

std::optional<Pose> localize(std::span<const LandmarkObservation> obs, std::optional<double> head_hint,
                             const LocalizationOptions& opt) {
  if (obs.empty()) return std::nullopt;
  Pose pose;
  pose.flags_used = static_cast<int>(obs.size());
  if (obs.size() == 1) {
    if (!head_hint) return std::nullopt;
    pose.head_dir = normalize_deg(*head_hint);
    pose.pos = position_given_head(obs, pose.head_dir);
    return pose;
  }

  // Head direction: the angle that rotates each observed flag-to-flag vector onto the known one. Pairs far
  // apart relative to their observation noise carry most information.
  double sx = 0.0, sy = 0.0;
  for (std::size_t i = 0; i < obs.size(); ++i) {
    for (std::size_t j = i + 1; j < obs.size(); ++j) {
      const Vector2D g = obs[j].pos - obs[i].pos;
      const Vector2D l = Vector2D::polar(obs[j].dist, obs[j].dir) - Vector2D::polar(obs[i].dist, obs[i].dir);
      const double noise = 0.02 * (obs[i].dist + obs[j].dist) + 0.1;
      if (g.length() < 1e-6 || l.length() < 1e-6) continue;
      const double w = g.length_sq() / (noise * noise);
      const double ang = (g.dir_deg() - l.dir_deg()) * kDegToRad;
      sx += w * std::cos(ang);
      sy += w * std::sin(ang);
    }
  }
  if (sx == 0.0 && sy == 0.0) {
    if (!head_hint) return std::nullopt;
    pose.head_dir = *head_hint;
  } else {
    pose.head_dir = circular_mean_deg(sx, sy);
  }
  pose.pos = position_given_head(obs, pose.head_dir);

  // Gauss-Newton on (x, y, head) with distance residuals scaled by their quantization noise and direction
  // residuals by the rounding noise. 3x3 normal equations; no allocation.
  Eigen::Vector3d x(pose.pos.x, pose.pos.y, pose.head_dir);
  for (int it = 0; it < opt.gauss_newton_iterations; ++it) {
    Eigen::Matrix3d jtj = Eigen::Matrix3d::Zero();
    Eigen::Vector3d jtr = Eigen::Vector3d::Zero();
    for (const auto& o : obs) {
      const double dx = o.pos.x - x[0], dy = o.pos.y - x[1];
      const double r2 = std::max(dx * dx + dy * dy, 1e-6), r = std::sqrt(r2);
      const double sd = opt.dist_sigma_rel * o.dist + opt.dist_sigma_abs;
      const Eigen::Vector3d jd(-dx / r / sd, -dy / r / sd, 0.0);
      const double rd = (r - o.dist) / sd;
      const double sa = opt.dir_sigma_deg;
      const Eigen::Vector3d ja(dy / r2 * kRadToDeg / sa, -dx / r2 * kRadToDeg / sa, -1.0 / sa);
      const double ra = normalize_deg(std::atan2(dy, dx) * kRadToDeg - x[2] - o.dir) / sa;
      jtj += jd * jd.transpose() + ja * ja.transpose();
      jtr += jd * rd + ja * ra;
    }
    const Eigen::Vector3d step = jtj.ldlt().solve(-jtr);
    if (!step.allFinite()) break;
    x += step;
    if (step.head<2>().norm() < 1e-4 && std::abs(step[2]) < 1e-4) break;
  }
  pose.pos = {x[0], x[1]};
  pose.head_dir = normalize_deg(x[2]);

  double sdir = 0.0, sdist = 0.0;
  for (const auto& o : obs) {
    const Vector2D rel = o.pos - pose.pos;
    sdir += std::pow(normalize_deg(rel.dir_deg() - pose.head_dir - o.dir), 2);
    sdist += std::pow((rel.length() - o.dist) / std::max(o.dist, 1.0), 2);
  }
  pose.rms_dir = std::sqrt(sdir / obs.size());
  pose.rms_dist = std::sqrt(sdist / obs.size());
  return pose;
}

}  // namespace fs::world

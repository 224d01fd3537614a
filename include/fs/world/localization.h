#pragma once
/// @file
/// Self-localisation from seen landmarks: head direction from pairs of flags, position by weighted averaging,
/// then a few Gauss-Newton steps on (x, y, head) over all distance and direction residuals. Works in whatever
/// frame the landmark positions are given in (the world model passes them already in its own frame).

#include <optional>
#include <span>

#include "fs/common/vector2d.h"

namespace fs::world {

/// One landmark observation: known position and the observed distance/direction relative to the head.
struct LandmarkObservation {
  Vector2D pos;       ///< landmark position (m) in the frame the result is wanted in
  double dist = 0.0;  ///< observed distance (m)
  double dir = 0.0;   ///< observed direction relative to the head (deg)
};

/// Estimated head pose.
struct Pose {
  Vector2D pos;            ///< m
  double head_dir = 0.0;   ///< global head direction (deg), body + neck
  double rms_dir = 0.0;    ///< RMS of the direction residuals after the fit (deg)
  double rms_dist = 0.0;   ///< RMS of the relative distance residuals after the fit (fraction of distance)
  int flags_used = 0;
};

struct LocalizationOptions {
  int gauss_newton_iterations = 4;  ///< refinement steps after the closed-form start
  double dir_sigma_deg = 0.3;       ///< direction noise: rounding to 1 deg gives a uniform +-0.5 error (deg)
  double dist_sigma_rel = 0.006;    ///< flag distance noise relative to distance (quantize_step_l 0.01 in log)
  double dist_sigma_abs = 0.05;     ///< distance noise floor (m): rounding to 0.1
};

/// Localises from >= 2 landmarks; with exactly one landmark `head_hint` (predicted head direction, deg) is used.
/// Returns nullopt when there is not enough information.
std::optional<Pose> localize(std::span<const LandmarkObservation> obs, std::optional<double> head_hint,
                             const LocalizationOptions& options = {});

}  // namespace fs::world

#pragma once

#include <optional>
#include <vector>

namespace terrlab::sensor {

/// A point of a ray path in its vertical plane: horizontal distance from the launch point along the
/// launch azimuth, depth, and one-way travel time from the launch.
struct RayPoint {
  double x_m = 0.0;
  double z_m = 0.0;
  double t_s = 0.0;
};

/// A layered sound-velocity profile: c(z) linear between the given depths (constant-gradient layers,
/// whose rays are circular arcs), constant above the first and below the last depth.
///
/// Rays follow Snell's law, sin(beta) / c = p constant (beta the angle from the downward vertical).
/// In a layer of gradient g from (z1, c1, beta1) to (z2, c2, beta2) the exact arc gives
///   dx = (cos beta1 - cos beta2) / (p g),   dt = ln((c2 / c1) (1 + cos beta1) / (1 + cos beta2)) / g,
/// and for g = 0 the straight line dx = dz tan beta, dt = dz / (c cos beta) (e.g. Medwin & Clay,
/// Fundamentals of Acoustical Oceanography, ch. 2). Only downgoing rays (beta < 90 deg) are traced;
/// a ray that turns (p c reaches 1) does not reach the depths below its turning depth.
class SoundVelocityProfile {
 public:
  /// A homogeneous profile (straight rays).
  explicit SoundVelocityProfile(double speed_mps = 1500.0);
  /// Depths strictly increasing, speeds > 0, same size >= 1; throws std::invalid_argument otherwise.
  SoundVelocityProfile(std::vector<double> depth_m, std::vector<double> speed_mps);

  double speed(double depth_m) const;
  bool homogeneous() const { return depth_m_.size() <= 1; }

  /// The ray launched at depth z0 with zenith beta0 (< pi/2) when it reaches depth z >= z0, or nothing
  /// when it turns before.
  std::optional<RayPoint> at_depth(double z0, double beta0, double z) const;
  /// The point at one-way travel time t >= 0 along that ray (found by bisection on depth within the
  /// layer), or nothing when the ray turns before t.
  std::optional<RayPoint> at_time(double z0, double beta0, double t) const;
  /// Points of the ray from z0 down to z_end (or its turning depth), starting with (0, z0, 0): every
  /// layer boundary between them, and within a layer enough points that no chord strays from the arc
  /// by more than max_sagitta_m (L^2 / (8 R) with R = 1 / (p |g|)); straight layers need none.
  std::vector<RayPoint> path(double z0, double beta0, double z_end, double max_sagitta_m) const;

 private:
  /// Advances a ray from depth za to zb (za <= zb, within one layer) with parameter p; false when it turns.
  bool advance(double p, double za, double zb, RayPoint& point) const;
  /// The depths where the gradient changes, strictly between z_lo and z_hi.
  std::vector<double> boundaries(double z_lo, double z_hi) const;

  std::vector<double> depth_m_;
  std::vector<double> speed_mps_;
};

}  // namespace terrlab::sensor

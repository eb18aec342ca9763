#pragma once

/// Waypoint following by line-of-sight guidance with an optional integral term for currents and
/// sideslip (ILOS; Fossen 2011, lookahead-based LOS steering; Børhaug, Pavlov & Pettersen 2008):
///
///   χ_d = α_k - atan((e + κ y_int) / Δ),   ẏ_int = Δ e / (Δ² + (e + κ y_int)²)
///
/// with α_k the azimuth of the active segment and e the cross-track error (positive to starboard of
/// the path). The first segment runs from where guidance starts to the first waypoint; a waypoint is
/// reached when within the acceptance radius or past it along the track. After the last one the
/// course of the last segment is held.

#include <cstddef>
#include <vector>

#include "vehicle_sim/lawnmower.h"

namespace terrlab::vehicle {

struct LosSettings {
  double lookahead_m = 10;
  double acceptance_radius_m = 10;
  double integral_gain = 0;  ///< κ (0: plain LOS)
};

struct LosOutput {
  double course_rad = 0;     ///< desired course over ground
  double cross_track_m = 0;  ///< e on the active segment
  std::size_t segment = 0;   ///< index of the waypoint being steered to
  bool finished = false;
};

class LosGuidance {
 public:
  LosGuidance(std::vector<Waypoint> waypoints, LosSettings settings);

  /// Starts the first segment at the vehicle's position.
  void start(double north_m, double east_m);
  /// The desired course for the current position; advances along the waypoints.
  LosOutput update(double north_m, double east_m, double dt_s);

  const std::vector<Waypoint>& waypoints() const { return waypoints_; }

 private:
  std::vector<Waypoint> waypoints_;
  LosSettings settings_;
  Waypoint from_;
  std::size_t next_ = 0;
  double y_int_ = 0;
};

}  // namespace terrlab::vehicle

#include "vehicle_sim/los_guidance.h"

#include <algorithm>
#include <cmath>

namespace terrlab::vehicle {

LosGuidance::LosGuidance(std::vector<Waypoint> waypoints, LosSettings settings)
    : waypoints_(std::move(waypoints)), settings_(settings) {}

void LosGuidance::start(double north_m, double east_m) {
  from_ = {north_m, east_m};
  next_ = 0;
  y_int_ = 0;
}

LosOutput LosGuidance::update(double north_m, double east_m, double dt_s) {
  LosOutput out;
  if (waypoints_.empty()) {
    out.finished = true;
    return out;
  }
  // Advance past reached waypoints (possibly several in one update).
  while (next_ < waypoints_.size()) {
    const Waypoint& to = waypoints_[next_];
    const double len = std::hypot(to.north_m - from_.north_m, to.east_m - from_.east_m);
    const double a = std::atan2(to.east_m - from_.east_m, to.north_m - from_.north_m);
    const double along = (north_m - from_.north_m) * std::cos(a) + (east_m - from_.east_m) * std::sin(a);
    const double dist = std::hypot(to.north_m - north_m, to.east_m - east_m);
    if (dist > settings_.acceptance_radius_m && along < len - settings_.acceptance_radius_m) break;
    if (next_ + 1 == waypoints_.size()) break;  // keep the last segment
    from_ = to;
    ++next_;
    y_int_ = 0;
  }
  const Waypoint& to = waypoints_[next_];
  const double alpha = std::atan2(to.east_m - from_.east_m, to.north_m - from_.north_m);
  const double e = -(north_m - from_.north_m) * std::sin(alpha) + (east_m - from_.east_m) * std::cos(alpha);
  const double delta = settings_.lookahead_m;
  const double kappa = settings_.integral_gain;
  if (kappa > 0) {
    y_int_ += dt_s * delta * e / (delta * delta + std::pow(e + kappa * y_int_, 2));
    // Bound the integral's share of the steering to the lookahead (no wind-up in turns).
    y_int_ = std::clamp(y_int_, -delta / kappa, delta / kappa);
  }
  out.course_rad = alpha - std::atan((e + kappa * y_int_) / delta);
  out.cross_track_m = e;
  out.segment = next_;
  const double along = (north_m - from_.north_m) * std::cos(alpha) + (east_m - from_.east_m) * std::sin(alpha);
  const double len = std::hypot(to.north_m - from_.north_m, to.east_m - from_.east_m);
  out.finished = next_ + 1 == waypoints_.size() && along >= len - settings_.acceptance_radius_m;
  return out;
}

}  // namespace terrlab::vehicle

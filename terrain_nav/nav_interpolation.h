#pragma once
/// The navigation solution between its samples, as terrain_nav fuses a ping at the ping's own stamp
/// (node/ping_fusion.h) and as the report and the PCRB replay it from a recording: position linear, the
/// short way across ±π in longitude, roll, pitch and heading each the short way (common/core/time_series.h).
#include <cstdint>
#include <optional>

#include "common/core/time_series.h"
#include "terrain_nav/meas.h"

namespace terrlab::nav {

/// The Nav a fraction u of the way from a to b (a at u = 0), stamped stamp_ns; its standard deviations,
/// covariance, velocity and fix count are the nearer sample's.
Nav interpolate(const Nav& a, const Nav& b, double u, std::int64_t stamp_ns);

/// The Nav at t over samples sorted by stamp (a vector or a deque): interpolated over the interval
/// (t_i-1, t_i] that holds t (OnSample::kEndsInterval, as terrain_nav always has), the latest as it is
/// (restamped t) after them, nothing before the first.
template <class Navs>
std::optional<Nav> nav_at(const Navs& navs, std::int64_t t) {
  if (navs.empty() || t < navs.front().stamp_ns) return std::nullopt;
  if (t > navs.back().stamp_ns) {
    Nav n = navs.back();
    n.stamp_ns = t;
    return n;
  }
  return value_at(
      navs, SimTime(t), [](const Nav& n) { return SimTime(n.stamp_ns); },
      [](const Nav& a, const Nav& b, double u, SimTime at) { return interpolate(a, b, u, at.count()); },
      OnSample::kEndsInterval);
}

}  // namespace terrlab::nav

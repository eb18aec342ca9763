#pragma once
/// Values between timed samples: where a time falls in a series sorted by stamp (bracket), the value
/// there (value_at), and the interpolation of what a pose is made of (a coordinate, a longitude, an
/// angle, an attitude). The one interpolator of the truth (truth_sample.h: sensor_sim, the referee) and
/// of the navigation solution (terrain_nav's pings, the report's residuals, the PCRB).
#include <algorithm>
#include <cstddef>
#include <iterator>
#include <optional>
#include <type_traits>

#include <Eigen/Geometry>

#include "common/core/rotations.h"
#include "common/core/sim_time.h"

namespace terrlab {

/// Which of its two intervals a time exactly on a sample falls in. Both give the sample back up to the
/// last bits of the interpolation; each user keeps the one its results were made with.
enum class OnSample {
  kStartsInterval,  ///< [t_i, t_i+1): fraction 0 from that sample (the truth)
  kEndsInterval,    ///< (t_i-1, t_i]: fraction 1 towards it; the first sample still starts one (the navigation)
};

/// Where t falls in a series: it lies `fraction` (in [0, 1]) of the way from samples[before] to
/// samples[after] (after == before + 1, or both the one sample there is at its only stamp).
struct Bracket {
  std::size_t before = 0;
  std::size_t after = 0;
  double fraction = 0.0;
};

/// The bracket of t in `samples` (random access, stamps strictly increasing; stamp_of(sample) gives a
/// sample's SimTime); nothing outside [first stamp, last stamp].
template <class Samples, class StampOf>
std::optional<Bracket> bracket(const Samples& samples, SimTime t, StampOf stamp_of,
                               OnSample on_sample = OnSample::kStartsInterval) {
  const auto first = std::begin(samples), last = std::end(samples);
  if (first == last || t < stamp_of(*first) || t > stamp_of(*std::prev(last))) return std::nullopt;
  // `next`: the first sample after t, or (kEndsInterval) at or after it.
  auto next = on_sample == OnSample::kStartsInterval
                  ? std::upper_bound(first, last, t, [&](SimTime v, const auto& s) { return v < stamp_of(s); })
                  : std::lower_bound(first, last, t, [&](const auto& s, SimTime v) { return stamp_of(s) < v; });
  if (next == first) ++next;  // kEndsInterval at the first stamp
  Bracket b;
  if (next == last) {  // kStartsInterval at the last stamp, or a single sample
    b.before = b.after = static_cast<std::size_t>(std::distance(first, last)) - 1;
    return b;
  }
  b.after = static_cast<std::size_t>(std::distance(first, next));
  b.before = b.after - 1;
  const SimTime t0 = stamp_of(*std::prev(next)), t1 = stamp_of(*next);
  b.fraction = static_cast<double>((t - t0).count()) / static_cast<double>((t1 - t0).count());
  return b;
}

/// The value at t: interpolate(samples[before], samples[after], fraction, t) over t's bracket (an
/// interpolation that gives `a` back at fraction 0 and `b` at 1 gives a sample at t back, up to the last
/// bits). Nothing outside the series.
template <class Samples, class StampOf, class Interpolate>
auto value_at(const Samples& samples, SimTime t, StampOf stamp_of, Interpolate interpolate,
              OnSample on_sample = OnSample::kStartsInterval)
    -> std::optional<std::decay_t<decltype(interpolate(*std::begin(samples), *std::begin(samples), 0.0, t))>> {
  const std::optional<Bracket> b = bracket(samples, t, stamp_of, on_sample);
  if (!b) return std::nullopt;
  const auto first = std::begin(samples);
  return interpolate(*std::next(first, static_cast<std::ptrdiff_t>(b->before)),
                     *std::next(first, static_cast<std::ptrdiff_t>(b->after)), b->fraction, t);
}

/// a + u (b - a): a at u = 0, b at u = 1.
inline double lerp(double a, double b, double u) { return a + u * (b - a); }
/// A longitude between a and b the short way across ±π: a + u wrap(b - a), not wrapped itself.
double lerp_longitude(double a_rad, double b_rad, double u);
/// The geodetic position a fraction u of the way from a to b: out's lat_rad and depth_m by lerp, its
/// lon_rad by lerp_longitude (any sample and result types with those three fields).
template <class Out, class Sample>
void set_position_between(Out& out, const Sample& a, const Sample& b, double u) {
  out.lat_rad = lerp(a.lat_rad, b.lat_rad, u);
  out.lon_rad = lerp_longitude(a.lon_rad, b.lon_rad, u);
  out.depth_m = lerp(a.depth_m, b.depth_m, u);
}
/// An angle between a and b the short way, wrapped to (-π, π].
double lerp_angle(double a_rad, double b_rad, double u);
/// Roll, pitch and heading each by lerp_angle: for the small steps between navigation epochs (any
/// attitude: slerp_attitude).
Euler lerp_euler(const Euler& a, const Euler& b, double u);
/// The attitude R_N_B between two ZYX attitudes by quaternion slerp, so that headings across ±π and
/// any attitude interpolate correctly.
Eigen::Quaterniond slerp_attitude(const Euler& a, const Euler& b, double u);

}  // namespace terrlab

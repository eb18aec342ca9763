#pragma once
/// Measurement decimation in space and time (paper §III.C, [14]): beams that hit the same DTM cell
/// within a ping or in consecutive pings share the DTM error, so treating them as independent makes
/// the filters overconfident. Time: a ping closer than min_interval_s to the last used ping is
/// dropped. Space: a footprint closer than min_spacing_m to a footprint kept in the last memory_s
/// is dropped (greedy, in priority order).
///
/// The combined wild-point and decimation filter (the paper's planned next step) is
/// filter_wild_points_and_decimate(): reject beams whose residual against the DTM at the current
/// estimate, relative to the ping's robust level (its neighbours), is improbable given every
/// error source including the position uncertainty; then decimate, keeping first the beams that
/// add most information (DTM slope^2 / variance).
#include <cstdint>
#include <deque>
#include <vector>

#include "common/terrain/map.h"
#include "terrain_nav/estimator.h"
#include "terrain_nav/estimator_config.h"
#include "terrain_nav/meas.h"

namespace terrlab::nav {

class Decimator {
 public:
  explicit Decimator(DecimationConfig config) : config_(config) {}
  /// Time decimation: whether the ping at `stamp_ns` is used (and remembered as the last used one).
  bool accept_ping(std::int64_t stamp_ns);
  /// Spatial decimation of `meas` whose vehicle is at `p_NE` (map frame); `priority` (one per
  /// beam, higher first) orders the greedy choice, nullptr = beam order.
  void thin(Meas& meas, const terrain::NorthEast& p_NE, const std::vector<double>* priority = nullptr);
  std::size_t dropped_pings() const { return dropped_pings_; }
  std::size_t dropped_beams() const { return dropped_beams_; }

 private:
  struct Kept {
    double north_m, east_m;
    std::int64_t stamp_ns;
  };
  DecimationConfig config_;
  std::deque<Kept> kept_;
  std::int64_t last_ns_ = 0;
  bool has_last_ = false;
  std::size_t dropped_pings_ = 0, dropped_beams_ = 0;
};

/// The combined wild-point and decimation filter; returns the number of beams rejected as wild.
/// `estimate`: the filter's current belief (its delta and covariance enter the residual's std).
std::size_t filter_wild_points_and_decimate(Meas& meas, const terrain::Map& map, const Estimate& estimate,
                                            const WildPointConfig& wild, Decimator* decimator);

}  // namespace terrlab::nav

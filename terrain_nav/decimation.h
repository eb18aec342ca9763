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
#include <limits>
#include <map>
#include <string>
#include <string_view>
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
  /// beam, higher first) orders the greedy choice, nullptr = beam order. Kept footprints stamped before
  /// `forget_before_ns` are forgotten first (TERCOM: the memory never reaches past the batch's first ping).
  void thin(Meas& meas, const terrain::NorthEast& p_NE, const std::vector<double>* priority = nullptr,
            std::int64_t forget_before_ns = std::numeric_limits<std::int64_t>::min());
  /// The greedy choice over the beams `order` of `meas` only (in that order): keep[i] set for the kept
  /// ones, the others left as they are. Footprints are remembered as in thin().
  void thin_subset(const Meas& meas, const terrain::NorthEast& p_NE, const std::vector<std::size_t>& order,
                   std::vector<bool>& keep, std::int64_t forget_before_ns = std::numeric_limits<std::int64_t>::min());
  const DecimationConfig& config() const { return config_; }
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

/// One Decimator per sensor of an estimator (issue 15): each sensor its own time decimation, its own
/// memory of kept footprints, with its own configuration (EstimatorConfig::decimation_for). A sensor's
/// slot is its index here: the estimator's `sensors:` in their order, then others as they first ping.
class SensorDecimators {
 public:
  explicit SensorDecimators(const EstimatorConfig& config);
  /// The slot of `sensor`, registered (with its decimation) when new.
  int slot(std::string_view sensor);
  Decimator& at(int slot) { return decimators_.at(static_cast<std::size_t>(slot)); }
  const Decimator& at(int slot) const { return decimators_.at(static_cast<std::size_t>(slot)); }
  const std::string& name(int slot) const { return names_.at(static_cast<std::size_t>(slot)); }
  int size() const { return static_cast<int>(names_.size()); }
  /// Spatial decimation of every sensor's beams of `meas` (vehicle at `p_NE`) by its own Decimator, each
  /// in `priority` order (one per beam, higher first); forget_before_ns as in Decimator::thin.
  void thin(Meas& meas, const terrain::NorthEast& p_NE, const std::vector<double>& priority,
            std::int64_t forget_before_ns = std::numeric_limits<std::int64_t>::min());
  /// Totals over the sensors.
  std::size_t dropped_pings() const;
  std::size_t dropped_beams() const;

 private:
  DecimationConfig flat_;
  std::map<std::string, DecimationConfig, std::less<>> per_sensor_;
  std::vector<std::string> names_;
  std::vector<Decimator> decimators_;
};

/// Where spatial decimation's memory of kept footprints starts for `meas`: TERCOM forgets its past with
/// every batch (the stamp of the batch's first ping), the others remember everything (the lowest int64).
std::int64_t decimation_memory_start_ns(const EstimatorConfig& config, const Meas& meas);

/// The combined wild-point and decimation filter; returns the number of beams rejected as wild.
/// `estimate`: the filter's current belief (its delta and covariance enter the residual's std).
/// Every beam of `meas` is one group: one robust level, one Decimator.
std::size_t filter_wild_points_and_decimate(Meas& meas, const terrain::Map& map, const Estimate& estimate,
                                            const WildPointConfig& wild, Decimator* decimator);
/// Per sensor (MeasBeam::sensor_slot, which must be a slot of `decimators`): each sensor's beams are
/// judged against their own robust level and thinned by their own sensor's Decimator (`forget_before_ns`:
/// see Decimator::thin). `wild.enabled` false: decimation only.
std::size_t filter_wild_points_and_decimate(Meas& meas, const terrain::Map& map, const Estimate& estimate,
                                            const WildPointConfig& wild, SensorDecimators& decimators,
                                            std::int64_t forget_before_ns = std::numeric_limits<std::int64_t>::min());

}  // namespace terrlab::nav

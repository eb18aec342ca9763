#pragma once
/// The terrain_nav node's step logic on the core's types (no DDS, no messages): it fuses each ping with the
/// navigation solution interpolated to the ping's stamp and runs the TerrainNavigator.
///
/// Per lockstep step (inputs stamped <= t_{k-1}), in this order:
///   add_sensor()  every SensorInfo released (a later one for the same sensor replaces it);
///   add_nav()     every NavSolution released, in stamp order: between two consecutive samples the
///                 navigator sees the pair (drift from nav) and, when the INS fused a fix in between
///                 (fixes_accepted changed), the jump beyond what the velocity explains;
///   add_ping()    every ping released (pings of sensors the estimator does not use are dropped);
///   fuse(t_{k-1}) the held pings that can be fused now, oldest first. A ping waits for the first Nav
///                 stamped at or after it (interpolation, not extrapolation), unless the navigation has been
///                 quiet for kMaxNavGapNs: then the latest Nav is used as is. A ping before the first Nav, or
///                 of a sensor without SensorInfo, is counted and dropped. Each fix the navigator returns
///                 comes out with a snapshot of the estimator when it updated and snapshot_interval_s has
///                 passed since the last snapshot (the first updated fix always has one).
/// Nav samples older than the one before the oldest held ping (or before t_{k-1}) are forgotten.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "terrain_nav/estimator.h"
#include "terrain_nav/estimator_config.h"
#include "terrain_nav/meas.h"
#include "terrain_nav/terrain_navigator.h"

namespace terrlab::nav {

/// The node's own counters (the navigator counts the rest).
struct PingFusionCounters {
  std::size_t pings = 0;                 ///< pings taken off the hold-back queue
  std::size_t fixes = 0;
  std::size_t snapshots = 0;
  std::size_t pings_without_nav = 0;     ///< stamped before the first Nav
  std::size_t pings_unknown_sensor = 0;  ///< no SensorInfo for its sensor yet
  std::size_t navigation_jumps = 0;
};

/// A fix and, at the snapshot cadence, the estimator's state right after it.
struct FusedPing {
  Fix fix;
  std::optional<Snapshot> snapshot;
};

class PingFusion {
 public:
  /// A ping this long after the latest Nav uses that Nav as is (the navigation has gone quiet).
  static constexpr std::int64_t kMaxNavGapNs = 1'000'000'000;

  /// Builds the navigator (throws what TerrainNavigator throws).
  PingFusion(const EstimatorConfig& config, std::shared_ptr<const terrain::Map> map);
  PingFusion(const PingFusion&) = delete;
  PingFusion& operator=(const PingFusion&) = delete;

  void add_sensor(const std::string& sensor, const SensorModel& model);
  void add_nav(const Nav& nav);
  void add_ping(Bat ping);
  /// The fixes of the pings that can be fused at a step whose inputs end at t_prev_ns.
  std::vector<FusedPing> fuse(std::int64_t t_prev_ns);

  const PingFusionCounters& counters() const { return counters_; }
  const TerrainNavigator& navigator() const { return navigator_; }
  /// Pings held back, waiting for the Nav after them.
  std::size_t held_pings() const { return pending_.size(); }
  /// Nav samples kept for interpolation (nav_interpolation.h).
  std::size_t kept_navs() const { return navs_.size(); }

 private:
  EstimatorConfig config_;
  std::shared_ptr<const terrain::Map> map_;
  TerrainNavigator navigator_;
  std::map<std::string, SensorModel> sensors_;
  std::deque<Nav> navs_;
  std::deque<Bat> pending_;
  PingFusionCounters counters_;
  std::int64_t last_snapshot_ns_ = -1;
  std::int64_t snapshot_every_ns_;
};

}  // namespace terrlab::nav

#pragma once
/// The front of an estimator's processing (paper §II.B), shared by TerrainNavigator and the PCRB's replay
/// of it (pcrb.h) so that both take exactly the same pings: the order check, the drift accumulated
/// between pings (drift_covariance), time decimation (per sensor), Meas fusion and batching.
#include <cstdint>
#include <deque>
#include <utility>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "terrain_nav/batch_processor.h"
#include "terrain_nav/decimation.h"
#include "terrain_nav/estimator_config.h"
#include "terrain_nav/meas.h"

namespace terrlab::nav {

/// The estimator's drift model between two navigation solutions (estimator_config.h `drift:`): per
/// horizontal axis a random walk in time (std_m_per_sqrt_s^2 dt) plus (pct_of_distance/100 d)^2 of the
/// distance d run; the depth bias drifts with 1 % of that. North/east/down covariance, m^2.
Eigen::Matrix3d drift_covariance(const EstimatorConfig& config, const Nav& from, const Nav& to);

class PingIntake {
 public:
  enum class Outcome {
    kBatch,         ///< a complete batch (Meas) for the estimator
    kCollecting,    ///< the ping went into a batch still being collected
    kBadNav,        ///< a NaN in Nav
    kOutOfOrder,    ///< older than the last ping, or the same sensor's ping again
    kDecimated,     ///< dropped by time decimation
    kNoValidBeams,  ///< the ping had no valid beam
  };

  explicit PingIntake(const EstimatorConfig& config)
      : config_(config), batch_(config.batch_pings, config.batch_distance_m), decimators_(config) {}

  /// One ping with the navigation solution at its stamp. `first` is set when this is the first ping that
  /// passed the order check (the caller starts its prior from `nav` then). A complete batch is put in
  /// `meas` (Outcome::kBatch).
  Outcome add(const Nav& nav, const Bat& bat, const SensorModel& sensor, bool& first, std::optional<Meas>& meas);
  /// The drift accumulated since the last call (the estimator's prediction), reset to zero.
  Eigen::Matrix3d take_drift();
  /// The navigation solution jumped: the batch and the last navigation solution follow it.
  void navigation_jump(const Eigen::Vector2d& jump_NE_m);
  /// Two consecutive navigation samples (every one the INS publishes): with drift.from_nav, their
  /// covariance growth is the drift; across a fix (fixes_accepted changed, the covariance fell) the
  /// growth rate of the last interval without one stands in.
  void navigation_sample(const Nav& prev, const Nav& next);

  bool started() const { return started_; }
  const Nav& last_nav() const { return last_nav_; }
  /// Each sensor's decimation (time here, space in filter_wild_points_and_decimate); a ping's beams carry
  /// its sensor's slot (MeasBeam::sensor_slot).
  SensorDecimators& decimators() { return decimators_; }
  const SensorDecimators& decimators() const { return decimators_; }

 private:
  EstimatorConfig config_;
  BatchProcessor batch_;
  SensorDecimators decimators_;
  bool started_ = false;
  std::int64_t last_ping_ns_ = 0;
  bool has_last_ping_ = false;
  std::string last_sensor_;
  Nav last_nav_;
  Eigen::Matrix3d pending_Q_ = Eigen::Matrix3d::Zero();
  /// drift.from_nav: the navigation's cumulative covariance growth at its sample stamps, so the drift
  /// between two pings is the growth between their stamps whenever the samples arrive (live or replayed).
  std::deque<std::pair<std::int64_t, Eigen::Matrix2d>> growth_m2_;
  Eigen::Matrix2d nav_growth_rate_m2_s_ = Eigen::Matrix2d::Zero();
  std::int64_t drift_from_ns_ = 0;
  Eigen::Matrix2d growth_at(std::int64_t t_ns) const;
};

}  // namespace terrlab::nav

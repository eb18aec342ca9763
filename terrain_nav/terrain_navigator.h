#pragma once
/// The processing engine around one estimator (paper §II.B, Figure 1): Nav + Bat -> Meas fusion,
/// time decimation, batching, the wild-point / decimation filter, the drift model, then the
/// estimator's predict and update; out comes TerrLab's Pos as a geodetic fix with a 3x3 covariance.
///
/// Input checks happen here and in Estimator::update: a NaN in Nav, a ping stamp before the
/// previous one (or equal to it from the same sensor), a ping without a valid beam, or beams all off the map are skipped and counted
/// (counters()); processing continues with the next ping.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "common/terrain/map.h"
#include "terrain_nav/batch_processor.h"
#include "terrain_nav/decimation.h"
#include "terrain_nav/estimator.h"
#include "terrain_nav/meas.h"

namespace terrlab::nav {

/// The estimator's drift model between two navigation solutions (estimator_config.h `drift:`): per
/// horizontal axis a random walk in time (std_m_per_sqrt_s^2 dt) plus (pct_of_distance/100 d)^2 of the
/// distance d run; the depth bias drifts with 1 % of that. North/east/down covariance, m^2.
Eigen::Matrix3d drift_covariance(const EstimatorConfig& config, const Nav& from, const Nav& to);

/// The jump of the navigation solution between two consecutive samples when the INS fused a fix in
/// between (fixes_accepted changed): the position change in `frame` beyond what the mean velocity
/// explains. nullopt when no fix was fused.
std::optional<Eigen::Vector2d> navigation_jump_between(const Nav& prev, const Nav& next, const terrain::LocalFrame& frame);

/// TerrLab's Pos: the corrected position with covariance (N, E, D).
struct Fix {
  std::int64_t stamp_ns = 0;
  double lat_rad = 0, lon_rad = 0, depth_m = 0;
  Eigen::Matrix3d cov_NED_m2 = Eigen::Matrix3d::Zero();
  Estimate estimate;       ///< the estimator's navigation-error estimate
  bool updated = false;    ///< false: the ping was skipped (estimate unchanged, status may say why)
};

class TerrainNavigator {
 public:
  TerrainNavigator(const EstimatorConfig& config, std::shared_ptr<const terrain::Map> map);
  TerrainNavigator(const TerrainNavigator&) = delete;
  TerrainNavigator& operator=(const TerrainNavigator&) = delete;

  /// One ping and the navigation solution at its stamp. Returns a fix after each estimator update
  /// (or skipped update of a complete batch); nothing while a batch is being collected or a ping
  /// is decimated away or skipped before the estimator.
  std::optional<Fix> process(const Nav& nav, const Bat& bat, const SensorModel& sensor);

  /// The navigation solution jumped (e.g. the INS fused a fix): see Estimator::navigation_jump.
  void navigation_jump(const Eigen::Vector2d& jump_NE_m) {
    if (!initialised_ || !jump_NE_m.allFinite()) return;
    estimator_->navigation_jump(jump_NE_m);
    batch_.navigation_jump(jump_NE_m.x(), jump_NE_m.y());
    shift_last_nav(jump_NE_m);
  }

  const Estimator& estimator() const { return *estimator_; }
  Estimator& estimator() { return *estimator_; }
  /// The estimator's counters plus the pings this engine skipped itself.
  Counters counters() const;
  std::size_t wild_points() const { return wild_points_; }
  const Decimator& decimator() const { return decimator_; }
  bool initialised() const { return initialised_; }

 private:
  Fix make_fix(const Meas& meas, bool updated) const;
  void shift_last_nav(const Eigen::Vector2d& jump_NE_m);
  EstimatorConfig config_;
  std::shared_ptr<const terrain::Map> map_;
  std::unique_ptr<Estimator> estimator_;
  BatchProcessor batch_;
  Decimator decimator_;
  Counters own_;
  bool initialised_ = false;
  std::int64_t last_ping_ns_ = 0;
  bool has_last_ping_ = false;
  std::string last_sensor_;
  Nav last_nav_;
  Eigen::Matrix3d pending_Q_ = Eigen::Matrix3d::Zero();
  std::size_t wild_points_ = 0;
};

}  // namespace terrlab::nav

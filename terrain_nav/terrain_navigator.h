#pragma once
/// The processing engine around one estimator (paper §II.B, Figure 1): Nav + Bat -> Meas fusion,
/// time decimation, batching, the wild-point / decimation filter, the drift model, then the
/// estimator's predict and update; out comes TerrLab's Pos as a geodetic fix with a 3x3 covariance.
///
/// Input checks happen here and in Estimator::update: a NaN in Nav, a ping stamp before the
/// previous one (or equal to it from the same sensor), a ping without a valid beam, or beams all off the map are skipped and counted
/// (counters()); processing continues with the next ping.
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "common/terrain/map.h"
#include "terrain_nav/batch_processor.h"
#include "terrain_nav/beam_model.h"
#include "terrain_nav/decimation.h"
#include "terrain_nav/estimator.h"
#include "terrain_nav/information_increment.h"
#include "terrain_nav/meas.h"
#include "terrain_nav/ping_intake.h"

namespace terrlab::nav {

/// The jump of the navigation solution between two consecutive samples when the INS fused a fix in
/// between (fixes_accepted changed): the position change in `frame` beyond what the mean velocity
/// explains. nullopt when no fix was fused.
std::optional<Eigen::Vector2d> navigation_jump_between(const Nav& prev, const Nav& next, const terrain::LocalFrame& frame);

/// What of a fix an aided INS may fuse (PositionFix.kind).
enum class FixKind { kRecursive, kIndependent, kPosterior, kFeedback };

/// TerrLab's Pos: the corrected position with covariance (N, E, D), and what an aided INS may fuse of it.
struct Fix {
  std::int64_t stamp_ns = 0;
  double lat_rad = 0, lon_rad = 0, depth_m = 0;
  Eigen::Matrix3d cov_NED_m2 = Eigen::Matrix3d::Zero();  ///< symmetric by construction
  Estimate estimate;       ///< the estimator's navigation-error estimate
  bool updated = false;    ///< false: the ping was skipped (estimate unchanged, status may say why)
  FixKind kind = FixKind::kRecursive;
  /// kRecursive: the information new since the last increment, at inc_lat/lon (none: nothing new).
  std::optional<InformationIncrement> increment;
  double inc_lat_rad = 0, inc_lon_rad = 0;
  double mass_outside_main_mode = 0;  ///< multimodality.h
  bool multimodal = false;            ///< above config.max_mass_outside_mode: nothing may be fused
  std::size_t reinitialisations = 0;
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
    if (!intake_.started() || !jump_NE_m.allFinite()) return;
    estimator_->navigation_jump(jump_NE_m);
    intake_.navigation_jump(jump_NE_m);
    information_.navigation_jump(jump_NE_m);
    beam_model_.navigation_jump(jump_NE_m);
  }

  /// Two consecutive navigation samples (PingIntake::navigation_sample: drift.from_nav).
  void navigation_sample(const Nav& prev, const Nav& next) { intake_.navigation_sample(prev, next); }

  const Estimator& estimator() const { return *estimator_; }
  /// Times the filter found itself lost (health check, estimator_config.h) and restarted.
  std::size_t reinitialisations() const { return reinitialisations_; }
  /// Fixes flagged multimodal.
  std::size_t multimodal_fixes() const { return multimodal_fixes_; }
  Estimator& estimator() { return *estimator_; }
  /// The estimator's counters plus the pings this engine skipped itself.
  Counters counters() const;
  std::size_t wild_points() const { return wild_points_; }
  /// Each sensor's decimation (their dropped_pings / dropped_beams totals: the node's counters).
  const SensorDecimators& decimators() const { return intake_.decimators(); }
  /// Beams that entered an applied estimator update, per sensor (after decimation and the wild-point
  /// filter), every sensor of `sensors:` listed (in that order) even when none of its beams was used.
  std::vector<std::pair<std::string, std::size_t>> beams_used_by_sensor() const;
  bool initialised() const { return intake_.started(); }

 private:
  Fix make_fix(const Meas& meas, bool updated) const;
  /// Health after an applied update: true when the filter was re-initialised.
  bool check_health(const UpdateReport& rep);
  void reinitialise();
  EstimatorConfig config_;
  std::shared_ptr<const terrain::Map> map_;
  std::unique_ptr<Estimator> estimator_;
  PingIntake intake_;
  Counters own_;
  std::size_t wild_points_ = 0;
  std::vector<std::size_t> beams_used_slot_;  ///< by SensorDecimators slot
  InformationAccumulator information_;
  BeamModel beam_model_;
  std::deque<std::pair<double, std::size_t>> fit_window_;  ///< per applied update: chi2 sum, beams
  std::size_t reinitialisations_ = 0;
  Eigen::Matrix2d first_prior_cov_NE_m2_ = Eigen::Matrix2d::Zero();  ///< the prior of the first ping
  std::size_t multimodal_fixes_ = 0;
};

}  // namespace terrlab::nav

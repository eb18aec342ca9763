#pragma once
/// The algorithm interface of TerrLab (paper §II.B): every estimator gets the same Meas and the
/// Map and must deliver the vehicle position (3D, with covariance) after each call.
///
/// State convention: estimators estimate the navigation error delta = p_true - p_nav (north, east,
/// and for 3D filters the depth bias) relative to the navigation solution of the Meas; the Meas is
/// always relative to the current navigation solution (batch_processor.h), so between updates
/// the error only drifts (predict) and is never translated.
///
/// Call order: reset(prior) once, then any sequence of predict(Q) and update(meas, map); estimate()
/// and snapshot() at any time after reset. update() never throws on bad data: a ping that cannot
/// be used (no valid beam, non-finite Nav, stamp before the last one, no coverage) is skipped,
/// counted in counters() and reported in UpdateReport; the filter keeps running.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "common/terrain/map.h"
#include "terrain_nav/estimator_config.h"
#include "terrain_nav/meas.h"

namespace terrlab::nav {

enum class FixStatus { kInitialising, kConverged, kDiverged, kNoCoverage };
const char* to_string(FixStatus s);

/// The a priori navigation error PDF: Gaussian about mean_N_m (usually 0).
struct Prior {
  Eigen::Vector2d mean_NE_m = Eigen::Vector2d::Zero();
  Eigen::Matrix2d cov_NE_m2 = Eigen::Matrix2d::Identity() * 1e4;
  double depth_std_m = 2.0;  ///< 3D filters: depth bias prior
};

/// TerrLab's Pos, in navigation-error form.
struct Estimate {
  Eigen::Vector2d delta_NE_m = Eigen::Vector2d::Zero();  ///< p_true - p_nav, north/east
  Eigen::Matrix2d cov_NE_m2 = Eigen::Matrix2d::Zero();
  double depth_bias_m = 0.0;      ///< measured - DTM depth (= vehicle depth error for 3D filters)
  double depth_bias_std_m = 0.0;
  bool depth_is_state = false;    ///< 3D filter: bias is a state, correlated with delta below
  Eigen::Vector2d cov_NE_bias = Eigen::Vector2d::Zero();  ///< cross covariance delta x bias
  FixStatus status = FixStatus::kInitialising;
  std::size_t beams_used = 0;
};

struct Counters {
  std::size_t updates = 0;
  std::size_t skipped_no_valid_beams = 0;
  std::size_t skipped_off_map = 0;
  std::size_t skipped_bad_nav = 0;
  std::size_t skipped_out_of_order = 0;
  std::size_t resamples = 0;  ///< particle filters
  /// Beams whose footprint (placed at the estimate before the update) fell in a hole of the DTM:
  /// every filter skips a beam for each hypothesis where the Map answers no data, never reads it.
  std::size_t beams_in_dtm_holes = 0;
  /// Beams whose footprint (at the same estimate) fell off the DTM's outer edge: skipped the same way.
  std::size_t beams_off_dtm = 0;
  std::size_t skipped() const {
    return skipped_no_valid_beams + skipped_off_map + skipped_bad_nav + skipped_out_of_order;
  }
};

struct UpdateReport {
  bool applied = false;
  std::string skipped;        ///< why not applied ("" if applied)
  std::size_t beams_used = 0;
  double chi2_per_beam = 0.0; ///< fit at the estimate (status logic)
  std::size_t beams_in_dtm_holes = 0;  ///< at the estimate before the update (Counters)
  std::size_t beams_off_dtm = 0;       ///< the same, off the DTM's edge
};

/// A picture of the belief (FilterSnapshot): a density grid or a particle cloud, in delta space.
struct Snapshot {
  bool is_grid = true;
  terrain::OffsetGrid cells;   ///< where the density's cells are (is_grid): n_north rows by n_east columns
  std::vector<float> density;  ///< per m^2, row-major, row 0 south
  std::vector<float> north_m, east_m, weight;
};

/// Base of every estimator: input checks, counting, status; subclasses implement do_*.
class Estimator {
 public:
  explicit Estimator(EstimatorConfig config);
  virtual ~Estimator() = default;
  Estimator(const Estimator&) = delete;
  Estimator& operator=(const Estimator&) = delete;

  const EstimatorConfig& config() const { return config_; }
  std::string_view algorithm() const { return to_string(config_.algorithm); }

  /// Starts from the prior. Throws std::invalid_argument when the prior's 3 sigma exceeds the
  /// window (a configuration error) or the covariance is not positive definite.
  void reset(const Prior& prior);
  /// Navigation error drift since the last call (north/east/down covariance, m^2).
  void predict(const Eigen::Matrix3d& Q_N_m2);
  /// Measurement update; see the class comment for what is skipped.
  UpdateReport update(const Meas& meas, const terrain::Map& map);

  Estimate estimate() const;
  virtual Snapshot snapshot() const = 0;
  /// The navigation solution jumped by `jump_NE_m` without the vehicle moving (an aided INS took a
  /// fix, a reset): the error delta = p_true - p_nav moves by -jump. Belief kept, only translated.
  void navigation_jump(const Eigen::Vector2d& jump_NE_m) {
    if (jump_NE_m.allFinite()) do_shift(-jump_NE_m);
  }
  const Counters& counters() const { return counters_; }
  /// The navigation solution's own horizontal covariance at the newest ping, given before each update
  /// (TERCOM sizes its search window from it, tercom.h); the other estimators ignore it.
  virtual void set_navigation_covariance(const Eigen::Matrix2d& /*cov_NE_m2*/) {}
  /// Process noise the filter adds inside its update rather than in predict() (the particle filters'
  /// noise floor): part of its prediction, so the belief before an update is estimate() widened by it.
  virtual Eigen::Matrix2d update_process_noise_NE_m2() const { return Eigen::Matrix2d::Zero(); }

 protected:
  virtual void do_reset(const Prior& prior) = 0;
  virtual void do_predict(const Eigen::Matrix3d& Q_N_m2) = 0;
  /// Returns applied=false with a reason "off map" when no hypothesis had any beam on the map.
  virtual UpdateReport do_update(const Meas& meas, const terrain::Map& map) = 0;
  virtual Estimate do_estimate() const = 0;
  /// Adds `d` to every hypothesis of delta.
  virtual void do_shift(const Eigen::Vector2d& d) = 0;

  EstimatorConfig config_;
  Counters counters_;

 private:
  std::int64_t last_stamp_ns_ = 0;
  bool has_stamp_ = false;
  bool reset_done_ = false;
  bool last_off_map_ = false;
  int high_chi2_run_ = 0;
  terrain::MapSamples hole_samples_;
  std::vector<terrain::NorthEast> hole_points_;
};

/// The estimator of a configuration (validated first; throws std::invalid_argument).
std::unique_ptr<Estimator> make_estimator(const EstimatorConfig& config);

}  // namespace terrlab::nav

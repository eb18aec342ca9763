#pragma once
/// Posterior Cramér-Rao bound (PCRB) of terrain navigation along the true track (Bergman, Ljung and
/// Gustafsson, "Terrain navigation using Bayesian statistics", IEEE Control Systems 1999), computed with
/// Tichavský, Muravchik and Nehorai's recursion (IEEE Trans. Signal Processing 46(5), 1998).
///
/// The model is the estimator's own: the navigation error x = delta (north, east; plus the depth bias
/// for the 3D filters) follows x_{k+1} = x_k + w_k, w_k ~ N(0, Q_k) with Q_k the configured drift
/// between updates (drift_covariance), x_0 ~ N(0, P_0) the configured prior; each beam b measures the DTM
/// at its footprint with variance sigma_b^2. For F = I Tichavský's recursion
///   J_{k+1} = D22 - D21 (J_k + D11)^-1 D12,  D11 = Q^-1, D12 = D21^T = -Q^-1, D22 = Q^-1 + J_z
/// reduces (matrix inversion lemma) to
///   J_0 = P_0^-1,  J_{k+1} = (J_k^-1 + Q_k)^-1 + J_z,k,  J_z,k = sum_b c h_b h_b^T / sigma_b^2,
/// with h_b = [dh/dn, dh/de, 1 (3D filters)] the DTM gradient at the TRUE footprint (the expectation
/// over the measurement noise, conditioned on the true track) and c = 1 for Gaussian
/// errors or (nu + 1) / (nu + 3) for a Student-t of scale sigma_b. The bound is J^-1: no estimator with
/// that prior, drift and those beams can have a smaller error covariance (on average over tracks).
///
/// sigma_b^2 is what the estimator uses: Meas fusion's depth variance (sensor model eq. (9), attitude and
/// vehicle depth, eq. (5)), plus the Map's std_m at the footprint (eq. (6)), plus extra_std_m^2. The beams
/// are the estimator's: its sensors, time decimation and batches (one update a batch), spatial decimation
/// (the same greedy thinning of the footprints as the navigation places them, prioritised by
/// slope^2/variance at the true footprints); wild-point
/// rejection is not applied (the bound assumes every beam is a good one). Relative profiles (paper §V.D)
/// treat each update's level as an unknown nuisance: J_z is the Schur complement with that level removed
/// (exact for relative_mean, used for relative_median too).
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "common/terrain/map.h"
#include "terrain_nav/estimator_config.h"
#include "terrain_nav/meas.h"
#include "terrain_nav/beam_model.h"
#include "terrain_nav/ping_intake.h"

namespace terrlab::nav {

/// Tichavský's recursion for a random-walk state (F = I) in information form; state (north, east,
/// depth bias). Call order: reset(P0), then any sequence of predict(Q) and update(J_z).
class PcrbRecursion {
 public:
  /// Starts from the prior covariance; false (and nothing changed) when it is not positive definite.
  bool reset(const Eigen::Matrix3d& P0);
  /// J <- (J^-1 + Q)^-1.
  void predict(const Eigen::Matrix3d& Q);
  /// J <- J + J_z (the measurement's Fisher information).
  void update(const Eigen::Matrix3d& J_z) { J_ += J_z; }
  const Eigen::Matrix3d& information() const { return J_; }
  /// The bound J^-1.
  Eigen::Matrix3d bound() const;

 private:
  Eigen::Matrix3d J_ = Eigen::Matrix3d::Identity();
};

/// Fisher information of one update's beams about (north, east, depth bias), at the true vehicle
/// position p_true_NE (the Map's frame): footprints p_true + d_N of each beam.
/// The slope bins of the calibration (the referee's: under 0.1, 0.1-0.3, above 0.3).
inline constexpr int kSlopeBins = 3;
int slope_bin(double slope);

struct BeamInformation {
  Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
  std::size_t beams = 0;          ///< beams that contributed
  std::size_t off_map = 0;        ///< footprints outside the DTM or on a hole: no information
  std::size_t no_gradient = 0;    ///< on the DTM but the Map gave no finite gradient: bound unknown
  /// The measurement model's calibration at the truth: with the vehicle where it truly is, the residual
  /// e_b = measured bottom depth - the filters' DTM at the footprint has the variance the filters claim
  /// (R = diag(var_b) + c 1 1^T with the common level c, as the likelihood integrates it) if the model is
  /// right, whatever the filter does: nis = e^T R^-1 e has mean `beams`. Above: the filters are told the
  /// beams are better than they are; below: worse. It does not see errors that repeat from update to
  /// update (DTM nodes read again); the NEES does. PcrbTracker takes it before the shared-node inflation
  /// (beam_model.h part 5): each beam's own variance is judged, not the weighting of correlated beams.
  double nis = 0.0;
  /// Its degrees of freedom: `beams`, less one where the level is a nuisance of each update (relative profiles).
  double nis_dof = 0.0;
  /// Per slope bin (|gradient| at the footprint): sum of e_b^2 / (var_b + c) and the beams.
  std::array<double, kSlopeBins> z2_sum{};
  std::array<std::size_t, kSlopeBins> z2_beams{};
  double residual_sum_m = 0.0;    ///< sum of e_b (the sign of a bias)
};

/// `config` gives extra_std_m, the pdf (Gaussian / Student-t), the profile mode and whether the depth
/// bias is a state (pmf3d, pf3d). `map` gives the variance (its std_m) and where the DTM has data;
/// `gradient_map`, when given, the slope: the DTM without its node noise (the truth on the DTM's grid).
/// The filters' map carries the node noise as a variance, and its noisy slopes are no information about
/// the seabed: on a flat plain with 0.5 m node noise at 10 m spacing they alone made a 6 m "bound".
BeamInformation beam_information(const Meas& meas, const terrain::NorthEast& p_true_NE, const terrain::Map& map,
                                 const EstimatorConfig& config, const terrain::Map* gradient_map = nullptr);

/// The bound at one update of the estimator.
struct PcrbEpoch {
  std::int64_t stamp_ns = 0;
  Eigen::Matrix2d bound_NE_m2 = Eigen::Matrix2d::Zero();  ///< horizontal block of J^-1
  std::size_t beams = 0;                                  ///< beams that contributed at this update
  /// The update's calibration at the truth (BeamInformation).
  double nis_at_truth = 0.0;
  double nis_dof = 0.0;
  std::array<double, kSlopeBins> z2_sum{};
  std::array<std::size_t, kSlopeBins> z2_beams{};
  double residual_sum_m = 0.0;
};

/// The PCRB of one estimator along the true track: TerrainNavigator's processing (the same input
/// checks, prior, drift, time decimation, batching and spatial thinning) with the filter replaced by
/// the recursion. Feed it what the estimator got, in the same order: each ping with the navigation
/// solution at its stamp and the TRUE horizontal position at that stamp, and the navigation jumps.
class PcrbTracker {
 public:
  /// gradient_map: see beam_information (nullptr: the slopes of `map`).
  PcrbTracker(const EstimatorConfig& config, std::shared_ptr<const terrain::Map> map,
              std::shared_ptr<const terrain::Map> gradient_map = nullptr);
  PcrbTracker(const PcrbTracker&) = delete;
  PcrbTracker& operator=(const PcrbTracker&) = delete;

  /// Returns the bound after each update the estimator would make (every complete batch that keeps a
  /// beam), nothing otherwise. After computable() turned false it returns nothing.
  std::optional<PcrbEpoch> process(const Nav& nav, const Bat& bat, const SensorModel& sensor,
                                   const terrain::NorthEast& p_true_NE);
  /// The navigation solution jumped (TerrainNavigator::navigation_jump): the batch and the drift's
  /// distance follow it; the bound itself is unchanged (a known shift carries no information).
  void navigation_jump(const Eigen::Vector2d& jump_NE_m);
  /// Two consecutive navigation samples (PingIntake::navigation_sample: drift.from_nav).
  void navigation_sample(const Nav& prev, const Nav& next) { intake_.navigation_sample(prev, next); }

  /// False once the bound cannot be computed: a footprint on the DTM without a finite gradient, or a
  /// prior covariance that is not positive definite. problem() says which.
  bool computable() const { return problem_.empty(); }
  const std::string& problem() const { return problem_; }
  std::size_t updates() const { return updates_; }
  std::size_t off_map_beams() const { return off_map_; }

 private:
  EstimatorConfig config_;
  std::shared_ptr<const terrain::Map> map_;
  std::shared_ptr<const terrain::Map> gradient_map_;
  PcrbRecursion recursion_;
  PingIntake intake_;  ///< the estimator's own front end: the same pings, drift and batches
  BeamModel beam_model_;
  std::string problem_;
  std::size_t updates_ = 0, off_map_ = 0;
};

}  // namespace terrlab::nav

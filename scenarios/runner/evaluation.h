#pragma once
/// Navigation errors against truth (DESIGN.md section 8): each estimate is compared with the truth
/// interpolated at the estimate's own stamp; horizontal NEES uses the estimate's 2x2 north-east covariance.
///
/// The referee's rules (issue 13): accuracy and consistency are judged after a fixed burn-in
/// (`evaluation.burn_in_s`), never after a moment chosen from the errors themselves; convergence needs
/// the estimator's own claim (1-sigma major axis under `evaluation.converged_sigma_m`) and the truth
/// (NEES under chi-square(2) at 0.999) to hold together for a while. One run's NEES statistics describe
/// that run; whether a covariance is honest is the ensemble's verdict over seeds (ensemble_nees.h).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "common/core/truth_sample.h"

namespace terrlab::eval {

struct EstimateSample {
  int64_t t_ns = 0;
  double lat_rad = 0, lon_rad = 0, depth_m = 0;
  Eigen::Matrix2d cov_NE_m2 = Eigen::Matrix2d::Zero();
};

struct ErrorSample {
  int64_t t_ns = 0;
  double north_m = 0, east_m = 0, down_m = 0;  ///< estimate minus truth
  double horizontal_m = 0;
  double sigma_horizontal_m = 0;  ///< sqrt(trace of the horizontal covariance)
  double nees = 0;                ///< e^T P^-1 e over north/east; NaN when P is singular
  double sigma_major_m = 0;       ///< sqrt(largest eigenvalue of the horizontal covariance)
};

/// The scenario's `evaluation:` section.
struct EvaluationConfig {
  double burn_in_s = 300.0;          ///< accuracy and consistency from this time on
  double converged_sigma_m = 10.0;   ///< claimed 1-sigma major axis under which an estimator says it has converged
  double converged_hold_s = 60.0;    ///< claim and NEES must hold this long to count as convergence
  double divergence_sigma = 5.0;     ///< a claimed-converged estimate this many sigma off (Mahalanobis)...
  double divergence_hold_s = 10.0;   ///< ...for this long is a divergence event
};

struct EstimateMetrics {
  // Over the whole run.
  uint64_t fixes = 0;
  double rms_horizontal_error_m = 0;
  double cep50_m = 0;
  double cep95_m = 0;
  double final_horizontal_error_m = 0;
  /// First epoch from which, for converged_hold_s, the claimed 1-sigma major axis stays under
  /// converged_sigma_m and the NEES under kNees2P999; nullopt when that never happens.
  std::optional<double> convergence_time_s;
  /// Stretches of at least divergence_hold_s in which the estimator claimed convergence (major axis under
  /// converged_sigma_m) while sqrt(NEES) exceeded divergence_sigma: false fixes it did not warn about.
  uint64_t divergence_events = 0;
  uint64_t singular_covariance_epochs = 0;  ///< NEES undefined (left out of every NEES figure)

  // Over the epochs at or after burn_in_s (NaN when there are none).
  uint64_t epochs_after_burn_in = 0;
  double rms_after_burn_in_m = 0;
  double mean_north_error_m = 0;  ///< bias of the estimate after burn-in
  double mean_east_error_m = 0;
  double nees_mean = 0;
  double nees_within_95_pct = 0;   ///< share of epochs with NEES inside chi-square(2) 2.5-97.5 %, in percent
  double nees_below_band_pct = 0;  ///< ... below it (conservative epochs)
  double nees_above_band_pct = 0;  ///< ... above it (overconfident epochs)
  double nees_over_999_pct = 0;    ///< ... above chi-square(2) at 0.999 (an honest estimator: 0.1 %)
};

/// Two-sided 95 % interval of a chi-square with 2 degrees of freedom: [-2 ln 0.975, -2 ln 0.025].
inline constexpr double kNees2Low = 0.050635615968579795;
inline constexpr double kNees2High = 7.377758908227871;
/// Chi-square(2) at 0.999: -2 ln 0.001.
inline constexpr double kNees2P999 = 13.815510557964274;

/// NEES values counted below, inside and above a band [low, high] (kNees2Low..kNees2High for single
/// epochs, ensemble_band for ensembles), for the share of each in percent.
struct BandCounts {
  double low = 0, high = 0;
  std::size_t below = 0, within = 0, above = 0;

  void add(double v) {
    if (v < low) {
      ++below;
    } else if (v > high) {
      ++above;
    } else {
      ++within;
    }
  }
  std::size_t total() const { return below + within + above; }
  /// The share of `count` (one of the three) in total() values, in percent.
  double pct(std::size_t count) const { return 100.0 * static_cast<double>(count) / static_cast<double>(total()); }
};

/// The truth at t (truth_pose_at of common/core/truth_sample.h; samples sorted by time); nullopt outside
/// the truth's time span.
std::optional<TruthPose> truth_at(const std::vector<TruthSample>& truth, int64_t t_ns);

/// Errors of every estimate that falls inside the truth's time span, using the WGS84 radii of curvature.
std::vector<ErrorSample> errors_against_truth(const std::vector<TruthSample>& truth,
                                              const std::vector<EstimateSample>& estimates);

/// Summary statistics of errors sorted by time.
EstimateMetrics summarize(const std::vector<ErrorSample>& errors, const EvaluationConfig& config = {});

}  // namespace terrlab::eval

#pragma once
/// Navigation errors against truth (DESIGN.md section 8): each estimate is compared with the truth
/// interpolated at the estimate's own stamp; horizontal NEES uses the estimate's 2x2 north-east covariance.
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

namespace terrlab::eval {

struct TruthSample {
  int64_t t_ns = 0;
  double lat_rad = 0, lon_rad = 0, depth_m = 0;
};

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

struct EstimateMetrics {
  uint64_t fixes = 0;
  double rms_horizontal_error_m = 0;
  double cep50_m = 0;
  double cep95_m = 0;
  double final_horizontal_error_m = 0;
  double nees_mean = 0;
  double nees_within_95_pct = 0;              ///< share of fixes with NEES inside chi-square(2) 2.5-97.5 %, in percent
  std::optional<double> convergence_time_s;   ///< first time after which the error stays below the threshold
  /// RMS horizontal error of the fixes from convergence on (NaN when it never converged): the figure
  /// published TRN accuracies (e.g. Anonsen et al.'s 10-15 m) are comparable with.
  double rms_after_convergence_m = 0;
  /// Fixes claiming a 1-sigma (largest axis) under kOverconfidentSigmaM while the error exceeds
  /// kOverconfidentErrorM: false fixes the estimator did not warn about (flat or self-similar terrain).
  uint64_t overconfident_fixes = 0;
};

inline constexpr double kOverconfidentSigmaM = 5.0;
inline constexpr double kOverconfidentErrorM = 20.0;

/// Two-sided 95 % interval of a chi-square with 2 degrees of freedom: [-2 ln 0.975, -2 ln 0.025].
inline constexpr double kNees2Low = 0.050635615968579795;
inline constexpr double kNees2High = 7.377758908227871;

/// Truth linearly interpolated at t (samples sorted by time); nullopt outside the truth's time span.
std::optional<TruthSample> truth_at(const std::vector<TruthSample>& truth, int64_t t_ns);

/// Errors of every estimate that falls inside the truth's time span, using the WGS84 radii of curvature.
std::vector<ErrorSample> errors_against_truth(const std::vector<TruthSample>& truth,
                                              const std::vector<EstimateSample>& estimates);

/// Summary statistics; convergence_threshold_m defines convergence time.
EstimateMetrics summarize(const std::vector<ErrorSample>& errors, double convergence_threshold_m = 20.0);

}  // namespace terrlab::eval

#include "scenarios/runner/evaluation.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/LU>

#include "common/core/wgs84.h"

namespace terrlab::eval {

std::optional<TruthPose> truth_at(const std::vector<TruthSample>& truth, int64_t t_ns) {
  return truth_pose_at(truth, SimTime(t_ns));
}

std::vector<ErrorSample> errors_against_truth(const std::vector<TruthSample>& truth,
                                              const std::vector<EstimateSample>& estimates) {
  std::vector<ErrorSample> out;
  for (const auto& e : estimates) {
    const auto t = truth_at(truth, e.t_ns);
    if (!t) continue;
    const auto d = geo::displacement({t->lat_rad, t->lon_rad}, {e.lat_rad, e.lon_rad}, -t->depth_m);
    ErrorSample s;
    s.t_ns = e.t_ns;
    s.north_m = d.north_m;
    s.east_m = d.east_m;
    s.down_m = e.depth_m - t->depth_m;
    s.horizontal_m = std::hypot(s.north_m, s.east_m);
    s.sigma_horizontal_m = std::sqrt(std::max(0.0, e.cov_NE_m2.trace()));
    // Largest eigenvalue of the symmetric 2x2 covariance, in closed form.
    const double half_trace = 0.5 * e.cov_NE_m2.trace();
    const double half_diff = 0.5 * (e.cov_NE_m2(0, 0) - e.cov_NE_m2(1, 1));
    const double off = 0.5 * (e.cov_NE_m2(0, 1) + e.cov_NE_m2(1, 0));
    s.sigma_major_m = std::sqrt(std::max(0.0, half_trace + std::hypot(half_diff, off)));
    const Eigen::Vector2d err(s.north_m, s.east_m);
    Eigen::FullPivLU<Eigen::Matrix2d> lu(e.cov_NE_m2);
    s.nees = lu.isInvertible() ? err.dot(lu.solve(err)) : std::nan("");
    out.push_back(s);
  }
  return out;
}

namespace {
/// Linear-interpolated percentile (p in [0, 1]) of a sorted vector.
double percentile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return std::nan("");
  const double x = p * static_cast<double>(sorted.size() - 1);
  const auto i = static_cast<std::size_t>(std::floor(x));
  const auto j = std::min(i + 1, sorted.size() - 1);
  return sorted[i] + (x - static_cast<double>(i)) * (sorted[j] - sorted[i]);
}
}  // namespace

namespace {

/// Over every epoch: the RMS, the final error, CEP50/95, epochs with a singular covariance.
void summarize_accuracy(const std::vector<ErrorSample>& errors, EstimateMetrics& m) {
  std::vector<double> h;
  double sum_sq = 0;
  for (const auto& e : errors) {
    h.push_back(e.horizontal_m);
    sum_sq += e.horizontal_m * e.horizontal_m;
    if (!std::isfinite(e.nees)) ++m.singular_covariance_epochs;
  }
  m.rms_horizontal_error_m = std::sqrt(sum_sq / static_cast<double>(errors.size()));
  m.final_horizontal_error_m = errors.back().horizontal_m;
  std::sort(h.begin(), h.end());
  m.cep50_m = percentile(h, 0.50);
  m.cep95_m = percentile(h, 0.95);
}

/// After burn-in: accuracy, bias and per-epoch consistency.
void summarize_after_burn_in(const std::vector<ErrorSample>& errors, double burn_in_s, EstimateMetrics& m) {
  const auto burn_in_ns = static_cast<int64_t>(std::llround(burn_in_s * 1e9));
  double sq = 0, north = 0, east = 0, nees_sum = 0;
  BandCounts band{kNees2Low, kNees2High};
  std::size_t over = 0;
  for (const auto& e : errors) {
    if (e.t_ns < burn_in_ns) continue;
    ++m.epochs_after_burn_in;
    sq += e.horizontal_m * e.horizontal_m;
    north += e.north_m;
    east += e.east_m;
    if (!std::isfinite(e.nees)) continue;
    nees_sum += e.nees;
    band.add(e.nees);
    if (e.nees > kNees2P999) ++over;
  }
  if (m.epochs_after_burn_in > 0) {
    const auto n = static_cast<double>(m.epochs_after_burn_in);
    m.rms_after_burn_in_m = std::sqrt(sq / n);
    m.mean_north_error_m = north / n;
    m.mean_east_error_m = east / n;
  }
  if (band.total() > 0) {
    m.nees_mean = nees_sum / static_cast<double>(band.total());
    m.nees_within_95_pct = band.pct(band.within);
    m.nees_below_band_pct = band.pct(band.below);
    m.nees_above_band_pct = band.pct(band.above);
    m.nees_over_999_pct = band.pct(over);
  }
}

/// Convergence: the first epoch that opens converged_hold_s of epochs all claiming a small covariance
/// and all consistent with the truth.
std::optional<double> convergence_time_s(const std::vector<ErrorSample>& errors, const EvaluationConfig& config) {
  const auto hold_ns = static_cast<int64_t>(std::llround(config.converged_hold_s * 1e9));
  std::optional<int64_t> since;
  for (const auto& e : errors) {
    const bool ok = e.sigma_major_m < config.converged_sigma_m && std::isfinite(e.nees) && e.nees < kNees2P999;
    if (!ok) {
      since.reset();
      continue;
    }
    if (!since) since = e.t_ns;
    if (e.t_ns - *since >= hold_ns) return static_cast<double>(*since) * 1e-9;
  }
  return std::nullopt;
}

/// Divergence events: claimed converged while more than divergence_sigma off, for divergence_hold_s.
uint64_t divergence_events(const std::vector<ErrorSample>& errors, const EvaluationConfig& config) {
  const auto div_hold_ns = static_cast<int64_t>(std::llround(config.divergence_hold_s * 1e9));
  const double div_nees = config.divergence_sigma * config.divergence_sigma;
  std::optional<int64_t> bad_since;
  bool counted = false;
  uint64_t events = 0;
  for (const auto& e : errors) {
    const bool bad = e.sigma_major_m < config.converged_sigma_m && std::isfinite(e.nees) && e.nees > div_nees;
    if (!bad) {
      bad_since.reset();
      counted = false;
      continue;
    }
    if (!bad_since) bad_since = e.t_ns;
    if (!counted && e.t_ns - *bad_since >= div_hold_ns) {
      ++events;
      counted = true;
    }
  }
  return events;
}

}  // namespace

EstimateMetrics summarize(const std::vector<ErrorSample>& errors, const EvaluationConfig& config) {
  constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
  EstimateMetrics m;
  m.fixes = errors.size();
  m.rms_horizontal_error_m = m.cep50_m = m.cep95_m = m.final_horizontal_error_m = kNan;
  m.rms_after_burn_in_m = m.mean_north_error_m = m.mean_east_error_m = kNan;
  m.nees_mean = m.nees_within_95_pct = m.nees_below_band_pct = m.nees_above_band_pct = m.nees_over_999_pct = kNan;
  if (errors.empty()) return m;
  summarize_accuracy(errors, m);
  summarize_after_burn_in(errors, config.burn_in_s, m);
  m.convergence_time_s = convergence_time_s(errors, config);
  m.divergence_events = divergence_events(errors, config);
  return m;
}

}  // namespace terrlab::eval

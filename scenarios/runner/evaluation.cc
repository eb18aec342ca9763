#include "scenarios/runner/evaluation.h"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

#include "common/core/wgs84.h"

namespace terrlab::eval {

std::optional<TruthSample> truth_at(const std::vector<TruthSample>& truth, int64_t t_ns) {
  if (truth.empty() || t_ns < truth.front().t_ns || t_ns > truth.back().t_ns) return std::nullopt;
  auto hi = std::lower_bound(truth.begin(), truth.end(), t_ns,
                             [](const TruthSample& s, int64_t t) { return s.t_ns < t; });
  if (hi->t_ns == t_ns || hi == truth.begin()) return *hi;
  const auto lo = hi - 1;
  const double a = static_cast<double>(t_ns - lo->t_ns) / static_cast<double>(hi->t_ns - lo->t_ns);
  TruthSample s;
  s.t_ns = t_ns;
  s.lat_rad = lo->lat_rad + a * (hi->lat_rad - lo->lat_rad);
  s.lon_rad = lo->lon_rad + a * (hi->lon_rad - lo->lon_rad);
  s.depth_m = lo->depth_m + a * (hi->depth_m - lo->depth_m);
  return s;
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
    s.north_m = d.north;
    s.east_m = d.east;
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

EstimateMetrics summarize(const std::vector<ErrorSample>& errors, double convergence_threshold_m) {
  EstimateMetrics m;
  m.fixes = errors.size();
  if (errors.empty()) {
    m.rms_horizontal_error_m = m.cep50_m = m.cep95_m = m.final_horizontal_error_m = m.nees_mean = std::nan("");
    return m;
  }
  std::vector<double> h;
  double sum_sq = 0, nees_sum = 0;
  std::size_t nees_n = 0, inside = 0;
  for (const auto& e : errors) {
    h.push_back(e.horizontal_m);
    sum_sq += e.horizontal_m * e.horizontal_m;
    if (std::isfinite(e.nees)) {
      nees_sum += e.nees;
      ++nees_n;
      if (e.nees >= kNees2Low && e.nees <= kNees2High) ++inside;
    }
  }
  m.rms_horizontal_error_m = std::sqrt(sum_sq / static_cast<double>(errors.size()));
  m.final_horizontal_error_m = errors.back().horizontal_m;
  std::sort(h.begin(), h.end());
  m.cep50_m = percentile(h, 0.50);
  m.cep95_m = percentile(h, 0.95);
  m.nees_mean = nees_n ? nees_sum / static_cast<double>(nees_n) : std::nan("");
  m.nees_within_95_pct = nees_n ? 100.0 * static_cast<double>(inside) / static_cast<double>(nees_n) : 0.0;
  for (const auto& e : errors) {
    if (e.sigma_major_m < kOverconfidentSigmaM && e.horizontal_m > kOverconfidentErrorM) ++m.overconfident_fixes;
  }
  // Convergence: the earliest fix after which every error stays below the threshold.
  std::optional<int64_t> since;
  for (const auto& e : errors) {
    if (e.horizontal_m < convergence_threshold_m) {
      if (!since) since = e.t_ns;
    } else {
      since.reset();
    }
  }
  m.rms_after_convergence_m = std::nan("");
  if (since) {
    m.convergence_time_s = static_cast<double>(*since) * 1e-9;
    double sq = 0;
    std::size_t n = 0;
    for (const auto& e : errors) {
      if (e.t_ns < *since) continue;
      sq += e.horizontal_m * e.horizontal_m;
      ++n;
    }
    m.rms_after_convergence_m = std::sqrt(sq / static_cast<double>(n));
  }
  return m;
}

}  // namespace terrlab::eval

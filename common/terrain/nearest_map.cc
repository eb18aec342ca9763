#include "common/terrain/nearest_map.h"

#include <algorithm>
#include <cmath>

namespace terrlab::terrain {

namespace {

/// Derivative along one axis at node index k (0..n-1) with neighbours at k-1, k+1, spacing h.
double node_slope(const float* values, std::ptrdiff_t stride, int k, int n, double h) {
  const double here = values[0];
  const double before = k > 0 ? static_cast<double>(values[-stride]) : MapSample::kNaN;
  const double after = k < n - 1 ? static_cast<double>(values[stride]) : MapSample::kNaN;
  if (!std::isnan(before) && !std::isnan(after)) {
    return (after - before) / (2.0 * h);
  }
  if (!std::isnan(after)) {
    return (after - here) / h;
  }
  if (!std::isnan(before)) {
    return (here - before) / h;
  }
  return MapSample::kNaN;
}

}  // namespace

MapSample NearestMap::sample(double fi, double fj, MapFields fields) const {
  const GridView& g = view();
  if (!within_nodes(fi, fj)) return make(MapStatus::kOutside);
  const int i = std::clamp(static_cast<int>(std::lround(fi)), 0, g.rows - 1);
  const int j = std::clamp(static_cast<int>(std::lround(fj)), 0, g.cols - 1);
  const std::size_t k = static_cast<std::size_t>(i) * static_cast<std::size_t>(g.cols) + static_cast<std::size_t>(j);
  MapSample out = with_depth(g.depth_m[k], fields);
  if (!out.ok()) return out;
  if (has(fields, MapFields::kStd)) {
    const double sd = g.std_at(k);
    out.std_m = std::sqrt(sd * sd + g.interp_var_m2);
  }
  if (has(fields, MapFields::kGradient)) {
    out.ddepth_dnorth = node_slope(g.depth_m + k, g.cols, i, g.rows, g.dnorth_m);
    out.ddepth_deast = node_slope(g.depth_m + k, 1, j, g.cols, g.deast_m);
  }
  return out;
}

}  // namespace terrlab::terrain

#include "common/terrain/bilinear_map.h"

#include <algorithm>
#include <cmath>

namespace terrlab::terrain {

namespace {

constexpr double kNaN = MapSample::kNaN;

/// Variance of the bilinear combination of four nodes with stds sij, weights a_i b_j and
/// separable correlation rho (eq. (6) in 2D).
inline double bilinear_variance(double s, double t, double s00, double s01, double s10, double s11, double rho) {
  const double u00 = (1 - s) * (1 - t) * s00;
  const double u01 = (1 - s) * t * s01;
  const double u10 = s * (1 - t) * s10;
  const double u11 = s * t * s11;
  return u00 * u00 + u01 * u01 + u10 * u10 + u11 * u11 +
         2.0 * rho * (u00 * u01 + u10 * u11 + u00 * u10 + u01 * u11) + 2.0 * rho * rho * (u00 * u11 + u01 * u10);
}

/// (1-s)^2 + 2 rho s (1-s) + s^2: the 1-D factor of the variance for equal node stds.
inline double variance_factor(double s, double rho) { return 1.0 - 2.0 * s * (1.0 - s) * (1.0 - rho); }

template <bool kStd, bool kGrad, bool kDepth, bool kPerNodeStd>
void offsets_kernel(const GridView& g, double edge, const NorthEast& centre, const OffsetGrid& og, MapSamples& out) {
  MapStatus* status = out.status.data();
  double* depth_out = out.depth_m.data();
  double* std_out = out.std_m.data();
  double* dn_out = out.ddepth_dnorth.data();
  double* de_out = out.ddepth_deast.data();
  const double row_max = g.rows - 1;
  const double col_max = g.cols - 1;
  const double fj0 = (centre.east_m + og.east0_m - g.east0_m) * g.inv_deast;
  const double fj_step = og.deast_m * g.inv_deast;
  const double sigma2 = g.uniform_std_m * g.uniform_std_m;
  // For a whole row off the grid and for single points off it (a lambda, inlined: no call per cell).
  const auto outside = [&](std::size_t k) {
    status[k] = MapStatus::kOutside;
    if constexpr (kDepth) depth_out[k] = kNaN;
    if constexpr (kStd) std_out[k] = kNaN;
    if constexpr (kGrad) dn_out[k] = de_out[k] = kNaN;
  };
  std::size_t i = 0;
  for (int a = 0; a < og.n_north; ++a) {
    const double fi = (centre.north_m + og.north0_m + a * og.dnorth_m - g.north0_m) * g.inv_dnorth;
    if (!(fi >= -edge && fi <= row_max + edge)) {
      for (int b = 0; b < og.n_east; ++b, ++i) outside(i);
      continue;
    }
    const double fic = std::clamp(fi, 0.0, row_max);
    const int i0 = std::min(static_cast<int>(fic), g.rows - 2);
    const double s = fic - i0;
    const std::size_t row0 = static_cast<std::size_t>(i0) * static_cast<std::size_t>(g.cols);
    const float* r0 = g.depth_m + row0;
    const float* r1 = r0 + g.cols;
    const float* q0 = kPerNodeStd ? g.node_std_m + row0 : nullptr;
    const float* q1 = kPerNodeStd ? q0 + g.cols : nullptr;
    const double row_var = sigma2 * variance_factor(s, g.rho);
    for (int b = 0; b < og.n_east; ++b, ++i) {
      const double fj = fj0 + b * fj_step;
      if (!(fj >= -edge && fj <= col_max + edge)) {
        outside(i);
        continue;
      }
      const double fjc = std::clamp(fj, 0.0, col_max);
      const int j0 = std::min(static_cast<int>(fjc), g.cols - 2);
      const double t = fjc - j0;
      const double h00 = r0[j0];
      const double h01 = r0[j0 + 1];
      const double h10 = r1[j0];
      const double h11 = r1[j0 + 1];
      const double d0 = h00 + t * (h01 - h00);
      const double d1 = h10 + t * (h11 - h10);
      const double depth = d0 + s * (d1 - d0);
      const bool ok = !std::isnan(depth);
      status[i] = ok ? MapStatus::kOk : MapStatus::kNoData;
      if constexpr (kDepth) depth_out[i] = depth;
      if constexpr (kStd) {
        double var = 0.0;
        if constexpr (kPerNodeStd) {
          var = bilinear_variance(s, t, q0[j0], q0[j0 + 1], q1[j0], q1[j0 + 1], g.rho);
        } else {
          var = row_var * variance_factor(t, g.rho);
        }
        std_out[i] = ok ? std::sqrt(var + g.interp_var_m2) : kNaN;
      }
      if constexpr (kGrad) {
        dn_out[i] = (d1 - d0) * g.inv_dnorth;
        de_out[i] = ((1 - s) * (h01 - h00) + s * (h11 - h10)) * g.inv_deast;
      }
    }
  }
}

template <bool kStd, bool kGrad, bool kDepth>
void dispatch_std_layout(const GridView& g, double edge, const NorthEast& c, const OffsetGrid& og, MapSamples& out) {
  if (g.node_std_m != nullptr) {
    offsets_kernel<kStd, kGrad, kDepth, true>(g, edge, c, og, out);
  } else {
    offsets_kernel<kStd, kGrad, kDepth, false>(g, edge, c, og, out);
  }
}

}  // namespace

MapSample BilinearMap::sample(double fi, double fj, MapFields fields) const {
  const GridView& g = view();
  if (!within_nodes(fi, fj)) return make(MapStatus::kOutside);
  const auto [i0, j0, s, t] = cell_of(fi, fj);
  const std::size_t k00 = static_cast<std::size_t>(i0) * static_cast<std::size_t>(g.cols) + static_cast<std::size_t>(j0);
  const std::size_t k10 = k00 + static_cast<std::size_t>(g.cols);
  const double h00 = g.depth_m[k00];
  const double h01 = g.depth_m[k00 + 1];
  const double h10 = g.depth_m[k10];
  const double h11 = g.depth_m[k10 + 1];
  const double d0 = h00 + t * (h01 - h00);
  const double d1 = h10 + t * (h11 - h10);
  MapSample out = with_depth(d0 + s * (d1 - d0), fields);
  if (!out.ok()) return out;
  if (has(fields, MapFields::kStd)) {
    const double var = bilinear_variance(s, t, g.std_at(k00), g.std_at(k00 + 1), g.std_at(k10), g.std_at(k10 + 1), g.rho);
    out.std_m = std::sqrt(var + g.interp_var_m2);
  }
  if (has(fields, MapFields::kGradient)) {
    out.ddepth_dnorth = (d1 - d0) * g.inv_dnorth;
    out.ddepth_deast = ((1 - s) * (h01 - h00) + s * (h11 - h10)) * g.inv_deast;
  }
  return out;
}

void BilinearMap::query_offsets(const NorthEast& centre, const OffsetGrid& offsets, MapFields fields,
                                MapSamples& out) const {
  out.resize(offsets.size(), fields);
  const GridView& g = view();
  const bool depth = has(fields, MapFields::kDepth);
  const bool sd = has(fields, MapFields::kStd);
  const bool grad = has(fields, MapFields::kGradient);
  const unsigned key = (sd ? 4U : 0U) | (grad ? 2U : 0U) | (depth ? 1U : 0U);
  switch (key) {
    case 0: dispatch_std_layout<false, false, false>(g, kEdgeCells, centre, offsets, out); break;
    case 1: dispatch_std_layout<false, false, true>(g, kEdgeCells, centre, offsets, out); break;
    case 2: dispatch_std_layout<false, true, false>(g, kEdgeCells, centre, offsets, out); break;
    case 3: dispatch_std_layout<false, true, true>(g, kEdgeCells, centre, offsets, out); break;
    case 4: dispatch_std_layout<true, false, false>(g, kEdgeCells, centre, offsets, out); break;
    case 5: dispatch_std_layout<true, false, true>(g, kEdgeCells, centre, offsets, out); break;
    case 6: dispatch_std_layout<true, true, false>(g, kEdgeCells, centre, offsets, out); break;
    default: dispatch_std_layout<true, true, true>(g, kEdgeCells, centre, offsets, out); break;
  }
}

}  // namespace terrlab::terrain

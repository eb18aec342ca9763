#include "common/terrain/bicubic_map.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace terrlab::terrain {

namespace {

/// Catmull-Rom weights of nodes -1, 0, 1, 2 at t in [0, 1], and their derivatives.
void catmull_rom(double t, std::array<double, 4>& w, std::array<double, 4>& dw) {
  const double t2 = t * t;
  const double t3 = t2 * t;
  w = {0.5 * (-t3 + 2 * t2 - t), 0.5 * (3 * t3 - 5 * t2 + 2), 0.5 * (-3 * t3 + 4 * t2 + t), 0.5 * (t3 - t2)};
  dw = {0.5 * (-3 * t2 + 4 * t - 1), 0.5 * (9 * t2 - 10 * t), 0.5 * (-9 * t2 + 8 * t + 1), 0.5 * (3 * t2 - 2 * t)};
}

using Patch = std::array<std::array<double, 4>, 4>;  // [row][col]

/// Moves the weight of extrapolated outer nodes onto the inner nodes they are made from, in the
/// reverse of the order in which they were filled (columns first, then rows).
void fold_weights(Patch& w, const std::array<std::array<bool, 4>, 4>& col_filled,
                  const std::array<bool, 4>& row0_filled, const std::array<bool, 4>& row3_filled) {
  for (int c = 0; c < 4; ++c) {
    if (row0_filled[c]) {
      w[1][c] += 2 * w[0][c];
      w[2][c] -= w[0][c];
      w[0][c] = 0;
    }
    if (row3_filled[c]) {
      w[2][c] += 2 * w[3][c];
      w[1][c] -= w[3][c];
      w[3][c] = 0;
    }
  }
  for (int r = 0; r < 4; ++r) {
    if (col_filled[r][0]) {
      w[r][1] += 2 * w[r][0];
      w[r][2] -= w[r][0];
      w[r][0] = 0;
    }
    if (col_filled[r][3]) {
      w[r][2] += 2 * w[r][3];
      w[r][1] -= w[r][3];
      w[r][3] = 0;
    }
  }
}

}  // namespace

MapSample BicubicMap::sample(double fi, double fj, MapFields fields) const {
  const GridView& g = view();
  if (!within_nodes(fi, fj)) return make(MapStatus::kOutside);
  const auto [i0, j0, s, t] = cell_of(fi, fj);

  auto node_index = [&](int r, int c) {
    return static_cast<std::size_t>(r) * static_cast<std::size_t>(g.cols) + static_cast<std::size_t>(c);
  };
  // Gather the 4x4 patch (rows i0-1..i0+2, cols j0-1..j0+2); NaN for outside or holes.
  Patch h{};
  std::array<std::array<bool, 4>, 4> valid{};
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      const int gi = i0 - 1 + r;
      const int gj = j0 - 1 + c;
      const bool inside = gi >= 0 && gi < g.rows && gj >= 0 && gj < g.cols;
      h[r][c] = inside ? static_cast<double>(g.depth_m[node_index(gi, gj)]) : MapSample::kNaN;
      valid[r][c] = !std::isnan(h[r][c]);
    }
  }
  if (!valid[1][1] || !valid[1][2] || !valid[2][1] || !valid[2][2]) {
    return make(MapStatus::kNoData);
  }
  // Fill missing outer nodes by linear extrapolation: columns in the inner rows, then whole rows.
  std::array<std::array<bool, 4>, 4> col_filled{};
  std::array<bool, 4> row0_filled{};
  std::array<bool, 4> row3_filled{};
  for (int r = 1; r <= 2; ++r) {
    if (!valid[r][0]) {
      h[r][0] = 2 * h[r][1] - h[r][2];
      col_filled[r][0] = true;
    }
    if (!valid[r][3]) {
      h[r][3] = 2 * h[r][2] - h[r][1];
      col_filled[r][3] = true;
    }
  }
  for (int c = 0; c < 4; ++c) {
    if (!valid[0][c]) {
      h[0][c] = 2 * h[1][c] - h[2][c];
      row0_filled[c] = true;
    }
    if (!valid[3][c]) {
      h[3][c] = 2 * h[2][c] - h[1][c];
      row3_filled[c] = true;
    }
  }
  std::array<double, 4> wr{};
  std::array<double, 4> dwr{};
  std::array<double, 4> wc{};
  std::array<double, 4> dwc{};
  catmull_rom(s, wr, dwr);
  catmull_rom(t, wc, dwc);

  double depth = 0.0;
  double dd_ds = 0.0;
  double dd_dt = 0.0;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      depth += wr[r] * wc[c] * h[r][c];
      dd_ds += dwr[r] * wc[c] * h[r][c];
      dd_dt += wr[r] * dwc[c] * h[r][c];
    }
  }
  MapSample out = make(MapStatus::kOk);
  if (has(fields, MapFields::kDepth)) {
    out.depth_m = depth;
  }
  if (has(fields, MapFields::kGradient)) {
    out.ddepth_dnorth = dd_ds * g.inv_dnorth;
    out.ddepth_deast = dd_dt * g.inv_deast;
  }
  if (has(fields, MapFields::kStd)) {
    Patch w{};
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) {
        w[r][c] = wr[r] * wc[c];
      }
    }
    fold_weights(w, col_filled, row0_filled, row3_filled);
    // u = weight * node std over the real nodes; var = sum u_a u_b rho^|dr| rho^|dc|.
    std::array<double, 16> u{};
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) {
        const bool real = w[r][c] != 0.0;
        u[static_cast<std::size_t>(4 * r + c)] =
            real ? w[r][c] * g.std_at(node_index(i0 - 1 + r, j0 - 1 + c)) : 0.0;
      }
    }
    const double rho_pow[4] = {1.0, g.rho, g.rho * g.rho, g.rho * g.rho * g.rho};
    double var = 0.0;
    for (int a = 0; a < 16; ++a) {
      if (u[static_cast<std::size_t>(a)] == 0.0) continue;
      for (int b = 0; b < 16; ++b) {
        const double corr = rho_pow[std::abs(a / 4 - b / 4)] * rho_pow[std::abs(a % 4 - b % 4)];
        var += u[static_cast<std::size_t>(a)] * u[static_cast<std::size_t>(b)] * corr;
      }
    }
    out.std_m = std::sqrt(std::max(var, 0.0) + g.interp_var_m2);
  }
  return out;
}

}  // namespace terrlab::terrain

#include "terrain_nav/dtm_gradient_noise.h"

#include <algorithm>
#include <cmath>

#include "common/terrain/bicubic_map.h"
#include "common/terrain/bilinear_map.h"

namespace terrlab::nav {

namespace {

template <class M>
std::optional<Eigen::Matrix2d> bilinear_form(const M& m, const terrain::NorthEast& p) {
  const terrain::Grid& grid = m.grid();
  const terrain::GridGeometry& g = grid.geometry();
  if (g.rows < 2 || g.cols < 2) return std::nullopt;
  const double fi = std::clamp((p.north_m - g.north0_m) / g.dnorth_m, 0.0, g.rows - 1.0);
  const double fj = std::clamp((p.east_m - g.east0_m) / g.deast_m, 0.0, g.cols - 1.0);
  const int i0 = std::min(static_cast<int>(fi), g.rows - 2), j0 = std::min(static_cast<int>(fj), g.cols - 2);
  const double s = fi - i0, t = fj - j0;
  // Nodes 00, 01, 10, 11 (row, col offsets); the gradient as weights on their errors.
  const int dr[4] = {0, 0, 1, 1}, dc[4] = {0, 1, 0, 1};
  Eigen::Matrix<double, 2, 4> A;
  A << -(1 - t), -t, (1 - t), t,  //
      -(1 - s), (1 - s), -s, s;
  A.row(0) /= g.dnorth_m;
  A.row(1) /= g.deast_m;
  const double rho = m.error_model().node_correlation;
  Eigen::Matrix4d C;
  for (int a = 0; a < 4; ++a) {
    for (int b = 0; b < 4; ++b) {
      const double sa = grid.node_std_m(i0 + dr[a], j0 + dc[a]), sb = grid.node_std_m(i0 + dr[b], j0 + dc[b]);
      C(a, b) = sa * sb * std::pow(rho, std::abs(dr[a] - dr[b]) + std::abs(dc[a] - dc[b]));
    }
  }
  if (!C.allFinite()) return std::nullopt;
  return Eigen::Matrix2d(A * C * A.transpose());
}

}  // namespace

std::optional<Eigen::Matrix2d> dtm_gradient_noise_cov(const terrain::Map& map, const terrain::NorthEast& p_ne) {
  if (const auto* m = dynamic_cast<const terrain::BilinearMap*>(&map)) return bilinear_form(*m, p_ne);
  if (const auto* m = dynamic_cast<const terrain::BicubicMap*>(&map)) return bilinear_form(*m, p_ne);
  return std::nullopt;
}

}  // namespace terrlab::nav

#include "terrain_nav/dtm_gradient_noise.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "common/terrain/bicubic_map.h"
#include "common/terrain/bilinear_map.h"
#include "common/terrain/native_grid.h"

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

/// A native grid (native_grid.h): the form on the file's lattice at the position's CRS x/y, then
/// into local north/east through the transform's Jacobian (g_NE = M g_yx).
template <class K>
std::optional<Eigen::Matrix2d> native_form(const terrain::NativeGridMap<K>& m, const terrain::NorthEast& p) {
  if (!m.transform().inside(p)) return std::nullopt;
  double x = 0.0, y = 0.0;
  std::array<double, 4> j{};
  m.transform().to_xy(p, x, y);
  m.transform().jacobian(p, j);
  const std::optional<Eigen::Matrix2d> c = bilinear_form(m.kernel(), terrain::NorthEast{y, x});
  if (!c) return std::nullopt;
  Eigen::Matrix2d M;
  M << j[2], j[0],  //
      j[3], j[1];
  return Eigen::Matrix2d(M * *c * M.transpose());
}

}  // namespace

std::optional<Eigen::Matrix2d> dtm_gradient_noise_cov(const terrain::Map& map, const terrain::NorthEast& p_ne) {
  if (const auto* m = dynamic_cast<const terrain::BilinearMap*>(&map)) return bilinear_form(*m, p_ne);
  if (const auto* m = dynamic_cast<const terrain::BicubicMap*>(&map)) return bilinear_form(*m, p_ne);
  if (const auto* m = dynamic_cast<const terrain::NativeGridMap<terrain::BilinearMap>*>(&map)) return native_form(*m, p_ne);
  if (const auto* m = dynamic_cast<const terrain::NativeGridMap<terrain::BicubicMap>*>(&map)) return native_form(*m, p_ne);
  return std::nullopt;
}

}  // namespace terrlab::nav

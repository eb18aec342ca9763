/// The DTM error's gradient covariance against Monte Carlo draws of the node errors through the
/// bilinear Map's own gradient (independent and correlated nodes).
#include "terrain_nav/dtm_gradient_noise.h"

#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "common/core/random_stream.h"
#include "common/terrain/make_map.h"

namespace terrlab::nav {
namespace {

TEST(DtmGradientNoise, MatchesTheBilinearMapsGradientOfRandomNodeErrors) {
  terrain::GridGeometry g{0.0, 0.0, 5.0, 4.0, 4, 4};  // 5 m north, 4 m east
  const terrain::NorthEast p{7.5 + 1.0, 4.0 + 2.8};   // cell (1, 1), s = 0.3, t = 0.7
  const double sd = 0.3;
  for (double rho : {0.0, 0.6}) {
    RandomStream rng(1, "test/dtm_gradient_noise");
    constexpr int kDraws = 20000;
    Eigen::Matrix2d S = Eigen::Matrix2d::Zero();
    std::unique_ptr<terrain::Map> reference;
    for (int k = 0; k < kDraws; ++k) {
      auto grid = std::make_shared<terrain::Grid>(terrain::LocalFrame(), g);
      grid->set_uniform_node_std_m(static_cast<float>(sd));
      // Separable correlation rho^|dr| rho^|dc|: AR(1) along rows, then along columns.
      double z[4][4];
      for (auto& row : z) for (double& v : row) v = rng.normal();
      for (int r = 0; r < 4; ++r) for (int c = 1; c < 4; ++c) z[r][c] = rho * z[r][c - 1] + std::sqrt(1 - rho * rho) * z[r][c];
      for (int c = 0; c < 4; ++c) for (int r = 1; r < 4; ++r) z[r][c] = rho * z[r - 1][c] + std::sqrt(1 - rho * rho) * z[r][c];
      for (int r = 0; r < 4; ++r) for (int c = 0; c < 4; ++c) grid->set_depth_m(r, c, static_cast<float>(sd * z[r][c]));
      auto map = terrain::make_map(grid, terrain::Interpolation::kBilinear, terrain::MapErrorModel{rho, 0.0});
      const terrain::MapSample q = map->query(p);
      const Eigen::Vector2d d(q.ddepth_dnorth, q.ddepth_deast);
      S += d * d.transpose() / kDraws;
      if (k == 0) reference = std::move(map);
    }
    const std::optional<Eigen::Matrix2d> C = dtm_gradient_noise_cov(*reference, p);
    ASSERT_TRUE(C.has_value());
    for (int i = 0; i < 2; ++i) EXPECT_NEAR(S(i, i), (*C)(i, i), 0.04 * (*C)(i, i)) << "rho " << rho << " axis " << i;
    EXPECT_NEAR(S(0, 1), (*C)(0, 1), 0.04 * std::sqrt((*C)(0, 0) * (*C)(1, 1))) << "rho " << rho;
  }
}

}  // namespace
}  // namespace terrlab::nav

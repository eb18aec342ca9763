#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "common/terrain/bilinear_map.h"
#include "common/terrain/dtm_simulator.h"
#include "tests/terrain/test_grids.h"

namespace terrlab::terrain {
namespace {

using testing::make_grid;
using testing::smooth_surface;

TEST(DtmSimulator, ResamplesAddsNoiseOfTheGivenStdAndKeepsItAsAccuracy) {
  auto truth = make_grid(401, 401, 2.0, 2.0, smooth_surface, -400.0, -400.0);
  const DtmSimSpec spec{10.0, 0.5, 0.0};
  const Grid dtm = simulate_dtm(*truth, spec, 99);
  EXPECT_EQ(dtm.rows(), 81);
  EXPECT_EQ(dtm.cols(), 81);
  EXPECT_DOUBLE_EQ(dtm.geometry().dnorth_m, 10.0);
  EXPECT_FLOAT_EQ(dtm.uniform_node_std_m(), 0.5F);
  EXPECT_FALSE(dtm.has_node_std_per_node());
  // Error statistics against the truth at the DTM nodes (the truth nodes coincide with them).
  double sum = 0, sum2 = 0, lag = 0;
  int n = 0;
  for (int r = 0; r < dtm.rows(); ++r) {
    for (int c = 0; c < dtm.cols(); ++c) {
      const double e = dtm.depth_m(r, c) - truth->depth_m(5 * r, 5 * c);
      sum += e;
      sum2 += e * e;
      if (c > 0) lag += e * (dtm.depth_m(r, c - 1) - truth->depth_m(5 * r, 5 * c - 5));
      ++n;
    }
  }
  EXPECT_NEAR(sum / n, 0.0, 0.03);
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.5, 0.02);
  EXPECT_NEAR(lag / sum2, 0.0, 0.05);
}

TEST(DtmSimulator, CorrelatedNodeErrorsHaveTheRequestedCorrelation) {
  auto truth = make_grid(201, 201, 5.0, 5.0, [](double, double) { return 50.0; });
  const Grid dtm = simulate_dtm(*truth, DtmSimSpec{5.0, 1.0, 0.6}, 3);
  double s2 = 0, lag_e = 0, lag_n = 0, diag = 0;
  for (int r = 1; r < dtm.rows(); ++r) {
    for (int c = 1; c < dtm.cols(); ++c) {
      const double e = dtm.depth_m(r, c) - 50.0;
      s2 += e * e;
      lag_e += e * (dtm.depth_m(r, c - 1) - 50.0);
      lag_n += e * (dtm.depth_m(r - 1, c) - 50.0);
      diag += e * (dtm.depth_m(r - 1, c - 1) - 50.0);
    }
  }
  EXPECT_NEAR(lag_e / s2, 0.6, 0.03);
  EXPECT_NEAR(lag_n / s2, 0.6, 0.03);
  EXPECT_NEAR(diag / s2, 0.36, 0.03);
  EXPECT_NEAR(std::sqrt(s2 / ((dtm.rows() - 1) * (dtm.cols() - 1))), 1.0, 0.05);
}

TEST(DtmSimulator, DeterministicFromSeedAndHolesStayHoles) {
  auto truth = make_grid(101, 101, 2.0, 2.0, smooth_surface);
  truth->set_depth_m(50, 50, Grid::kNoData);
  const Grid a = simulate_dtm(*truth, DtmSimSpec{4.0, 0.3, 0.2}, 11);
  const Grid b = simulate_dtm(*truth, DtmSimSpec{4.0, 0.3, 0.2}, 11);
  const Grid c = simulate_dtm(*truth, DtmSimSpec{4.0, 0.3, 0.2}, 12);
  EXPECT_EQ(a.depth_data().size(), b.depth_data().size());
  for (std::size_t i = 0; i < a.depth_data().size(); ++i) {
    const float x = a.depth_data()[i];
    const float y = b.depth_data()[i];
    EXPECT_TRUE((std::isnan(x) && std::isnan(y)) || x == y);
  }
  EXPECT_NE(a.depth_data()[10], c.depth_data()[10]);
  EXPECT_TRUE(std::isnan(a.depth_m(25, 25))) << "node on the truth hole";
  EXPECT_GT(a.nodata_count(), 0U);
}

TEST(DtmSimulator, BadSpecsAreRejected) {
  auto truth = make_grid(11, 11, 2.0, 2.0, smooth_surface);
  EXPECT_THROW(simulate_dtm(*truth, DtmSimSpec{0.0, 0.5, 0.0}, 1), std::invalid_argument);
  EXPECT_THROW(simulate_dtm(*truth, DtmSimSpec{2.0, -0.5, 0.0}, 1), std::invalid_argument);
  EXPECT_THROW(simulate_dtm(*truth, DtmSimSpec{2.0, 0.5, 1.0}, 1), std::invalid_argument);
  EXPECT_THROW(simulate_dtm(*truth, DtmSimSpec{50.0, 0.5, 0.0}, 1), std::invalid_argument);
}

}  // namespace
}  // namespace terrlab::terrain

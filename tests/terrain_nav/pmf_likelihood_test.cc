/// The grid likelihood: the streaming lattice lookup against the Map's own answers (exact), the
/// relative/absolute/bias forms from the stats against the per-beam residual path, off-map beams.
#include <algorithm>
#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "common/core/random_stream.h"
#include "common/terrain/make_map.h"
#include "terrain_nav/pmf_likelihood.h"
#include "tests/terrain_nav/nav_sim.h"

namespace terrlab::nav {
namespace {

BeamSoA some_beams(int n, std::uint64_t seed) {
  RandomStream rng(seed, "test/likelihood/beams");
  BeamSoA b;
  for (int i = 0; i < n; ++i) {
    b.north_m.push_back(rng.uniform(-40, 40));
    b.east_m.push_back(rng.uniform(-40, 40));
    b.z_m.push_back(100.0 + rng.uniform(-10, 10));
    b.var_m2.push_back(rng.uniform(0.05, 0.5));
  }
  return b;
}

class Likelihood : public ::testing::Test {
 protected:
  static const test::World& world() {
    static const test::World w = test::make_world(test::Seabed::kRough, 3, 10.0, 0.4, 0.2);
    return w;
  }
};

TEST_F(Likelihood, LatticeAgreesWithExactLookups) {
  const terrain::NorthEast centre{100.0, -50.0};
  // Cells at the DTM spacing divided by 4 (lattice = cells) and coarser (strided lattice).
  for (double cell : {2.5, 7.5}) {
    const terrain::OffsetGrid cells{-60 * cell / 2.5, -60 * cell / 2.5, cell, cell, 49, 49};
    const BeamSoA beams = some_beams(16, 1);
    GridLikelihood lik;
    CellStats exact, lattice;
    lik.stats(*world().dtm_map, centre, cells, beams, MapLookup::kExact, 2.5, exact);
    lik.stats(*world().dtm_map, centre, cells, beams, MapLookup::kLattice, 2.5, lattice);
    std::vector<double> le, ll;
    gaussian_loglik(exact, ProfileMode::kAbsolute, 0.0, le);
    gaussian_loglik(lattice, ProfileMode::kAbsolute, 0.0, ll);
    // Compare normalised posteriors: total variation distance.
    auto normalised = [](std::vector<double> v) {
      const double m = *std::max_element(v.begin(), v.end());
      double s = 0;
      for (double& x : v) s += x = std::exp(x - m);
      for (double& x : v) x /= s;
      return v;
    };
    const auto pe = normalised(le), pl = normalised(ll);
    double tv = 0;
    for (std::size_t k = 0; k < pe.size(); ++k) tv += 0.5 * std::abs(pe[k] - pl[k]);
    EXPECT_LT(tv, 0.1) << "cell " << cell;
    // Depth residual sums agree to the double interpolation error.
    double max_ds1 = 0;
    for (std::size_t k = 0; k < exact.size(); ++k) max_ds1 = std::max(max_ds1, static_cast<double>(std::abs(exact.s1[k] / exact.s0[k] - lattice.s1[k] / lattice.s0[k])));
    EXPECT_LT(max_ds1, 0.3) << "cell " << cell;
    EXPECT_EQ(*std::min_element(lattice.n.begin(), lattice.n.end()), 16.0F);
  }
}

TEST_F(Likelihood, LatticeAgreesWithExactLookupsOverDtmHoles) {
  // A DTM with holes (land, survey gaps) and beams a hair off the lattice lines (as real footprints
  // often are): a hole corner must not leak into a cell through a ~1e-10 weight (it once gave cells a
  // log-likelihood of +1e12 and the PMF slid into the hole).
  auto holed = std::make_shared<terrain::Grid>(*world().dtm);
  const terrain::NorthEast centre{100.0, -50.0};
  for (int r = 0; r < holed->rows(); ++r) {
    for (int c = 0; c < holed->cols(); ++c) {
      const terrain::NorthEast p = holed->node_position(r, c);
      if (std::hypot(p.north_m - 120.0, p.east_m + 40.0) < 25.0 || std::hypot(p.north_m - 60.0, p.east_m + 90.0) < 12.0) {
        holed->set_depth_m(r, c, terrain::Grid::kNoData);
      }
    }
  }
  const auto map = terrain::make_map(holed, terrain::Interpolation::kBilinear, terrain::MapErrorModel{0.2, 0.0});
  BeamSoA beams = some_beams(16, 1);
  for (std::size_t b = 0; b < beams.size(); ++b) {
    beams.north_m[b] = -40.0 + 2.5 * static_cast<double>(b) + 1e-10 * static_cast<double>(b);
    beams.east_m[b] = 30.0 - 5.0 * static_cast<double>(b % 5) - 1e-11 * static_cast<double>(b);
  }
  const terrain::OffsetGrid cells{-60, -60, 2.5, 2.5, 49, 49};
  GridLikelihood lik;
  CellStats exact, lattice;
  lik.stats(*map, centre, cells, beams, MapLookup::kExact, 2.5, exact);
  lik.stats(*map, centre, cells, beams, MapLookup::kLattice, 2.5, lattice);
  std::vector<double> le, ll;
  gaussian_loglik(exact, ProfileMode::kRelativeMean, 0.0, le);
  gaussian_loglik(lattice, ProfileMode::kRelativeMean, 0.0, ll);
  ASSERT_LT(*std::min_element(lattice.n.begin(), lattice.n.end()), 16.0F) << "the holes must be met";
  const double max_exact = *std::max_element(le.begin(), le.end());
  const double max_lattice = *std::max_element(ll.begin(), ll.end());
  EXPECT_LT(std::abs(max_lattice - max_exact), 5.0) << max_lattice << " vs " << max_exact;
  for (std::size_t k = 0; k < ll.size(); ++k) {
    ASSERT_TRUE(std::isfinite(ll[k])) << k;
    // Missing decisions agree but for beams within 1e-6 of a lattice cell of a hole's edge.
    EXPECT_NEAR(lattice.n[k], exact.n[k], 2.0F) << k;
  }
}

TEST_F(Likelihood, LatticeAgreesWithExactLookupsAtTheDtmEdge) {
  // The hole bug at the DTM's outer edge: lattice points off the map carry the same invalid marker,
  // and beams a hair off the lattice lines put a tiny weight on them: a weight of ~1e-10 made a beam
  // the exact Map answers missing (3 beams of 16 in 177 cells), one under 1e-14 leaked the marker
  // into a valid-looking variance.
  const terrain::NorthEast centre{1470.0, 1460.0};  // the map ends at 1500 m north and east
  for (const double hair : {1e-10, 2e-14}) {
    BeamSoA beams = some_beams(16, 1);
    for (std::size_t b = 0; b < beams.size(); ++b) {
      beams.north_m[b] = -40.0 + 2.5 * static_cast<double>(b) + hair * static_cast<double>(b + 1);
      beams.east_m[b] = 30.0 - 5.0 * static_cast<double>(b % 5) - 0.1 * hair * static_cast<double>(b + 1);
    }
    const terrain::OffsetGrid cells{-60, -60, 2.5, 2.5, 49, 49};
    GridLikelihood lik;
    CellStats exact, lattice;
    lik.stats(*world().dtm_map, centre, cells, beams, MapLookup::kExact, 2.5, exact);
    lik.stats(*world().dtm_map, centre, cells, beams, MapLookup::kLattice, 2.5, lattice);
    std::vector<double> le, ll;
    gaussian_loglik(exact, ProfileMode::kRelativeMean, 0.0, le);
    gaussian_loglik(lattice, ProfileMode::kRelativeMean, 0.0, ll);
    ASSERT_LT(*std::min_element(lattice.n.begin(), lattice.n.end()), 16.0F) << "the edge must be met";
    const double max_exact = *std::max_element(le.begin(), le.end());
    const double max_lattice = *std::max_element(ll.begin(), ll.end());
    EXPECT_LT(std::abs(max_lattice - max_exact), 5.0) << max_lattice << " vs " << max_exact << ", hair " << hair;
    double worst_var = 0.0;
    for (std::size_t k = 0; k < ll.size(); ++k) {
      ASSERT_TRUE(std::isfinite(ll[k])) << k;
      EXPECT_NEAR(lattice.n[k], exact.n[k], 2.0F) << k << ", hair " << hair;
      if (lattice.s0[k] > 0) worst_var = std::max(worst_var, static_cast<double>(lattice.n[k] / lattice.s0[k]));
    }
    EXPECT_LT(worst_var, 10.0) << "hair " << hair;  // mean beam variance, never a leaked marker
    // The per-beam residual path (median profile, Student-t) reads the same lattice: the same decisions.
    CellResiduals re, rl;
    lik.residuals(*world().dtm_map, centre, cells, beams, MapLookup::kExact, 2.5, re);
    lik.residuals(*world().dtm_map, centre, cells, beams, MapLookup::kLattice, 2.5, rl);
    std::size_t differ = 0;
    for (std::size_t k = 0; k < rl.var.size(); ++k) {
      ASSERT_TRUE(std::isnan(rl.var[k]) || rl.var[k] < 10.0F) << k << ": " << rl.var[k] << ", hair " << hair;
      differ += std::isnan(rl.var[k]) != std::isnan(re.var[k]) ? 1 : 0;
    }
    EXPECT_LT(differ, rl.var.size() / 100) << "hair " << hair;
  }
}

TEST_F(Likelihood, StatsAndResidualPathsAgreeForEveryGaussianForm) {
  const terrain::NorthEast centre{-200.0, 300.0};
  const terrain::OffsetGrid cells{-50, -50, 5, 5, 21, 21};
  const BeamSoA beams = some_beams(12, 2);
  GridLikelihood lik;
  CellStats st;
  CellResiduals r;
  lik.stats(*world().dtm_map, centre, cells, beams, MapLookup::kExact, 5, st);
  lik.residuals(*world().dtm_map, centre, cells, beams, MapLookup::kExact, 5, r);
  for (auto [mode, bias] : {std::pair{ProfileMode::kAbsolute, 0.0}, std::pair{ProfileMode::kAbsolute, 1.5},
                            std::pair{ProfileMode::kRelativeMean, 0.0}}) {
    std::vector<double> a, b;
    gaussian_loglik(st, mode, bias, a);
    residual_loglik(r, mode, MeasurementPdf::kGaussian, 0, bias, b);
    for (std::size_t k = 0; k < a.size(); ++k) ASSERT_NEAR(a[k] - a[0], b[k] - b[0], 1e-2 * (1 + std::abs(b[k] - b[0])));
  }
}

TEST_F(Likelihood, HeavyTailedPdfToleratesAWildBeam) {
  const terrain::NorthEast centre{0.0, 0.0};
  const terrain::OffsetGrid cells{-40, -40, 2, 2, 41, 41};
  BeamSoA beams = some_beams(20, 3);
  // Truth at delta = 0: measured = DTM at the footprint; one beam 25 m wild.
  for (std::size_t b = 0; b < beams.size(); ++b) {
    beams.z_m[b] = world().dtm_map->query(terrain::NorthEast{beams.north_m[b], beams.east_m[b]}).depth_m;
  }
  beams.z_m[7] += 25.0;
  GridLikelihood lik;
  CellResiduals r;
  lik.residuals(*world().dtm_map, centre, cells, beams, MapLookup::kExact, 2, r);
  std::vector<double> g, t;
  residual_loglik(r, ProfileMode::kAbsolute, MeasurementPdf::kGaussian, 0, 0, g);
  residual_loglik(r, ProfileMode::kAbsolute, MeasurementPdf::kStudentT, 3.0, 0, t);
  const std::size_t centre_cell = 20 * 41 + 20;
  const auto best_t = static_cast<std::size_t>(std::max_element(t.begin(), t.end()) - t.begin());
  EXPECT_EQ(best_t, centre_cell);
  // The Gaussian is pulled: its peak is far less pronounced at the truth than the Student-t's.
  EXPECT_LT(g[centre_cell] - *std::max_element(g.begin(), g.end()), t[centre_cell] - *std::max_element(t.begin(), t.end()) + 1e-9);
}

TEST_F(Likelihood, BeamsOffTheMapAreMissingNotEvidence) {
  const terrain::NorthEast edge{1480.0, 0.0};  // the map ends at 1500 m north
  const terrain::OffsetGrid cells{-20, -20, 2, 2, 21, 21};
  BeamSoA beams = some_beams(8, 4);
  GridLikelihood lik;
  for (MapLookup lookup : {MapLookup::kExact, MapLookup::kLattice}) {
    CellStats st;
    lik.stats(*world().dtm_map, edge, cells, beams, lookup, 2, st);
    EXPECT_TRUE(st.any_valid());
    EXPECT_LT(*std::min_element(st.n.begin(), st.n.end()), 8.0F);
    EXPECT_EQ(*std::max_element(st.n.begin(), st.n.end()), 8.0F);
    for (float v : st.logdet) ASSERT_TRUE(std::isfinite(v));
  }
  CellStats far;
  lik.stats(*world().dtm_map, {9000.0, 0.0}, cells, beams, MapLookup::kAuto, 2, far);
  EXPECT_FALSE(far.any_valid());
}

}  // namespace
}  // namespace terrlab::nav

// The coupling of terrain navigation and an aided INS without DDS (issue 14): on a plane seabed the
// terrain measurement is linear, so the exact answer is a Kalman filter of the INS's own error model
// that fuses every beam directly. The closed loop (INS -> PMF -> information increments -> INS, the PMF
// following the INS's jumps) must give the INS that covariance, and so must feedback (the INS takes the
// PMF's posterior as its position marginal); fusing the PMF's posterior as an independent fix (the old
// coupling) must not.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include <Eigen/Eigenvalues>

#include "common/core/random_stream.h"
#include "common/core/rotations.h"
#include "common/core/wgs84.h"
#include "common/terrain/grid.h"
#include "common/terrain/make_map.h"
#include "ins_bridge/bias_model.h"
#include "terrain_nav/terrain_navigator.h"

namespace terrlab {
namespace {

constexpr double kGradN = 0.016, kGradE = 0.012;  // the plane's slope (2 %, along 37 deg)
constexpr double kRandomWalk = 0.05;              // m/sqrt(s): the INS's error, the PMF's drift model
constexpr double kRangeStdPct = 2.0;              // 1 m at 50 m range
constexpr double kSpeed = 2.0, kHeading = 0.3, kVehicleDepth = 50.0;

struct Plane {
  std::shared_ptr<const terrain::Grid> grid;
  std::shared_ptr<const terrain::Map> map;
  double depth_at(const terrain::NorthEast& p) const { return 100.0 + kGradN * p.north_m + kGradE * p.east_m; }
};

Plane make_plane() {
  Plane p;
  const terrain::LocalFrame frame({deg_to_rad(36.8), deg_to_rad(-121.9)});
  auto g = std::make_shared<terrain::Grid>(frame, terrain::GridGeometry{-2500.0, -2500.0, 10.0, 10.0, 501, 501});
  for (int r = 0; r < 501; ++r) {
    for (int c = 0; c < 501; ++c) g->set_depth_m(r, c, static_cast<float>(p.depth_at(g->node_position(r, c))));
  }
  p.grid = g;
  p.map = terrain::make_map(p.grid, terrain::Interpolation::kBilinear);
  return p;
}

struct LoopResult {
  Eigen::Matrix2d P_ins = Eigen::Matrix2d::Zero();  ///< the INS's horizontal covariance at the end
  Eigen::Matrix2d P_ref = Eigen::Matrix2d::Zero();  ///< the exact Kalman filter's
  std::uint32_t accepted = 0;
  double nis_per_dof = 0;  ///< mean NIS of the fused increments per degree of freedom
};

LoopResult closed_loop(nav::AidingFix coupling, int pings) {
  const Plane plane = make_plane();
  const terrain::LocalFrame& frame = plane.grid->frame();
  ins::BiasModelOptions io;
  io.heading_bias_rad = 0;
  io.surge_scale = 0;
  io.depth_bias_m = 0;
  io.heading_std_rad = 0;
  io.surge_scale_std = 0;
  io.random_walk_m_per_sqrt_s = kRandomWalk;
  io.initial_std_m = 10.0;
  io.depth_std_m = 0.0;
  ins::BiasModel ins(io, 11);

  nav::EstimatorConfig nc;
  nc.name = "pmf";
  nc.algorithm = nav::Algorithm::kPmf2d;
  nc.prior_from_nav = true;
  nc.half_width_m = 45.0;
  nc.cells = 201;
  nc.drift_std_m_per_sqrt_s = kRandomWalk;
  nc.aiding_fix = coupling;
  nav::TerrainNavigator navigator(nc, plane.map);
  nav::SensorModel sensor;
  sensor.range_std_pct = kRangeStdPct;
  sensor.beam_width_rad = 0;

  RandomStream noise(5, "test/coupling/range");
  Eigen::Matrix2d P_ref = Eigen::Matrix2d::Identity() * io.initial_std_m * io.initial_std_m;
  const Eigen::Vector2d g(kGradN, kGradE), dir(std::cos(kHeading), std::sin(kHeading));
  const double dt = 0.1;
  LoopResult out;
  for (int k = 0; k <= pings * 10; ++k) {
    const double t = k * dt;
    const Eigen::Vector2d p = Eigen::Vector2d(-600.0, -600.0) + dir * kSpeed * t;
    const terrain::GeoPoint geo = frame.to_geodetic({p.x(), p.y()});
    TruthSample truth;
    truth.stamp = from_seconds(t);
    truth.lat_rad = geo.lat_rad;
    truth.lon_rad = geo.lon_rad;
    truth.depth_m = kVehicleDepth;
    truth.attitude.heading = kHeading;
    truth.v_N_mps = Eigen::Vector3d(dir.x() * kSpeed, dir.y() * kSpeed, 0.0);
    ins.add_truth(truth);
    if (k > 0) P_ref += Eigen::Matrix2d::Identity() * kRandomWalk * kRandomWalk * dt;
    if (k % 10 != 0) continue;
    // A ping straight down: the range to the true plane, noisy.
    const ins::NavOutput o = *ins.nav_at(truth.stamp);
    const double true_range = plane.depth_at({p.x(), p.y()}) - kVehicleDepth;
    const double range = true_range + noise.normal(0.0, kRangeStdPct / 100.0 * true_range);
    nav::Nav n;
    n.stamp_ns = truth.stamp.count();
    n.lat_rad = o.lat_rad;
    n.lon_rad = o.lon_rad;
    n.depth_m = kVehicleDepth;
    n.attitude = Euler{0.0, 0.0, kHeading};
    n.cov_NE_m2 = o.cov_NE_m2;
    n.v_N_mps = o.v_N_mps;
    n.fixes_accepted = o.fixes_accepted;
    nav::Bat bat;
    bat.stamp_ns = n.stamp_ns;
    bat.sensor = "echo";
    nav::BatBeam beam;
    beam.triple = Eigen::Vector3d(range, 0.0, 0.0);
    bat.beams.push_back(beam);
    // The exact filter: this beam as a linear measurement g.delta, with the variance the PMF uses.
    const double r = std::pow(kRangeStdPct / 100.0 * range, 2);
    const double s = g.dot(P_ref * g) + r;
    const Eigen::Vector2d K = P_ref * g / s;
    P_ref = (Eigen::Matrix2d::Identity() - K * g.transpose()) * P_ref;
    const auto fix = navigator.process(n, bat, sensor);
    if (!fix) continue;
    ins::PositionFixSample f;
    f.t = truth.stamp;
    f.estimator = "pmf";
    f.lat_rad = fix->lat_rad;
    f.lon_rad = fix->lon_rad;
    f.cov_NED_m2 = fix->cov_NED_m2;
    f.kind = coupling == nav::AidingFix::kPosterior   ? ins::FixKind::kPosterior
             : coupling == nav::AidingFix::kFeedback ? ins::FixKind::kFeedback
                                                     : ins::FixKind::kRecursive;
    f.multimodal = fix->multimodal;
    if (fix->increment) {
      f.inc_lat_rad = fix->inc_lat_rad;
      f.inc_lon_rad = fix->inc_lon_rad;
      f.inc_info_NE_per_m2 = fix->increment->info_NE_per_m2;
    }
    if (ins.add_fix(f) != ins::FixOutcome::kAccepted) continue;
    // The INS moved: the PMF's navigation error follows (what the node sees as a jump).
    const ins::NavOutput after = *ins.nav_at(truth.stamp);
    const terrain::NorthEast a = frame.to_local({o.lat_rad, o.lon_rad}), b = frame.to_local({after.lat_rad, after.lon_rad});
    navigator.navigation_jump(Eigen::Vector2d(b.north_m - a.north_m, b.east_m - a.east_m));
  }
  out.P_ins = ins.latest().cov_NE_m2;
  out.P_ref = P_ref;
  out.accepted = ins.fix_counts().accepted;
  out.nis_per_dof = ins.fix_counts().nis_sum_accepted / std::max(1u, ins.fix_counts().nis_dof_sum_accepted);
  return out;
}

/// Variances along the slope and across it.
Eigen::Vector2d along_across(const Eigen::Matrix2d& P) {
  const Eigen::Vector2d u = Eigen::Vector2d(kGradN, kGradE).normalized(), v(-u.y(), u.x());
  return {u.dot(P * u), v.dot(P * v)};
}

TEST(ClosedLoopCoupling, InformationIncrementsGiveTheExactKalmanFilter) {
  const LoopResult r = closed_loop(nav::AidingFix::kInformation, 600);
  const Eigen::Vector2d ins = along_across(r.P_ins), ref = along_across(r.P_ref);
  std::cout << "information increments: INS sigma along/across the slope " << std::sqrt(ins.x()) << " / "
            << std::sqrt(ins.y()) << " m, exact " << std::sqrt(ref.x()) << " / " << std::sqrt(ref.y()) << " m, "
            << r.accepted << " increments fused, mean NIS per degree of freedom " << r.nis_per_dof << "\n";
  EXPECT_GT(r.accepted, 10u);
  EXPECT_NEAR(ins.x() / ref.x(), 1.0, 0.10) << "along the slope";
  EXPECT_NEAR(ins.y() / ref.y(), 1.0, 0.10) << "across the slope (no terrain information)";
}

TEST(ClosedLoopCoupling, FeedbackGivesTheExactKalmanFilter) {
  const LoopResult r = closed_loop(nav::AidingFix::kFeedback, 600);
  const Eigen::Vector2d ins = along_across(r.P_ins), ref = along_across(r.P_ref);
  std::cout << "feedback: INS sigma along/across the slope " << std::sqrt(ins.x()) << " / " << std::sqrt(ins.y())
            << " m, exact " << std::sqrt(ref.x()) << " / " << std::sqrt(ref.y()) << " m, " << r.accepted
            << " posteriors taken, mean NIS per degree of freedom " << r.nis_per_dof << "\n";
  EXPECT_GT(r.accepted, 10u);
  EXPECT_NEAR(ins.x() / ref.x(), 1.0, 0.10) << "along the slope";
  EXPECT_NEAR(ins.y() / ref.y(), 1.0, 0.10) << "across the slope (no terrain information)";
  EXPECT_GT(r.nis_per_dof, 0.75) << "the moves' statistic, per informed direction";
  EXPECT_LT(r.nis_per_dof, 1.25);
}

TEST(ClosedLoopCoupling, FusingThePosteriorAsIndependentIsOverconfident) {
  const LoopResult r = closed_loop(nav::AidingFix::kPosterior, 600);
  const Eigen::Vector2d ins = along_across(r.P_ins), ref = along_across(r.P_ref);
  std::cout << "posterior as independent fixes: INS sigma along/across " << std::sqrt(ins.x()) << " / "
            << std::sqrt(ins.y()) << " m, exact " << std::sqrt(ref.x()) << " / " << std::sqrt(ref.y()) << " m\n";
  EXPECT_LT(ins.x(), 0.5 * ref.x()) << "the double counting this issue removes";
}

}  // namespace
}  // namespace terrlab

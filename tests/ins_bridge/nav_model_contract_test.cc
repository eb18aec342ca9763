/// Contract over every NavModel that make_nav_model builds (STYLE.md §4): one parameterised suite, the same
/// truth and fixes for all, each model built from its `ins:` section as a scenario would. What a model
/// legitimately does differently is a declared capability of its case (Case below), not a skip.
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>

#include "common/core/rotations.h"
#include "common/core/wgs84.h"
#include "ins_bridge/ins_config.h"
#include "ins_bridge/make_nav_model.h"
#include "tests/ins_bridge/trajectory.h"

namespace terrlab::ins {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Case {
  std::string label;
  std::string yaml;           ///< the scenario's `ins:` section
  bool fuses_fixes = true;    ///< false: no filter; every fix is counted in rejected_no_filter
  bool random = true;         ///< draws from seeded streams: another seed gives another solution
  bool decimates = false;     ///< epochs are a subsample of the truth stamps (the IMU rate)
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.label; }

std::vector<Case> cases() {
  return {
      {"strapdown", "ins: {model: strapdown}\n", true, true, true},
      {"bias", "ins: {model: bias}\n", true, true, false},
      {"translation", "ins: {model: translation, translation: {north_m: 20, east_m: -10, down_m: 1}}\n", false,
       false, false},
  };
}

InsConfig config_of(const std::string& yaml) {
  auto doc = config::Document::from_string(yaml, "scenario.yaml");
  auto root = doc.root();
  InsConfig c = read_ins_config(root.section("ins"));
  root.finish();
  return c;
}

std::vector<TruthSample> track(double duration_s, double rate_hz = 100.0) {
  return testing::make_trajectory(testing::s_turn, deg_to_rad(36.8), deg_to_rad(-121.9), 50.0, duration_s, rate_hz, 2);
}

const std::vector<TruthSample>& track40() {
  static const std::vector<TruthSample> t = track(40.0);
  return t;
}

/// An independent fix stamped `ahead` after truth sample s (so between epochs), `north`/`east` metres off
/// the true position there, with an isotropic 1-sigma of `sigma_m`.
PositionFixSample fix_near(const TruthSample& s, double north, double east, double sigma_m,
                           SimTime ahead = std::chrono::milliseconds(3)) {
  PositionFixSample f;
  f.t = s.stamp + ahead;
  f.estimator = "contract";
  const double dt = to_seconds(ahead);
  const geo::GeoPoint p =
      geo::offset({s.lat_rad, s.lon_rad}, north + s.v_N_mps.x() * dt, east + s.v_N_mps.y() * dt, -s.depth_m);
  f.lat_rad = p.lat_rad;
  f.lon_rad = p.lon_rad;
  f.depth_m = s.depth_m;
  f.cov_NED_m2 = Eigen::Matrix3d::Identity() * sigma_m * sigma_m;
  f.kind = FixKind::kIndependent;
  return f;
}

double horizontal_distance(const NavOutput& a, const NavOutput& b) {
  const geo::NorthEast d = geo::displacement({a.lat_rad, a.lon_rad}, {b.lat_rad, b.lon_rad}, -a.depth_m);
  return std::hypot(d.north_m, d.east_m);
}

/// Every field, bit for bit.
bool identical(const NavOutput& a, const NavOutput& b) {
  return a.t == b.t && a.lat_rad == b.lat_rad && a.lon_rad == b.lon_rad && a.depth_m == b.depth_m &&
         a.roll_rad == b.roll_rad && a.pitch_rad == b.pitch_rad && a.heading_rad == b.heading_rad &&
         a.north_std_m == b.north_std_m && a.east_std_m == b.east_std_m && a.depth_std_m == b.depth_std_m &&
         a.roll_std_rad == b.roll_std_rad && a.pitch_std_rad == b.pitch_std_rad &&
         a.heading_std_rad == b.heading_std_rad && a.cov_NE_m2 == b.cov_NE_m2 && a.v_N_mps == b.v_N_mps &&
         a.fixes_accepted == b.fixes_accepted && a.fixes_rejected == b.fixes_rejected;
}

std::uint32_t total(const FixCounts& c) {
  return c.accepted + c.rejected_gate + c.rejected_late + c.rejected_invalid + c.rejected_no_filter +
         c.skipped_multimodal + c.no_information;
}

class NavModelContract : public ::testing::TestWithParam<Case> {
 protected:
  std::unique_ptr<NavModel> make(std::uint64_t seed = 7) const {
    auto m = make_nav_model(config_of(GetParam().yaml), seed);
    if (!m) throw std::logic_error("make_nav_model gave no model for " + GetParam().label);
    return m;
  }
  /// The truth up to and including sample `last`.
  static void feed(NavModel& m, std::size_t first, std::size_t last) {
    for (std::size_t k = first; k <= last; ++k) m.add_truth(track40()[k]);
  }
  /// The counter an outcome goes to: a model without a filter counts every fix in rejected_no_filter.
  std::uint32_t counter(const FixCounts& c, FixOutcome o) const {
    if (!GetParam().fuses_fixes) return c.rejected_no_filter;
    switch (o) {
      case FixOutcome::kAccepted: return c.accepted;
      case FixOutcome::kRejectedGate: return c.rejected_gate;
      case FixOutcome::kRejectedTooOld: return c.rejected_late;
      case FixOutcome::kRejectedInvalid: return c.rejected_invalid;
      case FixOutcome::kSkippedMultimodal: return c.skipped_multimodal;
      case FixOutcome::kNoInformation: return c.no_information;
      case FixOutcome::kPending: return 0;
    }
    return 0;
  }
  /// Offers a fix that must come out as `expected` (a model without a filter: rejected), be counted
  /// exactly once under it, and leave the latest solution untouched unless accepted.
  void expect_outcome(NavModel& m, const PositionFixSample& f, FixOutcome expected, const std::string& what) const {
    const FixCounts before = m.fix_counts();
    const SimTime t = track40()[latest_].stamp;
    const NavOutput nav_before = *m.nav_at(t);
    const FixOutcome got = m.add_fix(f);
    if (GetParam().fuses_fixes) {
      EXPECT_EQ(got, expected) << what;
    } else {
      EXPECT_NE(got, FixOutcome::kAccepted) << what;
      EXPECT_NE(got, FixOutcome::kPending) << what;
    }
    EXPECT_EQ(total(m.fix_counts()), total(before) + 1) << what << ": counted once";
    EXPECT_EQ(counter(m.fix_counts(), expected), counter(before, expected) + 1) << what << ": under its outcome";
    EXPECT_EQ(m.fix_counts().nis_sum_accepted, before.nis_sum_accepted) << what;
    // Skipped and uninformative fixes are counted but are not rejections (FixCounts::rejected()).
    const bool rejection = !GetParam().fuses_fixes || expected == FixOutcome::kRejectedGate ||
                           expected == FixOutcome::kRejectedTooOld || expected == FixOutcome::kRejectedInvalid;
    NavOutput nav_after = *m.nav_at(t);
    EXPECT_EQ(nav_after.fixes_rejected, nav_before.fixes_rejected + (rejection ? 1 : 0)) << what << ": the output says so";
    nav_after.fixes_rejected = nav_before.fixes_rejected;
    EXPECT_TRUE(identical(nav_after, nav_before)) << what << ": the solution must not change";
  }
  std::size_t latest_ = 0;
};

TEST_P(NavModelContract, EpochsAreIncreasingTruthStampsAndStaleTruthIsIgnored) {
  const auto truth = track(4.0, 200.0);  // twice the IMU rate
  const auto m = make();
  EXPECT_FALSE(m->nav_at(truth[0].stamp).has_value()) << "nothing before the first truth sample";
  EXPECT_FALSE(m->predict(truth[0].stamp).has_value());
  std::vector<SimTime> epochs;
  for (const TruthSample& s : truth) {
    m->add_truth(s);
    if (m->is_epoch(s.stamp)) epochs.push_back(s.stamp);
  }
  ASSERT_GE(epochs.size(), truth.size() / 2 - 1);
  if (GetParam().decimates) {
    EXPECT_LT(epochs.size(), truth.size()) << "declared decimating";
  } else {
    EXPECT_EQ(epochs.size(), truth.size()) << "every truth stamp is an epoch";
  }
  for (std::size_t i = 1; i < epochs.size(); ++i) ASSERT_LT(epochs[i - 1], epochs[i]);
  for (const TruthSample& s : truth) {
    const auto nav = m->nav_at(s.stamp);
    EXPECT_EQ(nav.has_value(), m->is_epoch(s.stamp)) << "nav_at exactly at the epochs";
    if (nav) {
      EXPECT_EQ(nav->t, s.stamp);
    }
    EXPECT_FALSE(m->is_epoch(s.stamp + SimTime(1)));
    EXPECT_FALSE(m->nav_at(s.stamp + SimTime(1)).has_value()) << "nav_at only at epochs";
  }
  // Stale truth (an old stamp, and the latest stamp again with other contents) changes nothing.
  const NavOutput last = *m->nav_at(epochs.back());
  TruthSample stale = truth[truth.size() / 2];
  stale.lat_rad += 1e-4;
  stale.stamp += SimTime(1);
  m->add_truth(stale);
  TruthSample again = truth.back();
  again.lon_rad += 1e-4;
  m->add_truth(again);
  EXPECT_FALSE(m->is_epoch(stale.stamp));
  EXPECT_TRUE(identical(*m->nav_at(epochs.back()), last));
  EXPECT_TRUE(identical(*m->predict(epochs.back()), last));
}

TEST_P(NavModelContract, EpochsOlderThanTheHistoryAreDropped) {
  const auto m = make();
  feed(*m, 0, track40().size() - 1);  // 40 s, history 30 s
  EXPECT_FALSE(m->nav_at(track40().front().stamp).has_value());
  EXPECT_FALSE(m->is_epoch(track40().front().stamp));
  EXPECT_TRUE(m->nav_at(track40().back().stamp).has_value());
  EXPECT_TRUE(m->nav_at(track40()[track40().size() - 2000].stamp).has_value()) << "20 s back is kept";
}

TEST_P(NavModelContract, PredictIsTheLatestEpochThereAndNothingBefore) {
  const auto m = make();
  feed(*m, 0, 500);
  const SimTime t = track40()[500].stamp;
  ASSERT_TRUE(m->is_epoch(t));
  EXPECT_TRUE(identical(*m->predict(t), *m->nav_at(t)));
  EXPECT_FALSE(m->predict(t - SimTime(1)).has_value());
  EXPECT_FALSE(m->predict(track40()[100].stamp).has_value());
  const auto p = m->predict(t + std::chrono::milliseconds(250));
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->t, t + std::chrono::milliseconds(250));
  EXPECT_FALSE(m->is_epoch(p->t)) << "a prediction is not an epoch";
}

TEST_P(NavModelContract, PredictionAgreesWithTheEpochThatFollowsIt) {
  const auto m = make();
  feed(*m, 0, 200);
  std::vector<double> steps;
  for (std::size_t k = 201; k < 1500; ++k) {
    const NavOutput now = *m->predict(track40()[k - 1].stamp);
    const auto step = m->predict(track40()[k].stamp);
    const auto half_s = m->predict(track40()[k - 1].stamp + std::chrono::milliseconds(500));
    ASSERT_TRUE(step && half_s);
    // No measurements in a prediction: the horizontal covariance does not shrink.
    EXPECT_GE(step->cov_NE_m2.trace(), now.cov_NE_m2.trace() * (1 - 1e-12)) << k;
    EXPECT_GE(half_s->cov_NE_m2.trace(), step->cov_NE_m2.trace() * (1 - 1e-12)) << k;
    m->add_truth(track40()[k]);
    const NavOutput next = *m->nav_at(track40()[k].stamp);
    steps.push_back(std::hypot(horizontal_distance(*step, next), step->depth_m - next.depth_m));
  }
  // A step is 15 mm at 1.5 m/s. The next epoch brings what a prediction cannot know (the aiding updates
  // of the strapdown INS, every 20th epoch; the bias model's random-walk draw, median 1.18 * 0.01 m/sqrt(s)
  // * sqrt(0.01 s) = 1.2 mm), so: typically within a tenth of the step, never as far as a whole step.
  std::sort(steps.begin(), steps.end());
  EXPECT_LT(steps[steps.size() / 2], 1.5e-3) << "median over " << steps.size() << " steps";
  EXPECT_LT(steps.back(), 15e-3) << "worst step";
  // Half a second ahead, against the epoch the model reaches there.
  double worst_half_s = 0, worst_depth = 0;
  const auto m2 = make();
  feed(*m2, 0, 800);
  for (std::size_t k = 800; k + 50 < 2000; k += 50) {
    const auto p = m2->predict(track40()[k + 50].stamp);
    ASSERT_TRUE(p.has_value());
    feed(*m2, k + 1, k + 50);
    const NavOutput there = *m2->nav_at(track40()[k + 50].stamp);
    worst_half_s = std::max(worst_half_s, horizontal_distance(*p, there));
    worst_depth = std::max(worst_depth, std::abs(p->depth_m - there.depth_m));
  }
  EXPECT_LT(worst_half_s, 0.05) << "0.5 s ahead (0.75 m travelled on an S-turn)";
  EXPECT_LT(worst_depth, 0.05) << "0.5 s ahead (at most 4 cm of depth change at 3 degrees of pitch)";
}

TEST_P(NavModelContract, CovarianceIsFiniteSymmetricPsdAndMatchesTheStds) {
  const auto m = make();
  auto check = [](const NavOutput& o, const std::string& where) {
    const Eigen::Matrix2d& P = o.cov_NE_m2;
    ASSERT_TRUE(P.allFinite()) << where;
    ASSERT_TRUE(std::isfinite(o.lat_rad) && std::isfinite(o.lon_rad) && std::isfinite(o.depth_m)) << where;
    EXPECT_NEAR(P(0, 1), P(1, 0), 1e-12 * P.cwiseAbs().maxCoeff()) << where;
    const Eigen::Vector2d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(0.5 * (P + P.transpose())).eigenvalues();
    EXPECT_GE(ev.minCoeff(), -1e-12 * ev.maxCoeff()) << where;
    EXPECT_GT(ev.maxCoeff(), 0.0) << where;
    EXPECT_NEAR(o.north_std_m * o.north_std_m, P(0, 0), 1e-12 * P(0, 0)) << where;
    EXPECT_NEAR(o.east_std_m * o.east_std_m, P(1, 1), 1e-12 * P(1, 1)) << where;
    for (double s : {o.north_std_m, o.east_std_m, o.depth_std_m, o.roll_std_rad, o.pitch_std_rad, o.heading_std_rad}) {
      EXPECT_TRUE(std::isfinite(s) && s >= 0) << where << ": std " << s;
    }
  };
  for (std::size_t k = 0; k < 3000; ++k) {
    m->add_truth(track40()[k]);
    // Fixes of every shape: a sharp one, a wide one, a strongly correlated one, a rank-1 increment.
    if (k % 300 == 150) m->add_fix(fix_near(track40()[k - 100], 0.5, -0.3, 0.1));
    if (k % 300 == 0 && k > 0) m->add_fix(fix_near(track40()[k - 20], 1.0, 1.0, 5.0));
    if (k % 300 == 75) {
      PositionFixSample f = fix_near(track40()[k - 50], 0.2, 0.0, 1.0);
      f.cov_NED_m2.topLeftCorner<2, 2>() << 4.0, 3.99, 3.99, 4.0;
      m->add_fix(f);
    }
    if (k % 300 == 225) {
      PositionFixSample f = fix_near(track40()[k - 10], 0.0, 0.0, 1.0);
      f.kind = FixKind::kRecursive;
      f.inc_lat_rad = f.lat_rad;
      f.inc_lon_rad = f.lon_rad;
      f.inc_info_NE_per_m2 << 0.5, 0.5, 0.5, 0.5;  // rank 1: along north-east only
      m->add_fix(f);
    }
    if (const auto o = m->nav_at(track40()[k].stamp)) check(*o, "epoch " + std::to_string(k));
    if (k % 100 == 0) check(*m->predict(track40()[k].stamp + std::chrono::seconds(5)), "prediction at " + std::to_string(k));
  }
  if (GetParam().fuses_fixes) {
    EXPECT_GT(m->fixes_accepted(), 30U);
  }
}

TEST_P(NavModelContract, InvalidFixesAreRejectedCountedAndChangeNothing) {
  const auto m = make();
  latest_ = 1000;
  feed(*m, 0, latest_);
  const TruthSample& s = track40()[900];
  std::vector<std::pair<std::string, PositionFixSample>> bad;
  PositionFixSample f = fix_near(s, 0, 0, 1.0);
  f.lat_rad = kNaN;
  bad.emplace_back("NaN latitude", f);
  f = fix_near(s, 0, 0, 1.0);
  f.lon_rad = std::numeric_limits<double>::infinity();
  bad.emplace_back("infinite longitude", f);
  f = fix_near(s, 0, 0, 1.0);
  f.cov_NED_m2(1, 1) = kNaN;
  bad.emplace_back("NaN covariance", f);
  f = fix_near(s, 0, 0, 1.0);
  f.cov_NED_m2(0, 1) = 0.5;  // (1, 0) stays 0
  bad.emplace_back("asymmetric covariance", f);
  f = fix_near(s, 0, 0, 1.0);
  f.cov_NED_m2.topLeftCorner<2, 2>() << 1.0, 2.0, 2.0, 1.0;  // eigenvalues 3 and -1
  bad.emplace_back("indefinite covariance", f);
  f = fix_near(s, 0, 0, 1.0);
  f.cov_NED_m2.topLeftCorner<2, 2>().setZero();
  bad.emplace_back("zero covariance", f);
  f = fix_near(s, 0, 0, 1.0);
  f.kind = FixKind::kRecursive;
  f.inc_lat_rad = f.lat_rad;
  f.inc_lon_rad = kNaN;
  f.inc_info_NE_per_m2 = Eigen::Matrix2d::Identity();
  bad.emplace_back("recursive, NaN increment", f);
  f.inc_lon_rad = f.lon_rad;
  f.inc_info_NE_per_m2 << -1.0, 0.0, 0.0, 2.0;
  bad.emplace_back("recursive, indefinite information", f);
  for (const auto& [what, fix] : bad) expect_outcome(*m, fix, FixOutcome::kRejectedInvalid, what);
  // Invalid in the future too: judged on arrival, not left pending.
  f = fix_near(track40()[latest_ + 100], 0, 0, 1.0);
  f.lat_rad = kNaN;
  expect_outcome(*m, f, FixOutcome::kRejectedInvalid, "NaN fix from the future");
}

TEST_P(NavModelContract, MultimodalAndUninformativeFixesAreSkippedAndCounted) {
  const auto m = make();
  latest_ = 1000;
  feed(*m, 0, latest_);
  PositionFixSample f = fix_near(track40()[950], 0, 0, 1.0);
  f.multimodal = true;
  expect_outcome(*m, f, FixOutcome::kSkippedMultimodal, "multimodal");
  f = fix_near(track40()[950], 0, 0, 1.0);
  f.kind = FixKind::kRecursive;  // no increment yet
  expect_outcome(*m, f, FixOutcome::kNoInformation, "recursive without new information");
}

TEST_P(NavModelContract, FixOlderThanTheHistoryIsRejectedTooOld) {
  const auto m = make();
  latest_ = 3500;  // 35 s; history 30 s
  feed(*m, 0, latest_);
  expect_outcome(*m, fix_near(track40()[200], 0, 0, 1.0), FixOutcome::kRejectedTooOld, "a 33 s old fix");
}

TEST_P(NavModelContract, FixFarOutsideTheGateIsRejectedAndChangesNothing) {
  const auto m = make();
  latest_ = 1000;
  feed(*m, 0, latest_);
  expect_outcome(*m, fix_near(track40()[990], 500.0, 0.0, 1.0), FixOutcome::kRejectedGate, "500 m off, 1 m sigma");
}

TEST_P(NavModelContract, AcceptedFixIsCountedWithItsNisAndPullsTheSolution) {
  const auto m = make();
  feed(*m, 0, 1000);
  const TruthSample& s = track40()[990];
  const NavOutput before = *m->nav_at(s.stamp);
  const FixCounts counts_before = m->fix_counts();
  PositionFixSample f = fix_near(s, 0, 0, 0.2, SimTime(0));  // exactly at an epoch
  const FixOutcome o = m->add_fix(f);
  const NavOutput after = *m->nav_at(s.stamp);
  if (!GetParam().fuses_fixes) {
    EXPECT_EQ(m->fix_counts().rejected_no_filter, counts_before.rejected_no_filter + 1);
    EXPECT_EQ(m->fixes_accepted(), 0U);
    EXPECT_EQ(after.fixes_rejected, before.fixes_rejected + 1);
    return;
  }
  ASSERT_EQ(o, FixOutcome::kAccepted);
  const FixCounts& c = m->fix_counts();
  EXPECT_EQ(c.accepted, counts_before.accepted + 1);
  EXPECT_EQ(c.nis_dof_sum_accepted, counts_before.nis_dof_sum_accepted + 2) << "an independent fix: 2 dof";
  EXPECT_GE(c.nis_sum_accepted, counts_before.nis_sum_accepted);
  EXPECT_TRUE(std::isfinite(c.nis_sum_accepted));
  EXPECT_EQ(after.fixes_accepted, before.fixes_accepted + 1);
  EXPECT_EQ(after.fixes_rejected, before.fixes_rejected);
  NavOutput at_fix;
  at_fix.lat_rad = f.lat_rad;
  at_fix.lon_rad = f.lon_rad;
  at_fix.depth_m = s.depth_m;
  EXPECT_LT(horizontal_distance(after, at_fix), horizontal_distance(before, at_fix)) << "towards the fix";
  EXPECT_LT(after.cov_NE_m2.trace(), before.cov_NE_m2.trace()) << "more certain";
  // A rank-1 recursive increment counts one degree of freedom.
  PositionFixSample r = fix_near(track40()[995], 0, 0, 1.0, SimTime(0));
  r.kind = FixKind::kRecursive;
  r.inc_lat_rad = r.lat_rad;
  r.inc_lon_rad = r.lon_rad;
  r.inc_info_NE_per_m2 << 1.0, 0.0, 0.0, 0.0;
  ASSERT_EQ(m->add_fix(r), FixOutcome::kAccepted);
  EXPECT_EQ(m->fix_counts().nis_dof_sum_accepted, counts_before.nis_dof_sum_accepted + 3);
}

TEST_P(NavModelContract, FutureFixIsPendingUntilTheModelGetsThereThenCounted) {
  const auto m = make();
  feed(*m, 0, 1000);
  const SimTime t = track40()[1000].stamp;
  const NavOutput before = *m->nav_at(t);
  const PositionFixSample f = fix_near(track40()[1020], 1.0, 0.0, 0.5);  // 0.2 s ahead, between epochs
  const FixOutcome o = m->add_fix(f);
  if (!GetParam().fuses_fixes) {
    EXPECT_NE(o, FixOutcome::kPending) << "no filter: decided at once";
    EXPECT_EQ(m->fix_counts().rejected_no_filter, 1U);
    return;
  }
  ASSERT_EQ(o, FixOutcome::kPending);
  EXPECT_EQ(total(m->fix_counts()), 0U) << "a pending fix is counted when it is decided";
  EXPECT_TRUE(identical(*m->nav_at(t), before));
  feed(*m, 1001, 1020);
  EXPECT_EQ(m->fixes_accepted(), 0U) << "the epoch before the fix's stamp does not decide it";
  feed(*m, 1021, 1021);
  EXPECT_EQ(m->fixes_accepted(), 1U) << "decided once the model has passed its stamp";
  EXPECT_EQ(total(m->fix_counts()), 1U);
  // It was fused at its own stamp, as if it had arrived late.
  const auto late = make();
  feed(*late, 0, 1021);
  ASSERT_EQ(late->add_fix(f), FixOutcome::kAccepted);
  const SimTime t2 = track40()[1021].stamp;
  EXPECT_LT(horizontal_distance(*m->nav_at(t2), *late->nav_at(t2)), 1e-9);
  EXPECT_NEAR(m->nav_at(t2)->cov_NE_m2.trace(), late->nav_at(t2)->cov_NE_m2.trace(), 1e-12);
}

TEST_P(NavModelContract, CountsAddUpToEveryFixOfferedAndTheOutputsCarryThem) {
  const auto m = make();
  std::uint32_t offered = 0;
  for (std::size_t k = 0; k < 3000; ++k) {
    m->add_truth(track40()[k]);
    if (k % 97 == 0 && k > 0) {
      PositionFixSample f = fix_near(track40()[k - (k % 3) * 40], 0.3 * (k % 5), -0.2, 1.0);
      if (k % 7 == 0) f.multimodal = true;
      if (k % 11 == 0) f.lat_rad = kNaN;
      if (k % 13 == 0) f = fix_near(track40()[k], 300.0, 0.0, 1.0);  // gated
      if (k % 17 == 0) f.t = track40()[k].stamp + std::chrono::milliseconds(400);  // pending
      const FixOutcome o = m->add_fix(f);
      ++offered;
      EXPECT_TRUE(GetParam().fuses_fixes || (o != FixOutcome::kAccepted && o != FixOutcome::kPending));
    }
    if (const auto nav = m->nav_at(track40()[k].stamp)) {
      ASSERT_EQ(nav->fixes_accepted, m->fixes_accepted());
      ASSERT_EQ(nav->fixes_rejected, m->fixes_rejected());
    }
  }
  const FixCounts& c = m->fix_counts();
  EXPECT_EQ(total(c), offered) << "every fix is counted once, the pending ones once decided";
  EXPECT_EQ(m->fixes_rejected(), c.rejected_gate + c.rejected_late + c.rejected_invalid + c.rejected_no_filter);
  if (GetParam().fuses_fixes) {
    EXPECT_GT(c.accepted, 0U);
    EXPECT_GT(c.rejected_gate, 0U);
    EXPECT_GT(c.rejected_invalid, 0U);
    EXPECT_GT(c.skipped_multimodal, 0U);
    EXPECT_EQ(c.rejected_no_filter, 0U);
  } else {
    EXPECT_EQ(c.rejected_no_filter, offered);
  }
}

/// A run: the whole track with fixes delivered by `deliver` (called after each truth sample).
std::vector<NavOutput> run(NavModel& m, const std::function<void(NavModel&, std::size_t)>& deliver) {
  std::vector<NavOutput> out;
  for (std::size_t k = 0; k < 2500; ++k) {
    m.add_truth(track40()[k]);
    deliver(m, k);
    if (const auto o = m.nav_at(track40()[k].stamp)) out.push_back(*o);
  }
  return out;
}

std::vector<PositionFixSample> some_fixes() {
  std::vector<PositionFixSample> v;
  for (std::size_t k = 300; k < 2200; k += 250) v.push_back(fix_near(track40()[k], 0.4, -0.6, 0.8));
  return v;
}

TEST_P(NavModelContract, SameSeedSameSolutionAndOnlyRandomModelsDependOnTheSeed) {
  const auto fixes = some_fixes();
  auto deliver = [&](NavModel& m, std::size_t k) {
    for (const auto& f : fixes) {
      if (f.t > track40()[k].stamp - std::chrono::milliseconds(1500) &&
          f.t <= track40()[k].stamp - std::chrono::milliseconds(1490)) {
        m.add_fix(f);
      }
    }
  };
  const auto a = make(11), b = make(11), c = make(12);
  const auto ra = run(*a, deliver), rb = run(*b, deliver), rc = run(*c, deliver);
  ASSERT_EQ(ra.size(), rb.size());
  bool same = true, same_other_seed = ra.size() == rc.size();
  for (std::size_t i = 0; i < ra.size(); ++i) {
    same = same && identical(ra[i], rb[i]);
    same_other_seed = same_other_seed && identical(ra[i], rc[i]);
  }
  EXPECT_TRUE(same) << "same seed, same inputs: bit-identical solutions";
  EXPECT_EQ(a->fix_counts().nis_sum_accepted, b->fix_counts().nis_sum_accepted);
  EXPECT_EQ(same_other_seed, !GetParam().random) << "another seed changes the solution iff the model is random";
}

TEST_P(NavModelContract, DelayedFixesGiveTheSameSolutionWhateverTheArrivalOrder) {
  const auto fixes = some_fixes();
  // On time: each as soon as the model has passed its stamp.
  auto on_time = [&](NavModel& m, std::size_t k) {
    for (const auto& f : fixes) {
      if (f.t <= track40()[k].stamp && (k == 0 || f.t > track40()[k - 1].stamp)) m.add_fix(f);
    }
  };
  // Early: all at the start (pending).
  auto early = [&](NavModel& m, std::size_t k) {
    if (k == 0) for (const auto& f : fixes) m.add_fix(f);
  };
  // Late and out of order: in pairs, the later fix of a pair first, 3 s after the earlier one's stamp.
  auto shuffled = [&](NavModel& m, std::size_t k) {
    for (std::size_t i = 0; i + 1 < fixes.size(); i += 2) {
      const SimTime due = fixes[i].t + std::chrono::seconds(3);
      if (k > 0 && due <= track40()[k].stamp && due > track40()[k - 1].stamp) {
        m.add_fix(fixes[i + 1]);
        m.add_fix(fixes[i]);
      }
    }
    if (fixes.size() % 2 == 1 && k == 2499) m.add_fix(fixes.back());
  };
  const auto a = make(), b = make(), c = make(), none = make();
  run(*a, on_time);
  run(*b, early);
  run(*c, shuffled);
  run(*none, [](NavModel&, std::size_t) {});
  const SimTime end = track40()[2499].stamp;
  EXPECT_EQ(GetParam().fuses_fixes, horizontal_distance(*a->nav_at(end), *none->nav_at(end)) > 1e-3)
      << "the fixes must show in the final solution iff the model fuses them";
  EXPECT_EQ(a->fixes_accepted(), GetParam().fuses_fixes ? fixes.size() : 0U);
  EXPECT_EQ(b->fixes_accepted(), a->fixes_accepted());
  EXPECT_EQ(c->fixes_accepted(), a->fixes_accepted());
  // Compare the epochs after the last fix: from then on every run has fused them all.
  for (std::size_t k = 2300; k < 2500; ++k) {
    const SimTime t = track40()[k].stamp;
    if (!a->is_epoch(t)) continue;
    const NavOutput na = *a->nav_at(t), nb = *b->nav_at(t), nc = *c->nav_at(t);
    ASSERT_LT(horizontal_distance(na, nb), 1e-9) << "pending vs on time, epoch " << k;
    ASSERT_LT(horizontal_distance(na, nc), 1e-9) << "late and out of order vs on time, epoch " << k;
    ASSERT_TRUE(na.cov_NE_m2.isApprox(nb.cov_NE_m2, 1e-12)) << k;
    ASSERT_TRUE(na.cov_NE_m2.isApprox(nc.cov_NE_m2, 1e-12)) << k;
    ASSERT_NEAR(na.heading_rad, nc.heading_rad, 1e-12) << k;
  }
}

TEST_P(NavModelContract, LateFixChangesTheEpochsFromItsStampOnOnly) {
  const auto m = make(), ref = make();
  feed(*m, 0, 1500);
  feed(*ref, 0, 1500);
  const PositionFixSample f = fix_near(track40()[1000], 1.5, 0.5, 0.5);  // 5 s late
  const FixOutcome o = m->add_fix(f);
  EXPECT_EQ(o == FixOutcome::kAccepted, GetParam().fuses_fixes);
  // Fused at the epoch t_j <= t_f < t_{j+1} (nav_model.h, aided_ins.h): t_j is the 1000th truth sample.
  const SimTime t_j = track40()[1000].stamp;
  ASSERT_TRUE(ref->is_epoch(t_j));
  std::size_t changed = 0;
  for (std::size_t k = 600; k <= 1500; ++k) {
    const SimTime t = track40()[k].stamp;
    if (!ref->is_epoch(t)) continue;
    NavOutput a = *m->nav_at(t);
    const NavOutput r = *ref->nav_at(t);
    a.fixes_accepted = r.fixes_accepted;  // the counts in an output are the model's at the time of asking
    a.fixes_rejected = r.fixes_rejected;
    if (t < t_j) {
      ASSERT_TRUE(identical(a, r)) << "epoch " << k << " before the fix's epoch changed";
    } else if (GetParam().fuses_fixes) {
      ASSERT_FALSE(identical(a, r)) << "epoch " << k << " after the fix does not reflect it";
      ++changed;
    }
  }
  if (GetParam().fuses_fixes) {
    EXPECT_GT(changed, 400U);
  }
}

/// The NIS gate is decided at every computation of a fix's epoch (KeptFix), so a sharp fix that arrives before an
/// older, wider one it agrees with is first rejected against the uncorrected state, then accepted once the older
/// one is fused: the solution and the counts are those of stamp order. Here: a wide fix F1 and a sharp fix F2
/// 0.5 s later, both 4 sigma_INS off the solution; in order NIS(F1) ~ 8 and NIS(F2) ~ 7 (both accepted); F2 first,
/// NIS(F2) ~ 15 > 13.8 (rejected until F1 arrives).
TEST_P(NavModelContract, GateDecisionDoesNotDependOnArrivalOrder) {
  if (!GetParam().fuses_fixes) return;  // nothing is gated
  const auto in_order = make(), reversed = make();
  feed(*in_order, 0, 1600);
  feed(*reversed, 0, 1600);
  const NavOutput n1 = *in_order->nav_at(track40()[1000].stamp);
  const double p = n1.cov_NE_m2.eigenvalues().real().maxCoeff();
  auto fix = [&](std::size_t k, double variance_m2) {
    const NavOutput nk = *in_order->nav_at(track40()[k].stamp);
    PositionFixSample f;
    f.t = nk.t;
    f.estimator = "contract";
    const geo::GeoPoint q = geo::offset({nk.lat_rad, nk.lon_rad}, 4.0 * std::sqrt(p), 0.0, -nk.depth_m);
    f.lat_rad = q.lat_rad;
    f.lon_rad = q.lon_rad;
    f.cov_NED_m2 = Eigen::Matrix3d::Identity() * variance_m2;
    return f;
  };
  const PositionFixSample f1 = fix(1000, p), f2 = fix(1050, 0.04 * p);
  EXPECT_EQ(in_order->add_fix(f1), FixOutcome::kAccepted);
  EXPECT_EQ(in_order->add_fix(f2), FixOutcome::kAccepted);
  EXPECT_EQ(reversed->add_fix(f2), FixOutcome::kRejectedGate) << "the case this test is about";
  EXPECT_EQ(reversed->add_fix(f1), FixOutcome::kAccepted);
  EXPECT_EQ(reversed->fixes_accepted(), in_order->fixes_accepted());
  EXPECT_EQ(reversed->fixes_rejected(), in_order->fixes_rejected());
  const SimTime end = track40()[1600].stamp;
  EXPECT_LT(horizontal_distance(*in_order->nav_at(end), *reversed->nav_at(end)), 1e-9);
}

TEST(NavModelContractCoverage, EveryModelOfMakeNavModelIsInTheSuite) {
  std::vector<std::string> in_suite;
  for (const Case& c : cases()) in_suite.push_back(config_of(c.yaml).model == InsModelKind::kExternal ? "" : c.label);
  const std::vector<std::pair<std::string, InsModelKind>> kinds = {
      {"strapdown", InsModelKind::kStrapdown}, {"bias", InsModelKind::kBias},
      {"translation", InsModelKind::kTranslation}, {"external", InsModelKind::kExternal}};
  for (const auto& [name, kind] : kinds) {
    InsConfig c;
    c.model = kind;
    const bool made = make_nav_model(c, 1) != nullptr;
    const bool covered = std::find(in_suite.begin(), in_suite.end(), name) != in_suite.end();
    EXPECT_EQ(made, covered) << name << (made ? " is a NavModel missing from the suite" : " is not a NavModel");
  }
}

}  // namespace

INSTANTIATE_TEST_SUITE_P(All, NavModelContract, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& i) { return i.param.label; });

}  // namespace terrlab::ins

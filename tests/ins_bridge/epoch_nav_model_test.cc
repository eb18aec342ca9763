/// The part every epoch-keeping navigation model shares: queries from the history, the first look at a fix.
#include "ins_bridge/epoch_nav_model.h"

#include <gtest/gtest.h>

#include <cmath>

namespace terrlab::ins {
namespace {

struct ToyEpoch {
  SimTime t{0};
  double lat_rad = 0;
};

/// Epochs are the truth stamps; fixes are screened and otherwise only counted as accepted.
class ToyModel final : public EpochNavModel<ToyEpoch> {
 public:
  ToyModel() : EpochNavModel(10.0) {}
  void add_truth(const TruthSample& truth) override { history_.push({truth.stamp, truth.lat_rad}); }
  FixOutcome add_fix(const PositionFixSample& fix) override {
    if (const auto o = screen(fix)) return *o;
    counts_.count(FixOutcome::kAccepted, 1.0);
    return FixOutcome::kAccepted;
  }
  std::optional<NavOutput> predict(SimTime) const override { return std::nullopt; }
  std::size_t pending() const { return pending_.size(); }

 private:
  NavOutput output(const ToyEpoch& e) const override {
    NavOutput o;
    o.t = e.t;
    o.lat_rad = e.lat_rad;
    return o;
  }
};

SimTime s(int v) { return std::chrono::seconds(v); }

PositionFixSample fix_at(SimTime t) {
  PositionFixSample f;
  f.t = t;
  f.lat_rad = 0.6;
  f.cov_NED_m2 = Eigen::Matrix3d::Identity() * 4.0;
  return f;
}

TEST(EpochNavModel, AnswersEpochQueriesFromTheHistory) {
  ToyModel m;
  for (int k = 0; k <= 3; ++k) {
    TruthSample t;
    t.stamp = s(k);
    t.lat_rad = 0.1 * k;
    m.add_truth(t);
  }
  EXPECT_TRUE(m.is_epoch(s(2)));
  EXPECT_FALSE(m.is_epoch(s(2) + SimTime(1)));
  ASSERT_TRUE(m.nav_at(s(3)));
  EXPECT_DOUBLE_EQ(m.nav_at(s(3))->lat_rad, 0.3);
  EXPECT_FALSE(m.nav_at(s(4)));
}

TEST(EpochNavModel, ScreensFixesBeforeTheyAreFused) {
  ToyModel m;
  EXPECT_EQ(m.add_fix(fix_at(s(0))), FixOutcome::kPending) << "no epoch yet";
  TruthSample t;
  t.stamp = s(1);
  m.add_truth(t);
  PositionFixSample bad = fix_at(s(1));
  bad.lat_rad = std::nan("");
  EXPECT_EQ(m.add_fix(bad), FixOutcome::kRejectedInvalid);
  EXPECT_EQ(m.fix_counts().rejected_invalid, 1U);
  EXPECT_EQ(m.add_fix(fix_at(s(2))), FixOutcome::kPending) << "after the latest epoch";
  EXPECT_EQ(m.pending(), 2U);
  EXPECT_EQ(m.add_fix(fix_at(s(1))), FixOutcome::kAccepted) << "at an epoch: the model fuses it";
  EXPECT_EQ(m.fix_counts().accepted, 1U);
}

}  // namespace
}  // namespace terrlab::ins

/// The epoch history every ins_bridge model keeps for delayed fixes, and the fixes that wait for it.
#include "ins_bridge/epoch_history.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <utility>

namespace terrlab::ins {
namespace {

struct Epoch {
  SimTime t{0};
  int value = 0;
};

SimTime ms(int v) { return std::chrono::milliseconds(v); }

/// Epochs every 300 ms from 0 to last_ms, value = index.
EpochHistory<Epoch> every_300ms(int last_ms, double span_s = 1.0) {
  EpochHistory<Epoch> h(span_s);
  for (int t = 0, i = 0; t <= last_ms; t += 300, ++i) h.push({ms(t), i});
  return h;
}

TEST(EpochHistory, KeepsWhatAFixUpToTheSpanBackNeeds) {
  const EpochHistory<Epoch> h = every_300ms(3000);  // 0, 300, ..., 3000
  // The oldest kept is the last epoch at or before 3000 - 1000 ms: 1800.
  EXPECT_EQ(h.oldest().t, ms(1800));
  EXPECT_EQ(h.latest().t, ms(3000));
  EXPECT_EQ(h.size(), 5U);
  ASSERT_TRUE(h.index_of(ms(2000)).has_value());
  EXPECT_EQ(h[*h.index_of(ms(2000))].t, ms(1800)) << "a fix a span back still has its epoch";
  EXPECT_FALSE(h.index_of(ms(1799)).has_value()) << "older than the history";
}

TEST(EpochHistory, AtLeastTwoEpochsStay) {
  EpochHistory<Epoch> h(0.001);
  h.push({ms(0), 0});
  h.push({ms(1000), 1});
  h.push({ms(2000), 2});
  EXPECT_EQ(h.size(), 2U);
  EXPECT_EQ(h.oldest().t, ms(1000));
}

TEST(EpochHistory, FindsExactEpochsAndTheEpochOfAFix) {
  const EpochHistory<Epoch> h = every_300ms(900, 10.0);  // 0, 300, 600, 900
  ASSERT_NE(h.find(ms(600)), nullptr);
  EXPECT_EQ(h.find(ms(600))->value, 2);
  EXPECT_EQ(h.find(ms(601)), nullptr);
  EXPECT_EQ(h.find(ms(1200)), nullptr);
  EXPECT_EQ(h.index_of(ms(0)), std::optional<std::size_t>(0));
  EXPECT_EQ(h.index_of(ms(599)), std::optional<std::size_t>(1));
  EXPECT_EQ(h.index_of(ms(600)), std::optional<std::size_t>(2)) << "t_j <= t < t_j+1";
  EXPECT_EQ(h.index_of(ms(5000)), std::optional<std::size_t>(3)) << "after the latest: the latest";
  EXPECT_FALSE(h.index_of(ms(-1)).has_value());
  EXPECT_FALSE(EpochHistory<Epoch>(1.0).index_of(ms(0)).has_value()) << "empty";
}

TEST(EpochHistory, RepropagatesEveryLaterEpochFromItsPredecessorInOrder) {
  EpochHistory<Epoch> h = every_300ms(1500, 10.0);  // values 0..5
  h[2].value = 100;
  std::vector<std::pair<int, int>> calls;
  h.repropagate_after(2, [&](const Epoch& prev, Epoch& next) {
    calls.emplace_back(prev.value, next.value);
    next.value = prev.value + 1;
  });
  EXPECT_EQ(calls, (std::vector<std::pair<int, int>>{{100, 3}, {101, 4}, {102, 5}}));
  EXPECT_EQ(h.latest().value, 103);
  EXPECT_EQ(h[1].value, 1) << "epochs before the fix stay";
}

TEST(EpochHistory, RefusesASpanThatKeepsNothing) {
  for (double bad : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    try {
      EpochHistory<Epoch> h(bad);
      FAIL() << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()).rfind("history_s must be > 0, got ", 0), 0U) << e.what();
    }
  }
}

TEST(PendingFixes, HandsOutTheDueFixesInArrivalOrderAndKeepsTheRest) {
  PendingFixes p;
  for (int t : {500, 200, 900, 300}) {
    PositionFixSample f;
    f.t = ms(t);
    f.estimator = std::to_string(t);
    p.hold(f);
  }
  const auto due = p.take_due(ms(500));
  ASSERT_EQ(due.size(), 3U);
  EXPECT_EQ(due[0].estimator, "500");
  EXPECT_EQ(due[1].estimator, "200");
  EXPECT_EQ(due[2].estimator, "300");
  EXPECT_EQ(p.size(), 1U);
  EXPECT_TRUE(p.take_due(ms(899)).empty());
  EXPECT_EQ(p.take_due(ms(900)).front().estimator, "900");
  EXPECT_EQ(p.size(), 0U);
}

}  // namespace
}  // namespace terrlab::ins

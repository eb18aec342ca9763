/// RealtimePacer (common/dds/realtime_pacer.h): steps are not started before t0 + k * step, a step finishing
/// after the next one is due is counted late, and the schedule is absolute (a late step is caught up).
#include <gtest/gtest.h>

#include <thread>

#include "common/dds/realtime_pacer.h"

namespace terrlab::dds {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

TEST(RealtimePacer, PacesStepsAgainstTheWallClock) {
  RealtimePacer pacer(20ms);
  pacer.wait_until_due(0);
  pacer.finished(0);  // t0 = now - 20 ms: step 1 is due at once
  const auto start = Clock::now();
  for (uint64_t k = 1; k <= 10; ++k) {
    pacer.wait_until_due(k);
    pacer.finished(k);
  }
  // Step 10 started at t0 + 10 * 20 ms = start + 180 ms.
  EXPECT_GE(Clock::now() - start, 180ms);
  EXPECT_LT(Clock::now() - start, 400ms);
  EXPECT_EQ(pacer.late_steps(), 0u);
}

TEST(RealtimePacer, CountsLateStepsAndCatchesUp) {
  RealtimePacer pacer(100ms);
  const auto s0 = Clock::now();
  pacer.finished(0);  // step k due at s0 + (k - 1) * 100 ms
  int polls = 0;
  pacer.wait_until_due(1, [&] { ++polls; });
  std::this_thread::sleep_for(350ms);  // step 1 overruns: it should have ended by s0 + 100 ms
  pacer.finished(1);
  EXPECT_EQ(pacer.late_steps(), 1u);
  EXPECT_GE(pacer.worst_lateness(), 200ms);
  // Steps 2, 3 and 4 were due during the overrun: they start at once (absolute schedule); 2 and 3 end after
  // the next step was due (late), 4 ends before step 5 is due at s0 + 400 ms.
  for (uint64_t k = 2; k <= 4; ++k) {
    pacer.wait_until_due(k);
    pacer.finished(k);
  }
  EXPECT_LT(Clock::now() - s0, 400ms);
  EXPECT_EQ(pacer.late_steps(), 3u);
  pacer.wait_until_due(5, [&] { ++polls; });
  EXPECT_GE(Clock::now() - s0, 400ms);
  EXPECT_GT(polls, 0);
}

TEST(RealtimePacer, PollMayAbortTheWait) {
  RealtimePacer pacer(10s);
  pacer.finished(0);
  pacer.finished(1);
  EXPECT_THROW(pacer.wait_until_due(2, [] { throw std::runtime_error("interrupted"); }), std::runtime_error);
}

}  // namespace
}  // namespace terrlab::dds

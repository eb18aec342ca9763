// BusyWatch (common/dds/busy_watch.h): a participant is busy when it used at least a tenth of a core over the
// last second or more; a blocked one, one whose CPU time is unknown, and one not yet watched long enough are not.
#include "common/dds/busy_watch.h"

#include <gtest/gtest.h>

#include <map>

namespace terrlab::dds {
namespace {

using std::chrono::milliseconds;
using Clock = BusyWatch::Clock;

struct FakeProcesses {
  std::map<std::string, milliseconds> cpu;
  BusyWatch::CpuTime hook() {
    return [this](const std::string& name) -> std::optional<std::chrono::nanoseconds> {
      const auto it = cpu.find(name);
      if (it == cpu.end()) return std::nullopt;
      return it->second;
    };
  }
};

TEST(BusyWatch, ComputingIsBusyBlockedIsNot) {
  FakeProcesses p;
  p.cpu = {{"computing", milliseconds(0)}, {"blocked", milliseconds(0)}};
  BusyWatch watch(p.hook());
  const auto t0 = Clock::now();
  const std::vector<std::string> names = {"computing", "blocked", "remote"};
  for (int i = 0; i <= 30; ++i) {  // 3 s in steps of 100 ms: 60 % of a core, and 1 % (DDS heartbeats)
    p.cpu["computing"] = milliseconds(60 * i);
    p.cpu["blocked"] = milliseconds(i);
    watch.sample(t0 + milliseconds(100 * i), names);
  }
  const auto now = t0 + milliseconds(3000);
  EXPECT_TRUE(watch.busy(now, "computing"));
  EXPECT_FALSE(watch.busy(now, "blocked"));
  EXPECT_FALSE(watch.busy(now, "remote"));  // no CPU time known (not a child of this process)
  EXPECT_FALSE(watch.busy(now, "never sampled"));
}

TEST(BusyWatch, NotBusyBeforeAWindowOfSamplesAndAfterAReset) {
  FakeProcesses p;
  p.cpu = {{"a", milliseconds(0)}};
  BusyWatch watch(p.hook());
  const auto t0 = Clock::now();
  watch.sample(t0, {"a"});
  p.cpu["a"] = milliseconds(500);
  EXPECT_FALSE(watch.busy(t0 + milliseconds(900), "a"));  // the only sample is younger than the window
  EXPECT_TRUE(watch.busy(t0 + milliseconds(1000), "a"));   // 0.5 s of CPU in 1 s
  watch.reset();
  EXPECT_FALSE(watch.busy(t0 + milliseconds(1000), "a"));
}

TEST(BusyWatch, StoppingToComputeEndsBusy) {
  FakeProcesses p;
  p.cpu = {{"a", milliseconds(0)}};
  BusyWatch watch(p.hook());
  const auto t0 = Clock::now();
  for (int i = 0; i <= 20; ++i) {  // busy for 1 s, then frozen (SIGSTOP) for 1 s
    p.cpu["a"] = milliseconds(std::min(i, 10) * 100);
    watch.sample(t0 + milliseconds(100 * i), {"a"});
    if (i == 12) {
      EXPECT_TRUE(watch.busy(t0 + milliseconds(100 * i), "a"));
    }
  }
  EXPECT_FALSE(watch.busy(t0 + milliseconds(2100), "a"));
}

TEST(BusyWatch, WithoutACpuHookNothingIsBusy) {
  BusyWatch watch(nullptr);
  const auto t0 = Clock::now();
  watch.sample(t0, {"a"});
  EXPECT_FALSE(watch.busy(t0 + std::chrono::seconds(5), "a"));
}

}  // namespace
}  // namespace terrlab::dds

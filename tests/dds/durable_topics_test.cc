/// Durable topics over real DDS in one process: a reader that joins after a writer wrote several SensorInfo
/// samples (one sensor_sim, several sensors, all at step 0) gets every one of them; and where a history did
/// drop samples, the reader counts what arrived, so has_all names the loss instead of hiding it behind a
/// later seq.
#include "common/dds/domain_lock.h"
#include "common/dds/endpoints.h"
#include "common/dds/participant.h"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <thread>

namespace terrlab::dds {
namespace {

using namespace std::chrono_literals;

int test_domain() {
  static const DomainLock lock = DomainLock::claim();
  return lock.id();
}

msg::WriterCount sensor_info_count(uint32_t n) {
  msg::WriterCount c;
  c.source("sensor_sim");
  c.topic("SensorInfo");
  c.count(n);
  return c;
}

/// Writes n SensorInfo samples (sensors s0..s{n-1}) before any reader exists, then joins a reader and
/// returns the sensors it got within 3 s, and the reader's verdict on the announced count n.
std::pair<std::set<std::string>, std::string> late_joiner(int n) {
  Participant pw({test_domain(), "sensor_sim", Transport::Shm});
  Writer<msg::SensorInfo> w(pw);
  for (int k = 0; k < n; ++k) {
    msg::SensorInfo info;
    std::string name = "s";  // not "s" + to_string: GCC 12's -Wrestrict false positive
    name += std::to_string(k);
    info.sensor(name);
    info.rate_hz(1.0);
    w.write(info);
  }
  Participant pr({test_domain(), "recorder", Transport::Shm});
  Reader<msg::SensorInfo> r(pr);
  std::set<std::string> got;
  for (int i = 0; i < 300 && static_cast<int>(got.size()) < n; ++i) {
    for (const auto& s : r.take()) got.insert(s.sensor());
    std::this_thread::sleep_for(10ms);
  }
  for (const auto& s : r.take()) got.insert(s.sensor());
  std::string missing;
  if (r.has_all({sensor_info_count(static_cast<uint32_t>(n))}, &missing)) missing = "none";
  return {got, missing};
}

TEST(DurableTopics, LateJoinerGetsEverySensorInfoOfAWriter) {
  const auto [got, missing] = late_joiner(5);
  EXPECT_EQ(got, (std::set<std::string>{"s0", "s1", "s2", "s3", "s4"}));
  EXPECT_EQ(missing, "none");
}

TEST(DurableTopics, SamplesBeyondTheHistoryAreNamedAsMissingNotHidden) {
  // 70 written, the durable history keeps the last 64: the reader has seq 6..69, so "max seq + 1" would claim
  // all 70.
  const auto [got, missing] = late_joiner(70);
  EXPECT_EQ(got.size(), 64u);
  EXPECT_EQ(got.count("s0"), 0u);
  EXPECT_EQ(got.count("s69"), 1u);
  EXPECT_EQ(missing, "64 of the 70 SensorInfo samples of 'sensor_sim' arrived");
}

}  // namespace
}  // namespace terrlab::dds

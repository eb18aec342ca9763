/// In one process over real DDS: typed endpoints, rejection counting, and the deterministic release order
/// of LockstepInput whatever the arrival order.
#include "common/dds/lockstep_participant.h"
#include "common/dds/domain_lock.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <thread>

namespace terrlab::dds {
namespace {

using namespace std::chrono_literals;

/// A domain no run or other test uses meanwhile (the same lock `terrlab run` takes).
int test_domain() {
  static const DomainLock lock = DomainLock::claim();
  return lock.id();
}

template <class W, class R>
void wait_matched(const W& w, const R& r) {
  for (int i = 0; i < 500 && (w.matched_readers() < 1 || r.matched_writers() < 1); ++i) std::this_thread::sleep_for(10ms);
  ASSERT_GE(w.matched_readers(), 1);
}

msg::WriterCount count(const std::string& source, uint32_t n) {
  msg::WriterCount c;
  c.source(source);
  c.topic("VehicleTruth");
  c.count(n);
  return c;
}

TEST(LockstepInput, ReleasesAnnouncedSamplesByStampThenSourceThenSeqWhateverTheArrivalOrder) {
  Participant pa({test_domain(), "zeta", Transport::Shm});
  Participant pb({test_domain(), "alpha", Transport::Shm});
  Participant pc({test_domain(), "reader", Transport::Shm});
  Writer<msg::VehicleTruth> wa(pa);
  Writer<msg::VehicleTruth> wb(pb);
  LockstepInput<msg::VehicleTruth> in(pc);
  wait_matched(wa, in.reader());
  wait_matched(wb, in.reader());
  auto write = [](Writer<msg::VehicleTruth>& w, int64_t stamp) {
    msg::VehicleTruth s;
    s.header().stamp_ns(stamp);
    w.write(s);
  };
  // Step 1: zeta writes first, alpha second, stamps interleaved.
  write(wa, 20);
  write(wa, 10);
  write(wb, 10);
  write(wb, 20);
  // Step 2 (written before the reader gathers step 2): a sample stamped in the past, as a fix stamped at
  // its ping. It belongs to step 2, not to step 1, though its stamp is old.
  write(wa, 5);
  in.gather(std::chrono::nanoseconds(20), {count("zeta", 2), count("alpha", 2)}, 5000ms);
  std::vector<std::pair<int64_t, std::string>> order;
  for (const auto& s : in.samples()) order.emplace_back(s.header().stamp_ns(), s.header().source());
  EXPECT_EQ(order, (std::vector<std::pair<int64_t, std::string>>{{10, "alpha"}, {10, "zeta"}, {20, "alpha"}, {20, "zeta"}}));
  in.gather(std::chrono::nanoseconds(30), {count("zeta", 3), count("alpha", 2)}, 5000ms);
  ASSERT_EQ(in.samples().size(), 1u);
  EXPECT_EQ(in.samples()[0].header().stamp_ns(), 5);
}

TEST(LockstepInput, WritersOutsideTheLockstepAreReleasedByStamp) {
  Participant pw({test_domain(), "real_dvl", Transport::Shm});
  Participant pr({test_domain(), "reader", Transport::Shm});
  Writer<msg::VehicleTruth> w(pw);
  LockstepInput<msg::VehicleTruth> in(pr);
  wait_matched(w, in.reader());
  for (int64_t stamp : {10, 40}) {
    msg::VehicleTruth s;
    s.header().stamp_ns(stamp);
    w.write(s);
  }
  for (int i = 0; i < 200 && in.reader().received("real_dvl") < 2; ++i) {
    in.gather(std::chrono::nanoseconds(20), {}, 10ms);
    if (in.reader().received("real_dvl") < 2) std::this_thread::sleep_for(5ms);
  }
  in.gather(std::chrono::nanoseconds(20), {}, 10ms);  // nothing announced: by stamp only
  in.gather(std::chrono::nanoseconds(50), {}, 10ms);
  ASSERT_EQ(in.samples().size(), 1u);
  EXPECT_EQ(in.samples()[0].header().stamp_ns(), 40);
}

TEST(LockstepInput, MissingAnnouncedSamplesTimeOutNamingTheSource) {
  Participant pw({test_domain(), "writer", Transport::Shm});
  Participant pr({test_domain(), "reader", Transport::Shm});
  Writer<msg::VehicleTruth> w(pw);
  LockstepInput<msg::VehicleTruth> in(pr);
  wait_matched(w, in.reader());
  msg::VehicleTruth s;
  w.write(s);
  try {
    in.gather(std::chrono::nanoseconds(0), {count("writer", 2)}, 200ms);
    FAIL() << "expected a timeout";
  } catch (const DdsError& e) {
    EXPECT_NE(std::string(e.what()).find("1 of the 2 VehicleTruth samples of 'writer' arrived"), std::string::npos) << e.what();
  }
}

TEST(Reader, InvalidSamplesAreCountedNotDelivered) {
  Participant pw({test_domain(), "rogue", Transport::Shm});
  Participant pr({test_domain(), "reader", Transport::Shm});
  Writer<msg::VehicleTruth> w(pw);
  Reader<msg::VehicleTruth> r(pr);
  wait_matched(w, r);
  msg::VehicleTruth good, bad;
  bad.depth_m(std::nan(""));
  w.write(good);
  w.write(bad);
  w.write(good);
  std::vector<msg::VehicleTruth> got;
  for (int i = 0; i < 200 && got.size() + r.rejected() < 3; ++i) {
    r.wait_for_data(10ms);
    for (auto& s : r.take()) got.push_back(s);
  }
  EXPECT_EQ(got.size(), 2u);
  EXPECT_EQ(r.rejected(), 1u);
  EXPECT_EQ(r.received("rogue"), 3u);  // counted as arrived, so the lockstep does not wait for it
}

}  // namespace
}  // namespace terrlab::dds

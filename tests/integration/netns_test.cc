/// The same run with participants on two "hosts": network namespaces joined by a veth pair, made and removed
/// by the test (skipped with a message where `ip netns` is not permitted). Every recorded payload must be
/// identical to the single-host run's.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>

#include "tests/integration/command.h"
#include "tests/integration/mcap_check.h"

namespace terrlab::testing {
namespace {

namespace fs = std::filesystem;

int sh(const std::string& cmd) { return std::system((cmd + " >/dev/null 2>&1").c_str()); }

/// Two namespaces a and b, veth a<->b, 10.231.<n>.1 and .2, loopback up, a multicast route for discovery.
class TwoHosts {
 public:
  TwoHosts() {
    const std::string id = std::to_string(getpid() % 100000);
    a_ = "tla" + id;
    b_ = "tlb" + id;
    if (sh("ip netns add " + a_) != 0) {
      skip_reason_ = "`ip netns add` is not permitted here";
      return;
    }
    const std::string net = "10.231." + std::to_string(getpid() % 250) + ".";
    ok_ = sh("ip netns add " + b_) == 0 &&
          sh("ip link add va" + id + " netns " + a_ + " type veth peer name vb" + id + " netns " + b_) == 0 &&
          sh("ip -n " + a_ + " addr add " + net + "1/24 dev va" + id) == 0 &&
          sh("ip -n " + b_ + " addr add " + net + "2/24 dev vb" + id) == 0 &&
          sh("ip -n " + a_ + " link set va" + id + " up") == 0 && sh("ip -n " + b_ + " link set vb" + id + " up") == 0 &&
          sh("ip -n " + a_ + " link set lo up") == 0 && sh("ip -n " + b_ + " link set lo up") == 0 &&
          sh("ip -n " + a_ + " route add 224.0.0.0/4 dev va" + id) == 0 &&
          sh("ip -n " + b_ + " route add 224.0.0.0/4 dev vb" + id) == 0;
    if (!ok_) skip_reason_ = "could not set up the veth pair between namespaces";
  }
  ~TwoHosts() {
    sh("ip netns del " + a_);
    sh("ip netns del " + b_);
  }
  bool ok() const { return ok_; }
  const std::string& skip_reason() const { return skip_reason_; }
  const std::string& a() const { return a_; }
  const std::string& b() const { return b_; }

 private:
  std::string a_, b_, skip_reason_;
  bool ok_ = false;
};

TEST(NetworkNamespaces, TwoHostsGiveTheSameRecordingAsOne) {
  TwoHosts hosts;
  if (!hosts.ok()) GTEST_SKIP() << hosts.skip_reason();
  const auto one = fresh_dir("one");
  const auto two = fresh_dir("two");
  auto r = run({bin("terrlab"), "run", scenario("four_participants.yaml"), "--out", one.string(), "--transport", "udp"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // Coordinator, p1 and p2 on host a; p3 and p4 on host b.
  const std::string prefix = "[ip, netns, exec, " + hosts.b() + "]";
  r = run({"/usr/sbin/ip", "netns", "exec", hosts.a(), bin("terrlab"), "run", scenario("four_participants.yaml"), "--out",
           two.string(), "--transport", "udp", "--set", "participants.2.launch_prefix=" + prefix, "--set",
           "participants.3.launch_prefix=" + prefix, "--set", "run.ready_timeout_s=60"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto c1 = parse_mcap(read_file(one / "record.mcap"));
  const auto c2 = parse_mcap(read_file(two / "record.mcap"));
  EXPECT_EQ(c1.count_by_topic(), c2.count_by_topic());
  // Every payload is identical; only the recorded scenario differs (it holds the launch prefixes).
  for (const char* topic : {"VehicleTruth", "NavSolution", "BathyPing", "ClockStep", "ClockAck", "ParticipantStatus"}) {
    EXPECT_EQ(c1.payloads(topic), c2.payloads(topic)) << topic;
  }
  EXPECT_NE(c2.payloads("ScenarioConfig").front().find("netns"), std::string::npos);
}

}  // namespace
}  // namespace terrlab::testing

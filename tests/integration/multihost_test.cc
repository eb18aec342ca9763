/// The default closed loop split over hosts (issue 9): network namespaces on one LAN (a bridge in a hub
/// namespace, one veth per host), made and removed by the test. The coordinator (`terrlab run`) runs on host
/// `run`; vehicle_sim and sensor_sim on host `sim` (a netns host: the runner starts them with `ip netns exec`);
/// ins_bridge on host `ins` and the three terrain_nav estimators on host `nav`, started by the test with
/// `terrlab node` as a user would on other machines. Every CSV file and record.mcap must be byte-identical to
/// the single-host run's, with multicast discovery, with multicast blocked (initial peers, Discovery Server
/// in-process and as `fastdds discovery`), and with packet loss on every link (netem).
/// Skipped with a message where the machine forbids network namespaces (or netem, for that test).
#include <gtest/gtest.h>

#include <sys/file.h>
#include <sys/stat.h>
#include <fcntl.h>
#include <unistd.h>

#include <cstdlib>
#include <iostream>
#include <fstream>
#include <memory>

#include "common/dds/domain_lock.h"
#include "tests/integration/command.h"
#include "tests/integration/mcap_check.h"

namespace terrlab::testing {
namespace {

namespace fs = std::filesystem;
using std::chrono::seconds;

int sh(const std::string& cmd) { return std::system((cmd + " >/dev/null 2>&1").c_str()); }

const char* kIp = "/usr/sbin/ip";
const std::vector<std::string> kFiles = {"truth.csv", "nav.csv", "fix_pmf.csv", "fix_pf.csv", "fix_tercom.csv", "record.mcap"};

std::string closed_loop() { return std::string(TERRLAB_SOURCE_DIR) + "/scenarios/default.yaml"; }

/// Hub namespace with bridge br0 (a switch, no address); hosts run, sim, ins, nav at 10.233.<n>.1 .. .4, each
/// joined to the bridge by a veth pair. With multicast, every host has a multicast route; blocked, the switch
/// floods no multicast to any port (`bridge link set ... mcast_flood off`, snooping off) and no host has a
/// multicast route, so no multicast crosses from one host to another (the negative test below shows it).
class Lan {
 public:
  enum class Multicast { On, Blocked };

  explicit Lan(Multicast multicast) {
    id_ = std::to_string(getpid() % 100000);
    net_ = "10.233." + std::to_string(getpid() % 250) + ".";
    hub_ = "tmh" + id_;
    if (sh(std::string(kIp) + " netns add " + hub_) != 0) {
      skip_reason_ = "`ip netns add` is not permitted on this machine (needs root or CAP_SYS_ADMIN): no namespace hosts";
      return;
    }
    made_.push_back(hub_);
    const bool on = multicast == Multicast::On;
    bool ok = ip(hub_, "link set lo up") && ip(hub_, "link add br0 type bridge mcast_snooping 0") &&
              ip(hub_, "link set br0 up");
    for (std::size_t i = 0; i < kHosts.size() && ok; ++i) {
      const std::string ns = host(kHosts[i]);
      const std::string inner = "v" + std::to_string(i) + id_, outer = "b" + std::to_string(i) + id_;
      ok = sh(std::string(kIp) + " netns add " + ns) == 0;
      if (!ok) break;
      made_.push_back(ns);
      ok = sh(std::string(kIp) + " link add " + inner + " netns " + ns + " type veth peer name " + outer + " netns " + hub_) == 0 &&
           ip(hub_, "link set " + outer + " master br0") && ip(hub_, "link set " + outer + " up") &&
           ip(ns, "link set lo up") && ip(ns, "addr add " + address(kHosts[i]) + "/24 dev " + inner) &&
           ip(ns, "link set " + inner + " up") &&
           (on ? ip(ns, "route add 224.0.0.0/4 dev " + inner)
               : sh(std::string(kIp) + " netns exec " + hub_ + " bridge link set dev " + outer + " mcast_flood off") == 0);
      links_.push_back({ns, inner});
      links_.push_back({hub_, outer});
    }
    if (!ok) skip_reason_ = "could not build the namespace LAN (bridge + veth pairs)";
    ok_ = ok;
  }
  ~Lan() {
    for (const auto& ns : made_) sh(std::string(kIp) + " netns del " + ns);
  }

  bool ok() const { return ok_; }
  const std::string& skip_reason() const { return skip_reason_; }
  const std::string& hub() const { return hub_; }
  std::string host(const std::string& name) const { return "tm" + name + id_; }
  std::string address(const std::string& name) const {
    for (std::size_t i = 0; i < kHosts.size(); ++i) {
      if (kHosts[i] == name) return net_ + std::to_string(1 + i);
    }
    return "";
  }
  std::string all_addresses() const {
    std::string out;
    for (const auto& h : kHosts) out += (out.empty() ? "" : ", ") + address(h);
    return out;
  }
  /// Packet loss on every link in both directions (each veth end's egress). False where netem is unavailable.
  bool add_loss(const std::string& percent) {
    for (const auto& [ns, dev] : links_) {
      if (sh(std::string(kIp) + " netns exec " + ns + " tc qdisc add dev " + dev + " root netem loss " + percent) != 0) return false;
    }
    return true;
  }
  /// A token bucket on every link (each veth end's egress) whose queue overflows on bursts: packets beyond
  /// `limit` bytes waiting are dropped. False where tbf is unavailable.
  bool add_overflowing_queue(const std::string& rate, const std::string& burst, const std::string& limit) {
    for (const auto& [ns, dev] : links_) {
      if (sh(std::string(kIp) + " netns exec " + ns + " tc qdisc add dev " + dev + " root tbf rate " + rate + " burst " + burst +
             " limit " + limit) != 0) {
        return false;
      }
    }
    return true;
  }
  /// Packets the links' qdiscs dropped so far (`tc -s qdisc`).
  long dropped() const {
    long total = 0;
    for (const auto& [ns, dev] : links_) {
      const auto r = run({kIp, "netns", "exec", ns, "/usr/sbin/tc", "-s", "qdisc", "show", "dev", dev}, seconds(10));
      const auto at = r.output.find("dropped ");
      if (at != std::string::npos) total += std::stol(r.output.substr(at + 8));
    }
    return total;
  }
  /// Runs argv inside namespace ns.
  std::vector<std::string> in(const std::string& ns, std::vector<std::string> argv) const {
    argv.insert(argv.begin(), {kIp, "netns", "exec", ns});
    return argv;
  }

  static inline const std::vector<std::string> kHosts = {"run", "sim", "ins", "nav"};

 private:
  static bool ip(const std::string& ns, const std::string& args) {
    return sh(std::string(kIp) + " -n " + ns + " " + args) == 0;
  }
  std::string id_, net_, hub_, skip_reason_;
  std::vector<std::string> made_;
  std::vector<std::pair<std::string, std::string>> links_;
  bool ok_ = false;
};

std::vector<std::string> short_run_args() {
  // The ready timeout leaves time for nodes started by hand on a loaded machine (it is recorded: the same for all).
  // TERCOM's 90 m batches would give no fix in 60 s of track: 30 m batches, so its fixes are compared too.
  return {"--set", "duration_s=60", "--set", "output.report=false", "--set", "run.ready_timeout_s=120",
          "--set", "navigation.2.batch_distance_m=30"};
}

/// The single-host run all variants compare with, made once per build (shared by the test processes of this
/// binary through a lock; remade when terrlab, a component, the scenario or this test is newer than it).
fs::path reference_run() {
  const fs::path dir = fs::path(TERRLAB_BINARY_DIR) / "test_out" / "multihost_reference";
  fs::create_directories(dir.parent_path());
  const int fd = ::open((dir.string() + ".lock").c_str(), O_RDWR | O_CREAT, 0666);
  if (fd >= 0) ::flock(fd, LOCK_EX);
  const fs::path stamp = dir / "done";
  bool fresh = fs::exists(stamp);
  for (const auto& input : {fs::path(bin("terrlab")), fs::path(bin("vehicle_sim")), fs::path(bin("sensor_sim")),
                            fs::path(bin("ins_bridge")), fs::path(bin("terrain_nav")), fs::path(closed_loop()), fs::read_symlink("/proc/self/exe")}) {
    fresh = fresh && fs::last_write_time(input) < fs::last_write_time(stamp);
  }
  if (!fresh) {
    fs::remove_all(dir);
    std::vector<std::string> argv = {bin("terrlab"), "run", closed_loop(), "--out", dir.string()};
    for (const auto& a : short_run_args()) argv.push_back(a);
    const auto r = run(argv, seconds(300));
    EXPECT_EQ(r.exit_code, 0) << "single-host reference run:\n" << r.output;
    if (r.exit_code == 0) std::ofstream(stamp) << "ok\n";
  }
  if (fd >= 0) ::close(fd);
  return dir;
}

/// The hosts: section of the split (ins and nav are "other machines": started by hand with terrlab node).
std::string hosts_yaml(const Lan& lan) {
  return "hosts=[{name: sim, netns: " + lan.host("sim") +
         ", participants: [vehicle_sim, sensor_sim]}, {name: ins, participants: [ins_bridge]}, "
         "{name: nav, participants: [nav_pmf, nav_pf, nav_tercom]}]";
}

struct SplitResult {
  CommandResult run;
  std::vector<CommandResult> nodes;
};

/// The split run: terrlab run on host run, terrlab node for the by-hand participants in their namespaces.
SplitResult split_run(const Lan& lan, const fs::path& out, const std::string& network, const std::vector<std::string>& node_discovery,
                      std::vector<std::string> extra = {}) {
  static const dds::DomainLock domain = dds::DomainLock::claim();
  const std::string d = std::to_string(domain.id());
  std::vector<std::string> argv = {bin("terrlab"), "run", closed_loop(), "--out", out.string(), "--domain", d,
                                   "--transport", "udp", "--set", hosts_yaml(lan)};
  if (!network.empty()) {
    argv.push_back("--set");
    argv.push_back("network=" + network);
  }
  for (const auto& a : short_run_args()) argv.push_back(a);
  for (const auto& a : extra) argv.push_back(a);
  std::vector<std::unique_ptr<Command>> nodes;
  auto node = [&](const std::string& host, const std::string& role, const std::string& name) {
    std::vector<std::string> n = {bin("terrlab"), "node", role, "--name", name, "--domain", d, "--transport", "udp", "--wait-s", "150",
                                  "--dir", (out / "by_hand").string()};
    n.insert(n.end(), node_discovery.begin(), node_discovery.end());
    nodes.push_back(std::make_unique<Command>(lan.in(lan.host(host), n)));
  };
  // Started before the run, as a user would: they wait for its ScenarioConfig.
  node("ins", "ins_bridge", "ins_bridge");
  for (const char* e : {"pmf", "pf", "tercom"}) node("nav", "terrain_nav", std::string("nav_") + e);
  SplitResult r;
  Command coordinator(lan.in(lan.host("run"), argv));
  r.run = coordinator.wait(seconds(300));
  for (auto& n : nodes) r.nodes.push_back(n->wait(seconds(60)));
  return r;
}

void expect_same_as_single_host(const SplitResult& r, const fs::path& out) {
  ASSERT_EQ(r.run.exit_code, 0) << r.run.output;
  for (const auto& n : r.nodes) EXPECT_EQ(n.exit_code, 0) << n.output;
  const auto ref = reference_run();
  for (const auto& f : kFiles) {
    ASSERT_TRUE(fs::exists(out / f)) << f;
    EXPECT_TRUE(read_file(ref / f) == read_file(out / f)) << f << " differs from the single-host run's";
  }
  // Where record.mcap differs, say which topics do.
  const auto a = parse_mcap(read_file(ref / "record.mcap"));
  const auto b = parse_mcap(read_file(out / "record.mcap"));
  EXPECT_EQ(a.count_by_topic(), b.count_by_topic());
  for (const auto& [topic, n] : a.count_by_topic()) {
    const auto pa = a.payloads(topic), pb = b.payloads(topic);
    for (std::size_t i = 0; i < std::min(pa.size(), pb.size()); ++i) {
      if (pa[i] != pb[i]) {
        ADD_FAILURE() << topic << " message " << i << " of " << n << " differs:\n" << pa[i] << "\n---\n" << pb[i];
        break;
      }
    }
  }
  // The by-hand participants really ran on their hosts: logs of the nodes, no log in the run folder.
  EXPECT_FALSE(fs::exists(out / "logs" / "ins_bridge.log"));
  EXPECT_TRUE(fs::exists(out / "logs" / "vehicle_sim.log"));
  EXPECT_TRUE(fs::exists(out / "by_hand" / "nav_pmf.yaml"));
}

TEST(MultiHost, ThreeHostsWithMulticastGiveTheSingleHostFiles) {
  Lan lan(Lan::Multicast::On);
  if (!lan.ok()) GTEST_SKIP() << lan.skip_reason();
  const auto out = fresh_dir();
  const auto r = split_run(lan, out, "", {});
  expect_same_as_single_host(r, out);
}

TEST(MultiHost, InitialPeersWorkWithMulticastBlocked) {
  Lan lan(Lan::Multicast::Blocked);
  if (!lan.ok()) GTEST_SKIP() << lan.skip_reason();
  const auto out = fresh_dir();
  std::string peers;  // comma-separated: the option also takes a list
  for (const auto& h : Lan::kHosts) peers += (peers.empty() ? "" : ",") + lan.address(h);
  const std::vector<std::string> node_args = {"--discovery", "initial_peers", "--peer", peers};
  const auto r = split_run(lan, out, "{discovery: initial_peers, peers: [" + lan.all_addresses() + "]}", node_args);
  expect_same_as_single_host(r, out);
}

TEST(MultiHost, DiscoveryServerInTheRunnerWorksWithMulticastBlocked) {
  Lan lan(Lan::Multicast::Blocked);
  if (!lan.ok()) GTEST_SKIP() << lan.skip_reason();
  const auto out = fresh_dir();
  const std::string server = lan.address("run") + ":11811";
  const auto r = split_run(lan, out, "{discovery: server, server: {address: " + lan.address("run") + ", port: 11811}}",
                           {"--discovery", "server", "--discovery-server", server});
  expect_same_as_single_host(r, out);
}

TEST(MultiHost, FastddsDiscoveryServerWorksWithMulticastBlocked) {
  Lan lan(Lan::Multicast::Blocked);
  if (!lan.ok()) GTEST_SKIP() << lan.skip_reason();
  if (!fs::exists("/usr/bin/fastdds")) GTEST_SKIP() << "fastdds (Debian package fastdds-tools) is not installed";
  Command server(lan.in(lan.host("run"), {"/usr/bin/fastdds", "discovery", "-i", "0", "-l", lan.address("run"), "-p", "11812"}));
  const auto out = fresh_dir();
  const auto r = split_run(lan, out,
                           "{discovery: server, server: {address: " + lan.address("run") + ", port: 11812, start: false}}",
                           {"--discovery", "server", "--discovery-server", lan.address("run") + ":11812"});
  expect_same_as_single_host(r, out);
}

TEST(MultiHost, FivePercentPacketLossOnEveryLinkChangesNothing) {
  Lan lan(Lan::Multicast::On);
  if (!lan.ok()) GTEST_SKIP() << lan.skip_reason();
  if (!lan.add_loss("5%")) GTEST_SKIP() << "netem is not available here (kernel module sch_netem or tc missing)";
  const auto out = fresh_dir();
  const auto r = split_run(lan, out, "", {});
  expect_same_as_single_host(r, out);
}

TEST(MultiHost, PacketsDroppedByOverflowingLinksChangeNothing) {
  // Where netem is missing (as on this project's machine), loss comes from queues that overflow: a token bucket
  // of 50 Mbit/s, 64 kB bursts and an 80 kB queue on every link drops what a burst puts beyond it (a few packets
  // a run here); reliable QoS resends them. (With a 48 kB queue the ScenarioConfig, one UDP datagram of ~25 kB
  // sent as IP fragments, never got through whole, and the nodes started by hand never started.)
  Lan lan(Lan::Multicast::On);
  if (!lan.ok()) GTEST_SKIP() << lan.skip_reason();
  if (!lan.add_overflowing_queue("50mbit", "64kb", "80kb")) GTEST_SKIP() << "tc tbf is not available here";
  const auto out = fresh_dir();
  const auto r = split_run(lan, out, "", {});
  const long dropped = lan.dropped();
  std::cout << "packets dropped on the links: " << dropped << "\n";
  ::testing::Test::RecordProperty("packets_dropped", static_cast<int>(dropped));
  expect_same_as_single_host(r, out);
}

TEST(MultiHost, BlockedMulticastNamesEveryMissingParticipantAndHowToStartIt) {
  Lan lan(Lan::Multicast::Blocked);
  if (!lan.ok()) GTEST_SKIP() << lan.skip_reason();
  const auto out = fresh_dir();
  static const dds::DomainLock domain = dds::DomainLock::claim();
  const std::string d = std::to_string(domain.id());
  // Multicast discovery where multicast cannot pass: nobody is ever discovered, and nobody started by hand.
  const auto r = run(lan.in(lan.host("run"), {bin("terrlab"), "run", closed_loop(), "--out", out.string(), "--domain", d,
                                        "--transport", "udp", "--set", hosts_yaml(lan), "--set", "run.ready_timeout_s=6",
                                        "--set", "duration_s=10", "--set", "output.report=false"}),
                     seconds(120));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("participants not ready after 6"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("6 of 6 participants have not announced themselves"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("'nav_pf' (host nav: start it there with `terrlab node terrain_nav --name nav_pf --domain " + d + "`)"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("'vehicle_sim'"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace terrlab::testing

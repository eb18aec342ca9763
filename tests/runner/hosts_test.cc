/// The `network:` and `hosts:` sections: what they place and start, and the errors that name key and line.
#include "scenarios/runner/hosts.h"

#include <gtest/gtest.h>

#include <fstream>

#include "common/config/config.h"
#include "scenarios/runner/commands/node_command.h"
#include "scenarios/runner/scenario.h"
#include "terrlab_msgs/scenario_config.h"

namespace terrlab::runner {
namespace {

namespace fs = std::filesystem;

fs::path write_scenario(const std::string& body) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::path(TERRLAB_BINARY_DIR) / "test_out" / "hosts_test" / info->name();
  fs::create_directories(dir);
  const fs::path file = dir / "s.yaml";
  std::ofstream(file) << "name: hosts\nduration_s: 1\nparticipants:\n"
                         "  - {name: p1, executable: test_participant, role: test}\n"
                         "  - {name: p2, executable: test_participant, role: test}\n"
                         "  - {name: p3, executable: test_participant, role: other}\n"
                      << body;
  return file;
}

std::string load_error(const std::string& body) {
  try {
    load_scenario(write_scenario(body), {});
  } catch (const config::Error& e) {
    return e.what();
  }
  return "(no error)";
}

const ParticipantSpec& find(const Scenario& sc, const std::string& name) {
  for (const auto& p : sc.participants) {
    if (p.name == name) return p;
  }
  throw std::runtime_error("no " + name);
}

TEST(Network, MulticastByDefaultAndLeftOutOfThePublishedScenario) {
  const auto sc = load_scenario(write_scenario(""), {});
  EXPECT_EQ(sc.network.discovery.mode, dds::DiscoveryMode::Multicast);
  EXPECT_TRUE(sc.network.discovery.args().empty());
  EXPECT_EQ(config_text(sc).find("network:"), std::string::npos);
  EXPECT_EQ(config_text(sc).find("hosts:"), std::string::npos);
}

TEST(Network, InitialPeersAndServerBecomeNodeOptions) {
  auto sc = load_scenario(write_scenario("network: {discovery: initial_peers, peers: [10.0.0.1, 10.0.0.2]}\n"), {});
  EXPECT_EQ(sc.network.discovery.args(),
            (std::vector<std::string>{"--discovery", "initial_peers", "--peer", "10.0.0.1", "--peer", "10.0.0.2"}));
  sc = load_scenario(write_scenario("network: {discovery: server, server: {address: 10.0.0.9, port: 12000, start: false}}\n"), {});
  EXPECT_EQ(sc.network.discovery.args(),
            (std::vector<std::string>{"--discovery", "server", "--discovery-server", "10.0.0.9:12000"}));
  EXPECT_FALSE(sc.network.start_server);
}

TEST(Network, BadValuesNameKeyAndLine) {
  EXPECT_NE(load_error("network: {discovery: broadcast}\n").find("s.yaml:7: key 'network.discovery'"), std::string::npos)
      << load_error("network: {discovery: broadcast}\n");
  EXPECT_NE(load_error("network: {discovery: initial_peers}\n").find("key 'network.peers': discovery initial_peers needs"),
            std::string::npos)
      << load_error("network: {discovery: initial_peers}\n");
  const auto bad_peer = load_error("network:\n  discovery: initial_peers\n  peers: [10.0.0.1, hostb]\n");
  EXPECT_NE(bad_peer.find("s.yaml:9: key 'network.peers': 'hostb' is not an IPv4 address"), std::string::npos) << bad_peer;
  const auto no_server = load_error("network: {discovery: server}\n");
  EXPECT_NE(no_server.find("key 'network.server.address'"), std::string::npos) << no_server;
  const auto port = load_error("network: {discovery: server, server: {address: 10.0.0.1, port: 70000}}\n");
  EXPECT_NE(port.find("key 'network.server.port'"), std::string::npos) << port;
  const auto unused = load_error("network: {peers: [10.0.0.1]}\n");
  EXPECT_NE(unused.find("key 'network.peers': is for discovery initial_peers (discovery is multicast)"), std::string::npos)
      << unused;
  const auto typo = load_error("network: {discovery: multicast, peer: [10.0.0.1]}\n");
  EXPECT_NE(typo.find("key 'network.peer'"), std::string::npos) << typo;
}

TEST(Hosts, NetnsHostsAreSpawnedInTheirNamespaceOtherHostsAreExpected) {
  const auto sc = load_scenario(write_scenario("hosts:\n"
                                               "  - {name: a, netns: tl_a, participants: [p1]}\n"
                                               "  - {name: b, participants: [p2]}\n"),
                                {});
  const auto& p1 = find(sc, "p1");
  EXPECT_EQ(p1.host, "a");
  EXPECT_FALSE(p1.by_hand);
  EXPECT_EQ(p1.launch_prefix, (std::vector<std::string>{"ip", "netns", "exec", "tl_a"}));
  const auto& p2 = find(sc, "p2");
  EXPECT_EQ(p2.host, "b");
  EXPECT_TRUE(p2.by_hand);
  EXPECT_TRUE(p2.launch_prefix.empty());
  const auto& p3 = find(sc, "p3");
  EXPECT_TRUE(p3.host.empty());
  EXPECT_FALSE(p3.by_hand);
  EXPECT_EQ(node_command_line(p2, 17, sc.network.discovery), "terrlab node test --name p2 --domain 17");
  // The recording does not depend on where the participants run.
  const auto single = load_scenario(write_scenario(""), {});
  EXPECT_EQ(config_text(sc), config_text(single));
}

TEST(Hosts, NetnsPrefixGoesBeforeTheParticipantsOwnPrefix) {
  const auto sc = load_scenario(write_scenario("hosts: [{name: a, netns: tl_a, participants: [p1]}]\n"),
                                {"participants.0.launch_prefix=[taskset, -c, '1']"});
  EXPECT_EQ(find(sc, "p1").launch_prefix, (std::vector<std::string>{"ip", "netns", "exec", "tl_a", "taskset", "-c", "1"}));
}

TEST(Hosts, PlacementErrorsNameKeyAndLine) {
  auto e = load_error("hosts:\n  - {name: a, participants: [p1, p9]}\n");
  EXPECT_NE(e.find("s.yaml:8: key 'hosts.0.participants': no participant 'p9' in this scenario (it has p1, p2, p3)"),
            std::string::npos)
      << e;
  e = load_error("hosts:\n  - {name: a, participants: [p1]}\n  - {name: b, participants: [p2, p1]}\n");
  EXPECT_NE(e.find("s.yaml:9: key 'hosts.1.participants': participant 'p1' is already placed on host 'a'"), std::string::npos)
      << e;
  e = load_error("hosts:\n  - {name: a, participants: [p1]}\n  - {name: a, participants: [p2]}\n");
  EXPECT_NE(e.find("key 'hosts.1.name': host 'a' is defined twice"), std::string::npos) << e;
  e = load_error("hosts:\n  - {name: a, netns: tl_a, local: false, participants: [p1]}\n");
  EXPECT_NE(e.find("key 'hosts.0.local'"), std::string::npos) << e;
  e = load_error("hosts:\n  - {name: a}\n");
  EXPECT_NE(e.find("key 'hosts.0.participants': missing required key"), std::string::npos) << e;
  e = load_error("hosts:\n  - {name: a, netns: 'a b', participants: [p1]}\n");
  EXPECT_NE(e.find("key 'hosts.0.netns'"), std::string::npos) << e;
}

msg::ScenarioConfig published(std::vector<std::pair<std::string, std::string>> participants) {
  msg::ScenarioConfig c;
  c.name("loop");
  for (const auto& [name, role] : participants) {
    msg::ParticipantConfig p;
    p.name(name);
    p.role(role);
    c.participants().push_back(p);
  }
  return c;
}

TEST(NodeCommand, PicksTheParticipantByNameOrByItsOnlyRole) {
  const auto c = published({{"vehicle_sim", "vehicle_sim"}, {"nav_pmf", "terrain_nav"}, {"nav_pf", "terrain_nav"}});
  auto choice = choose_participant(c, "vehicle_sim", "");
  ASSERT_NE(choice.participant, nullptr) << choice.error;
  EXPECT_EQ(choice.participant->name(), "vehicle_sim");
  choice = choose_participant(c, "terrain_nav", "nav_pf");
  ASSERT_NE(choice.participant, nullptr) << choice.error;
  EXPECT_EQ(choice.participant->name(), "nav_pf");
  EXPECT_EQ(choose_participant(c, "terrain_nav", "").error,
            "run 'loop' has 2 participants of role terrain_nav (nav_pmf, nav_pf): pick one with --name");
  EXPECT_EQ(choose_participant(c, "ins_bridge", "").error,
            "run 'loop' has no participant of role ins_bridge; it has vehicle_sim (vehicle_sim), nav_pmf (terrain_nav), "
            "nav_pf (terrain_nav)");
  EXPECT_EQ(choose_participant(c, "vehicle_sim", "nav_pmf").error,
            "run 'loop': participant 'nav_pmf' has role terrain_nav, not vehicle_sim");
  EXPECT_NE(choose_participant(c, "terrain_nav", "nav_x").error.find("has no participant 'nav_x'"), std::string::npos);
}

}  // namespace
}  // namespace terrlab::runner

/// Discovery modes: the QoS they make, the node options that carry them, their errors, and an in-process
/// Discovery Server whose clients (which never use multicast) find each other through it.
#include "common/dds/discovery.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <thread>

#include <CLI/CLI.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include "common/dds/domain_lock.h"
#include "common/dds/endpoints.h"
#include "terrlab_msgs/vehicle_truth.h"

namespace terrlab::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;
using namespace std::chrono_literals;

int test_domain() {
  static const DomainLock lock = DomainLock::claim();
  return lock.id();
}

DiscoveryOptions parse(std::vector<std::string> args) {
  CLI::App app;
  DiscoveryOptions options;
  std::string mode;
  add_discovery_options(app, options, mode);
  std::reverse(args.begin(), args.end());
  app.parse(args);
  finish_discovery_options(options, mode);
  return options;
}

TEST(Discovery, NodeOptionsRoundTrip) {
  DiscoveryOptions peers;
  peers.mode = DiscoveryMode::InitialPeers;
  peers.peers = {"10.0.0.1", "10.0.0.2"};
  EXPECT_EQ(parse(peers.args()).peers, peers.peers);
  EXPECT_EQ(parse({"--discovery", "initial_peers", "--peer", "10.0.0.1,10.0.0.2"}).peers, peers.peers);
  const auto server = parse({"--discovery", "server", "--discovery-server", "10.1.2.3:12000"});
  EXPECT_EQ(server.mode, DiscoveryMode::Server);
  EXPECT_EQ(server.server_address, "10.1.2.3");
  EXPECT_EQ(server.server_port, 12000);
  EXPECT_EQ(parse({"--discovery", "server", "--discovery-server", "10.1.2.3"}).server_port, 11811);
  EXPECT_EQ(parse({}).mode, DiscoveryMode::Multicast);
  EXPECT_TRUE(parse({}).args().empty());
}

TEST(Discovery, BadOptionsSayWhat) {
  EXPECT_THROW(parse({"--discovery", "broadcast"}), CLI::ValidationError);
  EXPECT_THROW(parse({"--peer", "hostb"}), CLI::ValidationError);
  EXPECT_THROW(parse({"--discovery-server", "10.0.0.1:99999"}), CLI::ValidationError);
  try {
    parse({"--discovery", "initial_peers"});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "discovery initial_peers needs at least one peer address");
  }
  try {
    parse({"--discovery", "server"});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "discovery server needs its address (--discovery-server IP[:PORT])");
  }
}

TEST(Discovery, InitialPeersListEveryPeerWithTheirDiscoveryPortsAndWidenTheRange) {
  DiscoveryOptions options;
  options.mode = DiscoveryMode::InitialPeers;
  options.peers = {"10.0.0.1", "10.0.0.2"};
  fdds::DomainParticipantQos qos;
  apply_discovery(options, qos);
  const auto& peers = qos.wire_protocol().builtin.initialPeersList;
  ASSERT_EQ(peers.size(), 2u);
  EXPECT_EQ(rtps::IPLocator::ip_to_string(*peers.begin()), "10.0.0.1");
  EXPECT_EQ(peers.begin()->port, 0u);  // Fast DDS fills in each participant id's discovery port
  EXPECT_FALSE(qos.transport().use_builtin_transports);
  int udp = 0;
  for (const auto& t : qos.transport().user_transports) {
    if (auto d = std::dynamic_pointer_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(t)) {
      ++udp;
      EXPECT_EQ(d->maxInitialPeersRange, 16u);
    }
  }
  EXPECT_EQ(udp, 1);
}

TEST(Discovery, ServerModeMakesClientsOfTheFastddsCliServer) {
  DiscoveryOptions options;
  options.mode = DiscoveryMode::Server;
  options.server_address = "10.0.0.9";
  fdds::DomainParticipantQos qos;
  apply_discovery(options, qos);
  const auto& config = qos.wire_protocol().builtin.discovery_config;
  EXPECT_EQ(config.discoveryProtocol, rtps::DiscoveryProtocol_t::CLIENT);
  ASSERT_EQ(config.m_DiscoveryServers.size(), 1u);
  rtps::GuidPrefix_t cli_server;
  ASSERT_TRUE(rtps::get_server_client_default_guidPrefix(0, cli_server));
  EXPECT_EQ(config.m_DiscoveryServers.front().guidPrefix, cli_server);
  EXPECT_EQ(config.m_DiscoveryServers.front().metatrafficUnicastLocatorList.begin()->port, 11811u);
}

TEST(Discovery, ClientsOfAnInProcessServerFindEachOther) {
  const int domain = test_domain();
  const uint16_t port = static_cast<uint16_t>(31000 + domain);
  DiscoveryServer server(domain, "127.0.0.1", port);
  ParticipantOptions a;
  a.domain_id = domain;
  a.name = "client_a";
  a.transport = Transport::Udp;
  a.discovery.mode = DiscoveryMode::Server;
  a.discovery.server_address = "127.0.0.1";
  a.discovery.server_port = port;
  ParticipantOptions b = a;
  b.name = "client_b";
  Participant pa(a), pb(b);
  Writer<msg::VehicleTruth> writer(pa);
  Reader<msg::VehicleTruth> reader(pb);
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  while ((writer.matched_readers() < 1 || reader.matched_writers() < 1) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(20ms);
  }
  EXPECT_EQ(writer.matched_readers(), 1);
  EXPECT_EQ(reader.matched_writers(), 1);
}

TEST(Discovery, ServerOnAnAddressNotOfThisHostIsRefused) {
  try {
    DiscoveryServer server(test_domain(), "192.0.2.1", 11811);  // TEST-NET-1: never local
    FAIL() << "server started";
  } catch (const DdsError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot start the Discovery Server on 192.0.2.1:11811: 192.0.2.1 is not an address "
                                         "of this host (it has 127.0.0.1"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace terrlab::dds

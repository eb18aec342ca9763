#include "common/dds/discovery.h"

#include <arpa/inet.h>
#include <ifaddrs.h>
#include <netinet/in.h>

#include <algorithm>

#include <CLI/CLI.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include "common/dds/participant.h"

namespace terrlab::dds {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

DiscoveryMode parse_discovery_mode(const std::string& name) {
  if (name == "multicast") return DiscoveryMode::Multicast;
  if (name == "initial_peers") return DiscoveryMode::InitialPeers;
  if (name == "server") return DiscoveryMode::Server;
  throw std::invalid_argument("unknown discovery '" + name + "' (expected multicast, initial_peers or server)");
}

std::string to_string(DiscoveryMode mode) {
  switch (mode) {
    case DiscoveryMode::Multicast: return "multicast";
    case DiscoveryMode::InitialPeers: return "initial_peers";
    case DiscoveryMode::Server: return "server";
  }
  return "?";
}

namespace {

bool is_ipv4(const std::string& text) {
  in_addr addr{};
  return inet_pton(AF_INET, text.c_str(), &addr) == 1;
}

rtps::Locator_t udp_locator(const std::string& address, uint16_t port) {
  rtps::Locator_t locator;
  locator.kind = LOCATOR_KIND_UDPv4;
  rtps::IPLocator::setIPv4(locator, address);
  locator.port = port;
  return locator;
}

/// "10.0.0.1:11811" -> address and port; throws std::invalid_argument.
void parse_server(const std::string& text, DiscoveryOptions& options) {
  const auto colon = text.rfind(':');
  options.server_address = text.substr(0, colon);
  if (colon != std::string::npos) {
    const std::string port = text.substr(colon + 1);
    char* end = nullptr;
    const long value = std::strtol(port.c_str(), &end, 10);
    if (port.empty() || *end != '\0' || value < 1 || value > 65535) {
      throw std::invalid_argument("--discovery-server " + text + ": port must be 1..65535");
    }
    options.server_port = static_cast<uint16_t>(value);
  }
}

/// Fast DDS tries maxInitialPeersRange participant ids on each initial peer: raise it on every UDPv4 transport.
/// The builtin transports (shared memory + UDPv4) are spelled out so their UDPv4 descriptor can carry it.
void widen_initial_peers(fdds::DomainParticipantQos& qos, uint32_t participants) {
  auto& transport = qos.transport();
  if (transport.use_builtin_transports) {
    transport.use_builtin_transports = false;
    transport.user_transports.push_back(std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>());
    transport.user_transports.push_back(std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>());
  }
  for (auto& descriptor : transport.user_transports) {
    // A copy: the descriptors of an XML profile are shared by every participant made from it.
    if (auto udp = std::dynamic_pointer_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(descriptor)) {
      auto widened = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(*udp);
      widened->maxInitialPeersRange = participants;
      descriptor = widened;
    }
  }
}

/// The IPv4 addresses of this host's (this network namespace's) interfaces.
std::vector<std::string> local_ipv4_addresses() {
  std::vector<std::string> out;
  ifaddrs* list = nullptr;
  if (getifaddrs(&list) != 0) return out;
  for (const ifaddrs* a = list; a; a = a->ifa_next) {
    if (!a->ifa_addr || a->ifa_addr->sa_family != AF_INET) continue;
    char text[INET_ADDRSTRLEN] = {};
    const auto* in = reinterpret_cast<const sockaddr_in*>(a->ifa_addr);
    if (inet_ntop(AF_INET, &in->sin_addr, text, sizeof text)) out.push_back(text);
  }
  freeifaddrs(list);
  return out;
}

}  // namespace

void DiscoveryOptions::check() const {
  switch (mode) {
    case DiscoveryMode::Multicast:
      break;
    case DiscoveryMode::InitialPeers:
      if (peers.empty()) throw std::invalid_argument("discovery initial_peers needs at least one peer address");
      for (const auto& p : peers) {
        if (!is_ipv4(p)) throw std::invalid_argument("peer '" + p + "' is not an IPv4 address");
      }
      if (peer_participants < 1 || peer_participants > 120) {
        throw std::invalid_argument("peer participants must be 1..120");
      }
      break;
    case DiscoveryMode::Server:
      if (server_address.empty()) throw std::invalid_argument("discovery server needs its address (--discovery-server IP[:PORT])");
      if (!is_ipv4(server_address)) {
        throw std::invalid_argument("discovery server address '" + server_address + "' is not an IPv4 address");
      }
      if (server_port == 0) throw std::invalid_argument("discovery server port must be 1..65535");
      break;
  }
}

std::vector<std::string> DiscoveryOptions::args() const {
  if (mode == DiscoveryMode::Multicast) return {};  // the default
  std::vector<std::string> out = {"--discovery", to_string(mode)};
  if (mode == DiscoveryMode::InitialPeers) {
    for (const auto& p : peers) {
      out.push_back("--peer");
      out.push_back(p);
    }
  }
  if (mode == DiscoveryMode::Server) {
    out.push_back("--discovery-server");
    out.push_back(server_address + ":" + std::to_string(server_port));
  }
  return out;
}

void add_discovery_options(CLI::App& app, DiscoveryOptions& options, std::string& mode_text) {
  mode_text = to_string(options.mode);
  app.add_option("--discovery", mode_text, "how participants find each other: multicast, initial_peers, server")
      ->check(CLI::IsMember({"multicast", "initial_peers", "server"}));
  app.add_option("--peer", options.peers, "initial_peers: IPv4 address of a host of the run (repeat, or a,b,c)")
      ->delimiter(',')
      ->check(CLI::ValidIPV4);
  app.add_option_function<std::string>(
      "--discovery-server",
      [&options](const std::string& text) {
        try {
          parse_server(text, options);
        } catch (const std::invalid_argument& e) {
          throw CLI::ValidationError("--discovery-server", e.what());
        }
      },
      "server: the Discovery Server's IPv4 address[:port] (port 11811 by default)");
}

void finish_discovery_options(DiscoveryOptions& options, const std::string& mode_text) {
  options.mode = parse_discovery_mode(mode_text);
  options.check();
}

void apply_discovery(const DiscoveryOptions& options, fdds::DomainParticipantQos& qos) {
  options.check();
  auto& builtin = qos.wire_protocol().builtin;
  switch (options.mode) {
    case DiscoveryMode::Multicast:
      return;
    case DiscoveryMode::InitialPeers:
      // Port 0: Fast DDS fills in the metatraffic unicast ports of participant ids 0..maxInitialPeersRange-1.
      for (const auto& p : options.peers) builtin.initialPeersList.push_back(udp_locator(p, 0));
      widen_initial_peers(qos, options.peer_participants);
      return;
    case DiscoveryMode::Server: {
      builtin.discovery_config.discoveryProtocol = rtps::DiscoveryProtocol_t::CLIENT;
      rtps::RemoteServerAttributes server;
      server.ReadguidPrefix(rtps::DEFAULT_ROS2_SERVER_GUIDPREFIX);
      server.metatrafficUnicastLocatorList.push_back(udp_locator(options.server_address, options.server_port));
      builtin.discovery_config.m_DiscoveryServers.push_back(server);
      return;
    }
  }
}

DiscoveryServer::DiscoveryServer(int domain_id, const std::string& address, uint16_t port) {
  DiscoveryOptions check;
  check.mode = DiscoveryMode::Server;
  check.server_address = address;
  check.server_port = port;
  check.check();
  // Fast DDS would serve on any address without complaint; clients would then wait for nothing.
  const auto local = local_ipv4_addresses();
  if (std::find(local.begin(), local.end(), address) == local.end()) {
    std::string have;
    for (const auto& a : local) have += (have.empty() ? "" : ", ") + a;
    throw DdsError("cannot start the Discovery Server on " + address + ":" + std::to_string(port) + ": " + address +
                   " is not an address of this host (it has " + have + ")");
  }
  fdds::DomainParticipantQos qos;
  qos.name("terrlab_discovery_server");
  auto& builtin = qos.wire_protocol().builtin;
  builtin.discovery_config.discoveryProtocol = rtps::DiscoveryProtocol_t::SERVER;
  rtps::get_server_client_default_guidPrefix(0, qos.wire_protocol().prefix);
  builtin.metatrafficUnicastLocatorList.push_back(udp_locator(address, port));
  participant_ = fdds::DomainParticipantFactory::get_instance()->create_participant(domain_id, qos);
  if (!participant_) {
    throw DdsError("cannot start the Discovery Server on " + address + ":" + std::to_string(port));
  }
}

DiscoveryServer::~DiscoveryServer() {
  if (participant_) fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

}  // namespace terrlab::dds

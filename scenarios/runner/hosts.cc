#include "scenarios/runner/hosts.h"

#include <arpa/inet.h>

#include <map>
#include <set>

#include "common/config/readers.h"
#include "scenarios/runner/scenario.h"
#include "scenarios/runner/scenario_keys.h"

namespace terrlab::runner {

namespace {

bool is_ipv4(const std::string& text) {
  in_addr addr{};
  return inet_pton(AF_INET, text.c_str(), &addr) == 1;
}

std::string quoted_list(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

NetworkConfig read_network_config(config::Section root) {
  NetworkConfig net;
  auto section = root.section("network").with_keys(network_keys());
  std::string mode = "multicast";
  section.get("discovery", mode);
  net.discovery.mode = dds::parse_discovery_mode(mode);
  section.get("peers", net.discovery.peers);
  for (const auto& p : net.discovery.peers) {
    if (!is_ipv4(p)) section.fail("peers", "'" + p + "' is not an IPv4 address");
  }
  int peer_participants = static_cast<int>(net.discovery.peer_participants);
  section.get("peer_participants", peer_participants);
  net.discovery.peer_participants = static_cast<uint32_t>(peer_participants);
  auto server = section.section("server");
  server.get("address", net.discovery.server_address);
  int port = net.discovery.server_port;
  server.get("port", port);
  net.discovery.server_port = static_cast<uint16_t>(port);
  server.get("start", net.start_server);
  server.finish();
  section.finish();
  if (net.discovery.mode != dds::DiscoveryMode::InitialPeers && section.has("peers")) {
    section.fail("peers", "is for discovery initial_peers (discovery is " + mode + ")");
  }
  if (net.discovery.mode != dds::DiscoveryMode::Server && section.has("server")) {
    section.fail("server", "is for discovery server (discovery is " + mode + ")");
  }
  if (net.discovery.mode == dds::DiscoveryMode::InitialPeers && net.discovery.peers.empty()) {
    section.fail("peers", "discovery initial_peers needs the IPv4 address of every host of the run");
  }
  if (net.discovery.mode == dds::DiscoveryMode::Server) {
    if (net.discovery.server_address.empty()) {
      server.fail("address", "discovery server needs the Discovery Server's IPv4 address");
    }
    if (!is_ipv4(net.discovery.server_address)) {
      server.fail("address", "'" + net.discovery.server_address + "' is not an IPv4 address");
    }
  }
  return net;
}

HostPlacement::HostPlacement(config::Section root) {
  std::set<std::string> names;
  for (auto entry : root.list("hosts")) {
    auto h = entry.with_keys(host_keys());
    HostSpec host;
    h.require("name", host.name);
    config::check_name(h, "name", host.name);
    if (!names.insert(host.name).second) h.fail("name", "host '" + host.name + "' is defined twice");
    h.get("netns", host.netns);
    if (!host.netns.empty() && !config::is_name(host.netns)) {
      h.fail("netns", "must be a network namespace name (letters, digits, '_', '-', '.'), got '" + host.netns + "'");
    }
    const bool local_given = h.has("local");
    host.local = !host.netns.empty();
    h.get("local", host.local);
    if (local_given && !host.local && !host.netns.empty()) {
      h.fail("local", "a host with a netns is a namespace of this machine; it cannot be local: false");
    }
    h.require("participants", host.participants);
    h.finish();
    hosts_.push_back(std::move(host));
    sections_.push_back(h);
  }
}

void HostPlacement::place(std::vector<ParticipantSpec>& participants) const {
  std::map<std::string, ParticipantSpec*> by_name;
  std::vector<std::string> known;
  for (auto& p : participants) {
    by_name[p.name] = &p;
    known.push_back(p.name);
  }
  std::map<std::string, std::string> placed;  // participant -> host
  for (std::size_t i = 0; i < hosts_.size(); ++i) {
    const auto& host = hosts_[i];
    for (const auto& name : host.participants) {
      auto it = by_name.find(name);
      if (it == by_name.end()) {
        sections_[i].fail("participants", "no participant '" + name + "' in this scenario (it has " + quoted_list(known) + ")");
      }
      if (auto [at, fresh] = placed.emplace(name, host.name); !fresh) {
        sections_[i].fail("participants", "participant '" + name + "' is already placed on host '" + at->second + "'");
      }
      ParticipantSpec& p = *it->second;
      p.host = host.name;
      p.by_hand = !host.local;
      if (!host.netns.empty()) {
        std::vector<std::string> prefix = {"ip", "netns", "exec", host.netns};
        prefix.insert(prefix.end(), p.launch_prefix.begin(), p.launch_prefix.end());
        p.launch_prefix = std::move(prefix);
      }
    }
  }
}

std::string node_command_line(const ParticipantSpec& participant, int domain_id, const dds::DiscoveryOptions& discovery) {
  std::string line = "terrlab node " + participant.role + " --name " + participant.name + " --domain " + std::to_string(domain_id);
  for (const auto& a : discovery.args()) line += " " + a;
  return line;
}

}  // namespace terrlab::runner

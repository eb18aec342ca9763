#include "scenarios/runner/commands/node_command.h"

#include <unistd.h>

#include <chrono>
#include <fstream>
#include <iostream>
#include <vector>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "common/dds/endpoints.h"
#include "common/process/run_process.h"
#include "scenarios/runner/commands/run_command.h"
#include "terrlab_msgs/scenario_config.h"

namespace terrlab::runner {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

NodeChoice choose_participant(const msg::ScenarioConfig& config, const std::string& role, const std::string& name) {
  NodeChoice choice;
  std::string all;
  std::vector<const msg::ParticipantConfig*> of_role;
  for (const auto& p : config.participants()) {
    all += (all.empty() ? "" : ", ") + p.name() + " (" + p.role() + ")";
    if (p.role() == role) of_role.push_back(&p);
  }
  const std::string run = "run '" + config.name() + "'";
  if (!name.empty()) {
    for (const auto& p : config.participants()) {
      if (p.name() != name) continue;
      if (p.role() != role) {
        choice.error = run + ": participant '" + name + "' has role " + p.role() + ", not " + role;
      } else {
        choice.participant = &p;
      }
      return choice;
    }
    choice.error = run + " has no participant '" + name + "'; it has " + (all.empty() ? "none" : all);
    return choice;
  }
  if (of_role.size() == 1) {
    choice.participant = of_role.front();
  } else if (of_role.empty()) {
    choice.error = run + " has no participant of role " + role + "; it has " + (all.empty() ? "none" : all);
  } else {
    std::string names;
    for (const auto* p : of_role) names += (names.empty() ? "" : ", ") + p->name();
    choice.error = run + " has " + std::to_string(of_role.size()) + " participants of role " + role + " (" + names +
                   "): pick one with --name";
  }
  return choice;
}

int run_node(const NodeCommandOptions& options) {
  install_interrupt_handlers();
  const std::string who = options.name.empty() ? options.role : options.name;
  msg::ScenarioConfig config;
  {
    // A short-lived participant only for the ScenarioConfig; the node makes its own once it runs.
    dds::Participant participant({options.domain, "terrlab_node_" + who, dds::parse_transport(options.transport),
                                  dds::default_qos_file(), {}, options.discovery});
    dds::Reader<msg::ScenarioConfig> reader(participant);
    spdlog::info("node {}: waiting for the run's ScenarioConfig on DDS domain {} (discovery {})", who, options.domain,
                 dds::to_string(options.discovery.mode));
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(options.wait_s);
    bool received = false;
    while (!received) {
      if (interrupted()) return kInterrupted;
      if (options.wait_s > 0 && std::chrono::steady_clock::now() > deadline) {
        std::cerr << "terrlab node: no run published its ScenarioConfig on DDS domain " << options.domain << " within "
                  << options.wait_s << " s (is `terrlab run` started with --domain " << options.domain
                  << " and the same discovery options, and can this host reach it?)\n";
        return kRunFailed;
      }
      reader.wait_for_data(100ms);
      for (auto& s : reader.take()) {
        config = std::move(s);
        received = true;
      }
    }
  }
  const auto choice = choose_participant(config, options.role, options.name);
  if (!choice.participant) {
    std::cerr << "terrlab node: " << choice.error << "\n";
    return kBadInput;
  }
  const auto& p = *choice.participant;
  const fs::path dir = options.dir.empty()
                           ? fs::temp_directory_path() / ("terrlab-node-" + std::to_string(options.domain) + "-" + p.name())
                           : options.dir;
  const fs::path config_file = fs::absolute(dir / (p.name() + ".yaml"));
  try {
    fs::create_directories(dir);
    std::ofstream out(config_file);
    out << p.config_yaml();
    if (!out) throw std::runtime_error("cannot write " + config_file.string());
  } catch (const std::exception& e) {
    std::cerr << "terrlab node: " << e.what() << "\n";
    return kBadInput;
  }
  const fs::path executable = resolve_executable(p.executable(), fs::current_path());
  std::vector<std::string> args = {executable.string(), "--name", p.name(), "--domain", std::to_string(options.domain),
                                   "--transport", options.transport, "--config", config_file.string(), "--qos",
                                   dds::default_qos_file().string()};
  for (const auto& a : options.discovery.args()) args.push_back(a);
  for (const auto& a : p.args()) args.push_back(a);
  spdlog::info("node {}: run '{}' seed {}: starting {} ({}), config {}", who, config.name(), config.seed(),
               executable.string(), p.role(), config_file.string());
  std::cout.flush();
  std::cerr.flush();
  const std::string why = process::exec(args);
  std::cerr << "terrlab node: cannot start " << executable.string() << ": " << why << "\n";
  return kBadInput;
}

void add_node_command(CLI::App& app, int& exit_code) {
  static NodeCommandOptions options;
  auto* cmd = app.add_subcommand("node", "join a run as one of its participants, started by hand on another host");
  cmd->add_option("role", options.role, "vehicle_sim, sensor_sim, ins_bridge, terrain_nav, or a custom role")->required();
  cmd->add_option("--name", options.name, "the participant's name in the run (needed when the role has several)");
  cmd->add_option("--domain", options.domain, "the run's DDS domain (`terrlab run` prints it)")
      ->required()
      ->check(CLI::Range(0, 232));
  cmd->add_option("--transport", options.transport, "shm (shared memory + UDP) or udp")->check(CLI::IsMember({"shm", "udp"}));
  dds::add_discovery_options(*cmd, options.discovery, options.discovery_mode);
  cmd->add_option("--dir", options.dir, "where to write the participant's config file");
  cmd->add_option("--wait-s", options.wait_s, "how long to wait for the run (0: forever)")->check(CLI::NonNegativeNumber);
  cmd->callback([&exit_code] {
    try {
      dds::finish_discovery_options(options.discovery, options.discovery_mode);
    } catch (const std::invalid_argument& e) {
      std::cerr << "terrlab node: " << e.what() << "\n";
      exit_code = kBadInput;
      return;
    }
    exit_code = run_node(options);
  });
}

}  // namespace terrlab::runner

/// Stage 2 of `terrlab run`: the DDS domain, the discovery server, the participants started or expected.
#include <cstdlib>

#include <spdlog/spdlog.h>

#include "scenarios/runner/commands/run_stages.h"

namespace terrlab::runner {

namespace fs = std::filesystem;

namespace {

/// The participant's --config file: its own config section plus the run-wide keys it may need.
std::string participant_config(const Scenario& sc, const ParticipantSpec& p) {
  YAML::Node node = YAML::Clone(p.config);
  YAML::Node scenario;
  scenario["name"] = sc.name;
  scenario["seed"] = sc.seed;
  scenario["duration_s"] = sc.duration_s;
  scenario["step_s"] = sc.step_s;
  node["scenario"] = scenario;
  YAML::Emitter out;
  out << node;
  return std::string(out.c_str()) + "\n";
}

/// What `terrlab node` needs to start the participant on another host (published in ScenarioConfig).
msg::ParticipantConfig published_config(const ParticipantSpec& p, const std::string& config_yaml) {
  msg::ParticipantConfig c;
  c.name(p.name);
  c.role(p.role);
  c.executable(p.executable);
  c.args(p.args);
  c.config_yaml(config_yaml);
  return c;
}

/// The command line of a participant this host starts: its executable (behind its launch_prefix) and the
/// run's options.
ChildSpec child_spec(const RunOptions& options, const PreparedRun& run, const ParticipantSpec& p, int domain_id,
                     const fs::path& config_file) {
  const Scenario& sc = run.scenario;
  ChildSpec spec{p.name, resolve_executable(p.executable, run.scenario_dir),
                 {"--name", p.name, "--domain", std::to_string(domain_id), "--transport",
                  dds::to_string(options.transport), "--config", config_file.string(), "--qos",
                  dds::default_qos_file().string()},
                 run.out_dir / "logs" / (p.name + ".log"), {}};
  if (sc.security.enabled) spec.args.insert(spec.args.end(), {"--security-dir", sc.security.dir.string()});
  for (const auto& a : sc.network.discovery.args()) spec.args.push_back(a);
  for (const auto& a : p.args) spec.args.push_back(a);
  if (!p.launch_prefix.empty()) {
    std::vector<std::string> args(p.launch_prefix.begin() + 1, p.launch_prefix.end());
    args.push_back(spec.executable.string());
    args.insert(args.end(), spec.args.begin(), spec.args.end());
    spec.args = std::move(args);
    spec.executable = resolve_executable(p.launch_prefix.front(), run.scenario_dir);
  }
  return spec;
}

}  // namespace

dds::DomainLock claim_domain(const RunOptions& options, const PreparedRun& run) {
  const Scenario& sc = run.scenario;
  install_interrupt_handlers();
  auto domain = options.domain ? dds::DomainLock::fixed(*options.domain) : dds::DomainLock::claim();
  spdlog::info("run '{}' seed {} on DDS domain {} ({}), output {}", sc.name, sc.seed, domain.id(),
               dds::to_string(options.transport), run.out_dir.string());
  if (sc.security.enabled) spdlog::info("DDS Security on (PKI-DH, access control, AES-GCM), files in {}", sc.security.dir.string());
  return domain;
}

ProfileCollection start_profile_collection(const RunOptions& options, const fs::path& out_dir) {
  ProfileCollection collection;
  collection.enabled = options.profile;
  // --profile: the participants write their phase timers into out_dir/profile (lockstep_profile.h).
  const fs::path profile_dir = fs::absolute(out_dir / "profile");
  if (options.profile) {
    fs::create_directories(profile_dir);
    setenv("TERRLAB_PROFILE_DIR", profile_dir.c_str(), 1);
  } else {
    unsetenv("TERRLAB_PROFILE_DIR");
  }
  double* load = collection.load_at_start;
  if (getloadavg(load, 3) != 3) load[0] = load[1] = load[2] = 0;
  return collection;
}

void launch_participants(const RunOptions& options, const PreparedRun& run, LaunchedRun& launched) {
  const Scenario& sc = run.scenario;
  const int domain_id = launched.domain.id();
  if (sc.network.discovery.mode == dds::DiscoveryMode::Server && sc.network.start_server) {
    launched.discovery_server = std::make_unique<dds::DiscoveryServer>(domain_id, sc.network.discovery.server_address,
                                                                       sc.network.discovery.server_port);
  }
  for (const auto& p : sc.participants) {
    const fs::path config_file = fs::absolute(run.out_dir / "config" / (p.name + ".yaml"));
    write_text(config_file, participant_config(sc, p));
    launched.published.push_back(published_config(p, participant_config(sc, p)));
    if (p.by_hand) {
      const auto command = node_command_line(p, domain_id, sc.network.discovery);
      spdlog::info("expecting '{}' on host {}: start it there with `{}`", p.name, p.host, command);
      launched.where[p.name] = "host " + p.host + ": start it there with `" + command + "`";
    } else {
      launched.children.spawn(child_spec(options, run, p, domain_id, config_file));
    }
    launched.expected.push_back(p.name);
  }
  for (const auto& e : sc.external) {
    launched.expected.push_back(e.name);
    launched.where[e.name] = external_hint(e, domain_id);  // real equipment: what to start
    spdlog::info("waiting for {}", launched.where[e.name]);
  }
}

}  // namespace terrlab::runner

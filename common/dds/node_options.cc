#include "common/dds/node_options.h"

#include <csignal>
#include <cstdlib>
#include <iostream>

#include <CLI/CLI.hpp>
#include <fastdds/dds/log/Log.hpp>
#include <spdlog/spdlog.h>

#include "common/core/crash_report.h"

namespace terrlab::dds {

namespace {
std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop.store(true); }

/// TERRLAB_FASTDDS_LOG=warning|info: Fast DDS's own log (to stdout, so into the participant's log) at that level;
/// Fast DDS's default, errors only, otherwise. For diagnosing discovery and security (docs/SECURITY.md).
void set_fastdds_log_level() {
  using eprosima::fastdds::dds::Log;
  const char* level = std::getenv("TERRLAB_FASTDDS_LOG");
  if (!level || !*level) return;
  const std::string l(level);
  if (l == "warning") Log::SetVerbosity(Log::Kind::Warning);
  else if (l == "info") Log::SetVerbosity(Log::Kind::Info);
  else if (l == "error") Log::SetVerbosity(Log::Kind::Error);
  else std::cerr << "TERRLAB_FASTDDS_LOG='" << l << "' ignored (expected error, warning or info)\n";
}
}  // namespace

const std::atomic<bool>& stop_requested() { return g_stop; }

void add_node_options(CLI::App& app, NodeOptions& options) {
  app.add_option("--name", options.participant.name, "participant name (unique in the run)")->required();
  app.add_option("--domain", options.participant.domain_id, "DDS domain of the run")->check(CLI::Range(0, 232));
  app.add_option("--transport", options.transport, "shm (shared memory + UDP) or udp (UDPv4 only)")
      ->check(CLI::IsMember({"shm", "udp"}));
  app.add_option("--config", options.config_file, "this participant's configuration (YAML)")->check(CLI::ExistingFile);
  app.add_option("--qos", options.participant.qos_file, "Fast DDS XML profiles")->check(CLI::ExistingFile);
  app.add_option("--log-level", options.log_level, "trace, debug, info, warn, error");
  app.add_option("--security-dir", options.participant.security_dir, "DDS Security: folder made by `terrlab certs`")
      ->check(CLI::ExistingDirectory);
  add_discovery_options(app, options.participant.discovery, options.discovery);
}

void start_node(NodeOptions& options) {
  options.participant.transport = parse_transport(options.transport);
  try {
    finish_discovery_options(options.participant.discovery, options.discovery);
  } catch (const std::invalid_argument& e) {
    std::cerr << options.participant.name << ": " << e.what() << "\n";
    std::exit(2);
  }
  spdlog::set_level(spdlog::level::from_str(options.log_level));
  spdlog::set_pattern("[%H:%M:%S.%e] [%n] [%l] %v");
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  core::install_crash_report(options.participant.name.c_str());
  set_fastdds_log_level();
}

}  // namespace terrlab::dds

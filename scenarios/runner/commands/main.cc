/// The terrlab command: run, node, replay, map, certs, scenario keys, ... (`./terrlab` at the repository root installs, builds, then calls this.)
#include <iostream>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "common/core/crash_report.h"
#include "scenarios/runner/commands/depth_command.h"
#include "scenarios/runner/commands/residuals_command.h"
#include "scenarios/runner/commands/certs_command.h"
#include "scenarios/runner/commands/evaluate_command.h"
#include "scenarios/runner/commands/keys_command.h"
#include "scenarios/runner/commands/map_command.h"
#include "scenarios/runner/commands/montecarlo_command.h"
#include "scenarios/runner/commands/node_command.h"
#include "scenarios/runner/commands/replay_command.h"
#include "scenarios/runner/commands/report_command.h"
#include "scenarios/runner/commands/run_command.h"

using namespace terrlab::runner;

int main(int argc, char** argv) {
  terrlab::core::install_crash_report("terrlab");
  CLI::App app{"TerrLab: a distributed co-simulator and evaluation lab for terrain-referenced navigation"};
  app.require_subcommand(1);
  std::string log_level = "info";
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error")->check(CLI::IsMember({"trace", "debug", "info", "warn", "error"}));
  int exit_code = 0;
  // Each command adds itself (in this order in --help); its callback sets exit_code.
  add_run_command(app, exit_code);
  add_replay_command(app, exit_code);
  add_evaluate_command(app, exit_code);
  add_report_command(app, exit_code);
  add_montecarlo_command(app, exit_code);
  add_campaign_command(app, exit_code);
  add_map_command(app, exit_code);
  add_certs_command(app, exit_code);
  add_scenario_command(app, exit_code);
  add_node_command(app, exit_code);
  add_depth_command(app, exit_code);
  terrlab::sensor::add_sensor_command(app, exit_code);

  app.parse_complete_callback([&] {
    spdlog::set_level(spdlog::level::from_str(log_level));
    spdlog::set_pattern("[%H:%M:%S.%e] [terrlab] [%l] %v");
  });
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kBadInput;
  }
  return exit_code;
}

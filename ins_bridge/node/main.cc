/// ins_bridge: the lockstep participant that publishes what the vehicle believes (NavSolution), from
/// the simulated INS (bias model or aided strapdown) or an external navigation log, and takes the
/// terrain-navigation fixes of `ins.aiding` back in.
///   ins_bridge --name N --domain D --config FILE.yaml [--transport shm|udp] [--qos FILE.xml]
/// FILE.yaml holds the `ins:` section (ins_config.h) and the runner's `scenario:` section (seed, and dir:
/// the scenario's folder, against which a relative ins.external.csv is resolved).
#include <filesystem>
#include <fstream>
#include <iostream>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "common/config/config.h"
#include "common/dds/lockstep_participant.h"
#include "common/dds/node_options.h"
#include "ins_bridge/ins_config.h"
#include "ins_bridge/node/ins_node.h"

int main(int argc, char** argv) {
  CLI::App app{"TerrLab ins_bridge: INS simulation and navigation bridge"};
  terrlab::dds::NodeOptions node;
  terrlab::dds::add_node_options(app, node);
  CLI11_PARSE(app, argc, argv);
  terrlab::dds::start_node(node);

  terrlab::ins::InsConfig config;
  std::uint64_t seed = 1;
  try {
    if (node.config_file.empty()) throw terrlab::config::Error("ins_bridge: --config FILE is required");
    auto doc = terrlab::config::Document::from_file(node.config_file);
    auto root = doc.root();
    // The runner's section (its other keys are the runner's business, so no finish() on it).
    auto scenario = root.section("scenario");
    scenario.get("seed", seed);
    std::string dir;
    scenario.get("dir", dir);
    config = terrlab::ins::read_ins_config(root.section("ins"));
    root.finish();
    // A relative external log is relative to the scenario file's folder.
    if (!config.external_csv.empty() && config.external_csv.is_relative() && !dir.empty()) {
      config.external_csv = std::filesystem::path(dir) / config.external_csv;
    }
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }

  try {
    terrlab::ins::InsNode ins(config, seed);
    terrlab::dds::Participant participant(node.participant);
    terrlab::dds::LockstepParticipant lockstep(
        participant, {"ins_bridge", std::chrono::milliseconds(10000), std::chrono::milliseconds(600000),
                      &terrlab::dds::stop_requested()});
    auto& truth_in = lockstep.subscribe<terrlab::msg::VehicleTruth>();
    auto& fix_in = lockstep.subscribe<terrlab::msg::PositionFix>();
    auto& nav_out = lockstep.publish<terrlab::msg::NavSolution>();
    lockstep.run([&](const terrlab::dds::StepContext& step) {
      for (auto& s : ins.step(step, truth_in.samples(), fix_in.samples())) nav_out.write(s);
    });
    {
      const auto c = ins.fix_counts();
      spdlog::info("{}: finished; fixes accepted {}, rejected by the gate {}, invalid {}, late {}, ignored (status) {}",
                   node.participant.name, c.accepted, c.rejected_gate, c.rejected_invalid, c.rejected_late,
                   ins.fixes_ignored_status());
      std::ofstream out(std::filesystem::path(node.config_file).replace_extension(".metrics.json"));
      out << terrlab::ins::fix_metrics_json(c, ins.fixes_ignored_status());
      if (!out) spdlog::warn("{}: cannot write its metrics beside {}", node.participant.name, node.config_file.string());
    }
    spdlog::info("{}: finished", node.participant.name);
    return 0;
  } catch (const std::exception& e) {
    spdlog::error("{}: {}", node.participant.name, e.what());
    return 1;
  }
}

#include "common/node/node_main.h"

#include <fstream>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

namespace terrlab::node::detail {

std::optional<int> start(int argc, char** argv, const std::string& about, dds::NodeOptions& options) {
  CLI::App app{about};
  dds::add_node_options(app, options);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kFinished : kBadConfig;  // --help, or the option that was wrong
  }
  dds::start_node(options);  // exits 2 itself on bad discovery options
  return std::nullopt;
}

std::unique_ptr<NodeFile> open_config(const dds::NodeOptions& options) {
  if (options.config_file.empty()) throw config::Error("--config FILE is required");
  return std::make_unique<NodeFile>(options.config_file);
}

int fail(const dds::NodeOptions& options, const std::exception& e, int code) {
  spdlog::error("{}: {}", options.participant.name, e.what());
  return code;
}

dds::LockstepOptions lockstep_options(const std::string& role) {
  return {role, std::chrono::milliseconds(10000), std::chrono::milliseconds(600000), &dds::stop_requested()};
}

void write_metrics(const dds::NodeOptions& options, const nlohmann::ordered_json& metrics) {
  if (metrics.is_null()) return;
  std::filesystem::path file = options.config_file;
  file.replace_extension(".metrics.json");
  std::ofstream out(file);
  out << metrics.dump(2) << '\n';
  if (!out) throw std::runtime_error("cannot write its metrics to " + file.string());
}

}  // namespace terrlab::node::detail

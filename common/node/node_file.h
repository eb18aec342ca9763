#pragma once
/// A node's --config file: the sections the runner wrote for this participant (docs/COMPONENTS.md) and the
/// run-wide `scenario: {name, seed, duration_s, step_s, dir}`. Read here once for every node, so that each
/// resolves relative paths the same way: against `scenario.dir` when the file names one (a hand-written
/// file beside a scenario), else against the file's own folder. The runner writes absolute paths and no dir.
#include <cstdint>
#include <filesystem>
#include <string>

#include "common/config/config.h"

namespace terrlab::node {

/// The run-wide keys (scenario.*); every other key of the section is an error.
struct ScenarioKeys {
  std::string name;
  std::uint64_t seed = 1;
  double duration_s = 0.0;
  double step_s = 0.1;
  std::filesystem::path dir;  ///< the scenario file's folder, or empty
};

class NodeFile {
 public:
  /// Loads the file and reads `scenario:`; throws config::Error naming the key and file:line.
  explicit NodeFile(const std::filesystem::path& file);
  NodeFile(const NodeFile&) = delete;
  NodeFile& operator=(const NodeFile&) = delete;

  /// The top-level mapping; the component reads its own sections from it.
  config::Section root() { return doc_.root(); }
  const ScenarioKeys& scenario() const { return scenario_; }
  const std::filesystem::path& file() const { return file_; }
  /// scenario.dir when given, else the folder of the file: what relative paths in its sections mean.
  std::filesystem::path base_dir() const;
  /// `path` as is when absolute or empty, else against base_dir().
  std::filesystem::path resolve(const std::filesystem::path& path) const;
  /// Top-level sections not read so far are someone else's (a node that shares its file): not errors.
  void ignore_other_sections();
  /// Unknown keys anywhere are an Error (called by node_main after the component's read_config).
  void finish();

 private:
  std::filesystem::path file_;
  config::Document doc_;
  ScenarioKeys scenario_;
};

}  // namespace terrlab::node

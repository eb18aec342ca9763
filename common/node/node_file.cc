#include "common/node/node_file.h"

namespace terrlab::node {

NodeFile::NodeFile(const std::filesystem::path& file) : file_(file), doc_(config::Document::from_file(file)) {
  auto scenario = doc_.root().section("scenario");
  scenario.get("name", scenario_.name);
  scenario.get("seed", scenario_.seed);
  scenario.get("duration_s", scenario_.duration_s, config::Check::non_negative());
  scenario.get("step_s", scenario_.step_s, config::Check::positive());
  std::string dir;
  scenario.get("dir", dir);
  scenario_.dir = dir;
  scenario.finish();
}

std::filesystem::path NodeFile::base_dir() const {
  if (!scenario_.dir.empty()) return scenario_.dir;
  return std::filesystem::absolute(file_).parent_path();
}

std::filesystem::path NodeFile::resolve(const std::filesystem::path& path) const {
  if (path.empty() || path.is_absolute()) return path;
  return base_dir() / path;
}

void NodeFile::ignore_other_sections() {
  auto root = doc_.root();
  for (const auto& key : root.keys()) root.node(key);
}

void NodeFile::finish() { doc_.root().finish(); }

}  // namespace terrlab::node

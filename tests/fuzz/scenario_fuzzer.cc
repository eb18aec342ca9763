/// libFuzzer target: the scenario loader (common/config Document parsing, --set overrides and the runner's
/// validation with every component's section reader, scenarios/runner/scenario.cc and components.cc).
/// Input: YAML text; leading lines "#set KEY=VALUE" are also applied as --set overrides.
/// The only error allowed out of load_scenario is config::Error (its documented type); anything else,
/// a crash, a sanitizer report or a leak is a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "common/config/config.h"
#include "scenarios/runner/scenario.h"

namespace {
std::filesystem::path scenario_file() {
  static const std::filesystem::path file = [] {
    const auto dir = std::filesystem::temp_directory_path() / ("terrlab_fuzz_scenario_" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    return dir / "fuzz.yaml";
  }();
  return file;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> sets;
  std::size_t pos = 0;
  while (text.compare(pos, 5, "#set ") == 0) {
    const auto end = text.find('\n', pos);
    sets.push_back(text.substr(pos + 5, end == std::string::npos ? std::string::npos : end - pos - 5));
    if (end == std::string::npos) break;
    pos = end + 1;
  }
  {
    std::ofstream out(scenario_file(), std::ios::binary | std::ios::trunc);
    out << text;
  }
  try {
    const auto scenario = terrlab::runner::load_scenario(scenario_file(), sets);
    (void)terrlab::runner::config_text(scenario);
  } catch (const terrlab::config::Error&) {
    // the documented error: one line naming the key and where
  }
  return 0;
}

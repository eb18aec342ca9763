// Behaviour unchanged, checked (issue 19): every shipped scenario, run for 30 s of simulated time with
// seed 1, gives the recorded files whose SHA-256 digests are in tests/integration/golden/<name>.sha256
// (every CSV: truth, navigation, fixes, bounds; record.mcap holds the resolved absolute paths of the data
// files, which differ between clones, and metrics.json wall-clock figures, so both are left out; the
// CSVs are computed from the recording). A refactoring must
// keep them; a change that means to alter results regenerates them, and says so in its commit:
//   TERRLAB_GOLDEN_UPDATE=1 build/release/bin/golden_outputs_test
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/integration/command.h"

namespace terrlab::testing {
namespace {

namespace fs = std::filesystem;

const fs::path kScenarios = fs::path(TERRLAB_SOURCE_DIR) / "scenarios";
const fs::path kGolden = fs::path(TERRLAB_SOURCE_DIR) / "tests/integration/golden";

std::vector<std::string> shipped_scenarios() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(kScenarios)) {
    if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

/// One run of `name` (30 s, seed 1, no report) into `out`; replay_real_nav replays monterey_dvl's.
void run_scenario(const std::string& name, const fs::path& out) {
  std::vector<std::string> argv = {bin("terrlab"), "run", (kScenarios / (name + ".yaml")).string(), "--seed", "1",
                                   "--out", out.string(), "--set", "duration_s=30", "--set", "output.report=false"};
  if (name == "replay_real_nav") {
    const fs::path source = out.parent_path() / (out.filename().string() + "-source");
    run_scenario("monterey_dvl", source);
    argv.insert(argv.end(), {"--set", "replay.recording=" + (source / "record.mcap").string()});
  }
  const CommandResult r = run(argv, std::chrono::seconds(300));
  ASSERT_EQ(r.exit_code, 0) << name << ":\n" << r.output;
}

/// "<sha256>  <file>" per recorded file, sorted by file name (sha256sum's format).
std::string digests(const fs::path& dir) {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string f = e.path().filename().string();  // run folder: flat
    if (e.path().extension() == ".csv") files.push_back(f);
  }
  std::sort(files.begin(), files.end());
  std::vector<std::string> argv = {"/usr/bin/sha256sum"};  // coreutils; run() takes a path
  for (const auto& f : files) argv.push_back((dir / f).string());
  const CommandResult r = run(argv);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  // Paths relative to the run folder.
  std::string out;
  std::istringstream in(r.output);
  for (std::string line; std::getline(in, line);) {
    const auto slash = line.rfind('/');
    const auto sep = line.find("  ");
    if (slash == std::string::npos || sep == std::string::npos) continue;
    out += line.substr(0, sep) + "  " + line.substr(slash + 1) + "\n";
  }
  return out;
}

class GoldenOutputs : public ::testing::TestWithParam<std::string> {};

TEST_P(GoldenOutputs, RecordedFilesKeepTheirDigests) {
  const std::string name = GetParam();
  const fs::path out = fresh_dir(name) / "run";
  run_scenario(name, out);
  if (HasFatalFailure()) return;
  const std::string now = digests(out);
  ASSERT_FALSE(now.empty()) << "no recorded file in " << out;
  const fs::path golden = kGolden / (name + ".sha256");
  if (std::getenv("TERRLAB_GOLDEN_UPDATE") != nullptr) {
    fs::create_directories(kGolden);
    std::ofstream(golden) << now;
    GTEST_SKIP() << "wrote " << golden;
  }
  ASSERT_TRUE(fs::exists(golden)) << golden << " is missing: TERRLAB_GOLDEN_UPDATE=1 " << bin("golden_outputs_test");
  const std::string expected = read_file(golden);
  if (now != expected) {
    // Name the files that differ.
    std::istringstream a(expected), b(now);
    std::string differ;
    for (;;) {
      std::string la, lb;
      const bool more_a = static_cast<bool>(std::getline(a, la));
      const bool more_b = static_cast<bool>(std::getline(b, lb));
      if (!more_a && !more_b) break;
      if (la != lb) differ += "\n  expected " + la + "\n  got      " + lb;
    }
    ADD_FAILURE() << name << ": the recorded files changed (run folder " << out << "):" << differ
                  << "\nIf the change means to alter results: TERRLAB_GOLDEN_UPDATE=1 " << bin("golden_outputs_test");
  }
}

INSTANTIATE_TEST_SUITE_P(Shipped, GoldenOutputs, ::testing::ValuesIn(shipped_scenarios()),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

TEST(GoldenOutputsCoverage, EveryShippedScenarioHasDigests) {
  for (const auto& name : shipped_scenarios()) {
    EXPECT_TRUE(fs::exists(kGolden / (name + ".sha256"))) << name << " has no digests in " << kGolden;
  }
}

}  // namespace
}  // namespace terrlab::testing

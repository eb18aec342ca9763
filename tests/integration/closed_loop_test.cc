/// The closed loop end to end through the real terrlab command and every component process: vehicle_sim,
/// sensor_sim, ins_bridge and one terrain_nav per estimator, shortened to 60 s (issue 8 acceptance).
#include <gtest/gtest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "tests/integration/command.h"

namespace terrlab::testing {
namespace {

namespace fs = std::filesystem;

std::string closed_loop() { return std::string(TERRLAB_SOURCE_DIR) + "/scenarios/closed_loop.yaml"; }

CommandResult run_short(const fs::path& out, std::vector<std::string> extra = {}) {
  std::vector<std::string> argv = {bin("terrlab"), "run", closed_loop(), "--out", out.string(), "--set", "duration_s=60",
                                   "--set", "output.report=false"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return run(argv, std::chrono::seconds(240));
}

TEST(ClosedLoop, ShortDefaultRunProducesSaneMetrics) {
  const auto out = fresh_dir();
  const auto r = run_short(out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto m = nlohmann::json::parse(read_file(out / "metrics.json"));
  for (const char* key : {"sim_duration_s", "wall_s", "rtf", "steps"}) EXPECT_TRUE(m["run"].contains(key)) << key;
  EXPECT_GT(m["run"]["rtf"].get<double>(), 1.0);
  EXPECT_EQ(m["run"]["steps"], 601);
  ASSERT_TRUE(m.contains("ins"));
  EXPECT_GT(m["ins"]["fixes"].get<int>(), 100);
  ASSERT_TRUE(m["estimators"].contains("pmf")) << m.dump(2);
  for (const auto& [name, e] : m["estimators"].items()) {
    EXPECT_GT(e["fixes"].get<int>(), 0) << name;
    for (const char* key : {"rms_horizontal_error_m", "cep50_m", "cep95_m", "final_horizontal_error_m", "nees_mean"}) {
      ASSERT_TRUE(e[key].is_number()) << name << " " << key;
      EXPECT_TRUE(std::isfinite(e[key].get<double>())) << name << " " << key;
    }
  }
  for (const char* f : {"truth.csv", "nav.csv", "fix_pmf.csv", "record.mcap", "scenario.yaml"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
}

TEST(ClosedLoop, SameSeedGivesIdenticalFiles) {
  const auto a = fresh_dir("a");
  const auto b = fresh_dir("b");
  ASSERT_EQ(run_short(a, {"--set", "duration_s=20"}).exit_code, 0);
  ASSERT_EQ(run_short(b, {"--set", "duration_s=20"}).exit_code, 0);
  for (const char* f : {"truth.csv", "nav.csv", "fix_pmf.csv", "fix_pf.csv", "fix_tercom.csv", "record.mcap"}) {
    EXPECT_TRUE(read_file(a / f) == read_file(b / f)) << f << " differs between two runs of the same seed";
  }
  auto ma = nlohmann::json::parse(read_file(a / "metrics.json"));
  auto mb = nlohmann::json::parse(read_file(b / "metrics.json"));
  ma["run"].erase("wall_s");
  ma["run"].erase("rtf");
  mb["run"].erase("wall_s");
  mb["run"].erase("rtf");
  EXPECT_EQ(ma, mb);
}

}  // namespace
}  // namespace terrlab::testing

/// The closed loop end to end (scenarios/default.yaml) through the real terrlab command and every component
/// process: vehicle_sim, sensor_sim, ins_bridge and one terrain_nav per estimator (issue 8 acceptance).
#include <gtest/gtest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "tests/integration/command.h"

namespace terrlab::testing {
namespace {

namespace fs = std::filesystem;

std::string closed_loop() { return std::string(TERRLAB_SOURCE_DIR) + "/scenarios/default.yaml"; }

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

TEST(ClosedLoop, TrnAidingBeatsOpenLoopFiveTimesAndKeepsTheTrackOnTheLines) {
  // The whole default scenario (15 minutes simulated), with PMF aiding and open loop.
  const auto aided = fresh_dir("aided");
  const auto open = fresh_dir("open");
  auto r = run({bin("terrlab"), "run", closed_loop(), "--out", aided.string(), "--set", "output.report=false"},
               std::chrono::seconds(400));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run({bin("terrlab"), "run", closed_loop(), "--out", open.string(), "--set", "output.report=false", "--set",
           "ins.aiding=[]"},
          std::chrono::seconds(400));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto ma = nlohmann::json::parse(read_file(aided / "metrics.json"));
  const auto mo = nlohmann::json::parse(read_file(open / "metrics.json"));
  const double aided_final = ma["ins"]["final_horizontal_error_m"].get<double>();
  const double open_final = mo["ins"]["final_horizontal_error_m"].get<double>();
  std::cout << "final INS error: aided " << aided_final << " m, open loop " << open_final << " m\n";
  EXPECT_LT(5.0 * aided_final, open_final);
  EXPECT_GT(ma["ins"]["final_fixes_accepted"].get<int>(), 10);
  EXPECT_EQ(mo["ins"]["final_fixes_accepted"].get<int>(), 0);
  // Steering on what the vehicle believes: the true track follows the survey lines only when aided.
  const double aided_xt = ma["components"]["vehicle_sim"]["vehicle"]["cross_track"]["rms_m"].get<double>();
  const double open_xt = mo["components"]["vehicle_sim"]["vehicle"]["cross_track"]["rms_m"].get<double>();
  std::cout << "cross-track rms of the true track: aided " << aided_xt << " m, open loop " << open_xt << " m\n";
  EXPECT_LT(aided_xt, 15.0);
  EXPECT_LT(aided_xt, open_xt);
}

}  // namespace
}  // namespace terrlab::testing

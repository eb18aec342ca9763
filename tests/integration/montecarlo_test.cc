/// terrlab montecarlo: parallel runs on separate DDS domains, one folder per seed, a campaign summary.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/integration/command.h"

namespace terrlab::testing {
namespace {

TEST(MonteCarlo, ThreeSeedsTwoAtATime) {
  const auto out = fresh_dir();
  const auto r = run({bin("terrlab"), "montecarlo", scenario("four_participants.yaml"), "--runs", "3", "--jobs", "2",
                      "--first-seed", "5", "--out", out.string(), "--set", "duration_s=2"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (int seed : {5, 6, 7}) EXPECT_TRUE(std::filesystem::exists(out / ("run-" + std::to_string(seed)) / "record.mcap"));
  const auto c = nlohmann::json::parse(read_file(out / "campaign.json"));
  EXPECT_EQ(c["runs"], 3);
  EXPECT_EQ(c["ok_runs"], 3);
  ASSERT_TRUE(c["navigators"].contains("ins"));
  EXPECT_EQ(c["navigators"]["ins"]["runs"], 3);
  EXPECT_EQ(c["navigators"]["ins"]["rms_horizontal_error_m"]["n"], 3);
  EXPECT_EQ(c["per_run"].size(), 3u);
  EXPECT_EQ(c["per_run"][0]["seed"], 5);
  // The campaign's wall-clock figures: two runs at a time, each on a CPU of its own.
  EXPECT_EQ(c["throughput"]["jobs"], 2);
  EXPECT_EQ(c["throughput"]["pinned"], true);
  EXPECT_GT(c["throughput"]["runs_per_hour"].get<double>(), 0);
  EXPECT_NE(read_file(out / "campaign.html").find("Monte Carlo campaign"), std::string::npos);
  // Different seeds, same scenario: each run's resolved scenario names its own seed.
  EXPECT_NE(read_file(out / "run-6" / "scenario.yaml").find("seed: 6"), std::string::npos);
  // The referee's ensemble over the seeds. This test participant's navigation is the truth with a zero
  // covariance: its NEES is undefined, so no epoch enters the ensemble and the shares say so (null).
  const auto& ins = c["navigators"]["ins"];
  EXPECT_EQ(ins["ensemble_runs"], 3);
  EXPECT_EQ(ins["ensemble_epochs"], 0) << ins.dump(2);
  EXPECT_TRUE(ins["ensemble_nees_within_95_pct"].is_null());
  EXPECT_TRUE(ins["ensemble_band_95"].is_array());
  EXPECT_TRUE(std::filesystem::exists(out / "ensemble_ins.csv"));
  // Summarised anew from the folder (and every run re-evaluated from its recording): the same bytes.
  const auto before = read_file(out / "campaign.json");
  const auto again = run({bin("terrlab"), "campaign", out.string(), "--evaluate"});
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(read_file(out / "campaign.json"), before);
}

}  // namespace
}  // namespace terrlab::testing

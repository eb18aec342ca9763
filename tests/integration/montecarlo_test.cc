/// terrlab montecarlo: parallel runs on separate DDS domains, one folder per seed, a campaign summary; shards
/// merged into the same campaign.
#include <gtest/gtest.h>

#include <fstream>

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

/// campaign.json without its wall-clock figures (the runs' real-time factors, the campaign's throughput).
nlohmann::json without_wall_clock(const std::filesystem::path& file) {
  auto c = nlohmann::json::parse(read_file(file));
  c.erase("rtf");
  c.erase("throughput");
  return c;
}

// A small closed-loop campaign (3 seeds of 40 s of the default loop: the PMF fixes, the ensemble has epochs) run
// whole and as 2 shards (seeds 1 and 3, seed 2), merged: the same campaign.
TEST(MonteCarlo, MergedShardsEqualTheWholeCampaign) {
  const std::string closed_loop = std::string(TERRLAB_SOURCE_DIR) + "/scenarios/default.yaml";
  const auto base = fresh_dir();
  const std::vector<std::string> common = {"--runs", "3", "--jobs", "2", "--set", "duration_s=40"};
  auto montecarlo = [&](const std::string& out, std::vector<std::string> extra) {
    std::vector<std::string> argv = {bin("terrlab"), "montecarlo", closed_loop, "--out", (base / out).string()};
    argv.insert(argv.end(), common.begin(), common.end());
    argv.insert(argv.end(), extra.begin(), extra.end());
    return run(argv);
  };
  const auto whole = montecarlo("whole", {});
  ASSERT_EQ(whole.exit_code, 0) << whole.output;
  const auto s1 = montecarlo("shard-1", {"--shard", "1/2"});
  ASSERT_EQ(s1.exit_code, 0) << s1.output;
  const auto s2 = montecarlo("shard-2", {"--shard", "2/2"});
  ASSERT_EQ(s2.exit_code, 0) << s2.output;
  EXPECT_TRUE(std::filesystem::exists(base / "shard-1" / "run-3" / "metrics.json"));
  EXPECT_FALSE(std::filesystem::exists(base / "shard-1" / "run-2"));
  EXPECT_FALSE(std::filesystem::exists(base / "shard-1" / "campaign.json"));  // a slice is no campaign
  const auto merged = run({bin("terrlab"), "montecarlo", "merge", (base / "shard-2").string(), (base / "shard-1").string(),
                           "--out", (base / "merged").string()});
  ASSERT_EQ(merged.exit_code, 0) << merged.output;
  const auto c = without_wall_clock(base / "whole" / "campaign.json");
  EXPECT_EQ(c["runs"], 3);
  ASSERT_TRUE(c["navigators"].contains("pmf"));
  EXPECT_GT(c["navigators"]["pmf"]["ensemble_epochs"].get<int>(), 0) << c["navigators"]["pmf"].dump(2);
  EXPECT_EQ(without_wall_clock(base / "merged" / "campaign.json"), c);
  for (const auto& entry : std::filesystem::directory_iterator(base / "whole")) {
    const auto name = entry.path().filename().string();
    if (name.rfind("ensemble_", 0) != 0) continue;
    EXPECT_EQ(read_file(base / "merged" / name), read_file(entry.path())) << name;
  }
  EXPECT_TRUE(std::filesystem::exists(base / "merged" / "campaign.html"));
  // Both carry their wall-clock figures: runs per hour of the campaign, of each shard.
  const auto t = nlohmann::json::parse(read_file(base / "whole" / "campaign.json"))["throughput"];
  EXPECT_GT(t["runs_per_hour"].get<double>(), 0);
  const auto tm = nlohmann::json::parse(read_file(base / "merged" / "campaign.json"))["throughput"];
  EXPECT_EQ(tm["shards"].size(), 2u);
}

// The merge refuses what is not one whole campaign, naming what is wrong (no runs needed: shard.json files).
TEST(MonteCarlo, MergeNamesMissingAndForeignShards) {
  const auto base = fresh_dir();
  auto shard = [&](const std::string& dir, int k, int n, const std::string& campaign) {
    std::filesystem::create_directories(base / dir);
    nlohmann::json j = {{"campaign", campaign}, {"shard", {k, n}}, {"seeds", nlohmann::json::array()},
                        {"throughput", {{"runs_per_hour", 1.0}}}};
    std::ofstream(base / dir / "shard.json") << j.dump();
  };
  shard("a", 1, 3, "c1");
  shard("b", 3, 3, "c1");
  shard("c", 2, 3, "c2");
  shard("d", 1, 3, "c1");
  auto merge = [&](std::vector<std::string> dirs) {
    std::vector<std::string> argv = {bin("terrlab"), "montecarlo", "merge"};
    for (const auto& d : dirs) argv.push_back((base / d).string());
    argv.insert(argv.end(), {"--out", (base / "out").string()});
    return run(argv);
  };
  auto r = merge({"a", "b"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("shards missing: 2/3"), std::string::npos) << r.output;
  r = merge({"a", "b", "c"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("is a shard of another campaign"), std::string::npos) << r.output;
  r = merge({"a", "d"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("shard 1 given twice"), std::string::npos) << r.output;
  r = run({bin("terrlab"), "montecarlo", scenario("four_participants.yaml"), "--runs", "2", "--shard", "3/2", "--out",
           (base / "x").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--shard 3/2: expected K/N with 1 <= K <= N"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace terrlab::testing

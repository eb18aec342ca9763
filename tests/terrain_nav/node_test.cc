/// The terrain_nav node end to end through the real terrlab command: one process per navigation
/// entry, fed by nav_feeder over DDS; the PositionFix stream (fix_<name>.csv, errors against the
/// recorded VehicleTruth), FilterSnapshots, and the node's counters.
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "tests/integration/command.h"

namespace {

using namespace terrlab::testing;

std::vector<std::vector<std::string>> read_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> row;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) row.push_back(cell);
    rows.push_back(row);
  }
  return rows;
}

TEST(TerrainNavNode, EstimatorsConvergeOverDds) {
  const auto out = fresh_dir();
  const std::string scenario = std::string(TERRLAB_SOURCE_DIR) + "/tests/terrain_nav/scenarios/node_pmf.yaml";
  const auto r = run({bin("terrlab"), "run", scenario, "--out", out.string()}, std::chrono::seconds(240));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const std::string name : {"pmf", "pf"}) {
    const auto rows = read_csv(out / ("fix_" + name + ".csv"));
    ASSERT_GT(rows.size(), 40U) << name;
    const auto& header = rows.front();
    const auto col = [&](const std::string& c) {
      return static_cast<std::size_t>(std::find(header.begin(), header.end(), c) - header.begin());
    };
    const auto& last = rows.back();
    ASSERT_LT(col("horizontal_error_m"), last.size()) << name;
    EXPECT_LT(std::stod(last[col("horizontal_error_m")]), 10.0) << name;
    EXPECT_EQ(last[col("status")], "converged") << name;
    const std::string metrics = read_file(out / "config" / ("nav_" + name + ".metrics.json"));
    EXPECT_NE(metrics.find("\"skipped_out_of_order\": 0"), std::string::npos) << metrics;
  }
  EXPECT_NE(read_file(out / "logs" / "nav_pmf.log").find("finished:"), std::string::npos);
}

}  // namespace

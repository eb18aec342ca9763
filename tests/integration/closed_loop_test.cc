/// The closed loop end to end (scenarios/default.yaml) through the real terrlab command and every component
/// process: vehicle_sim, sensor_sim, ins_bridge and one terrain_nav per estimator (issue 8 acceptance).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "tests/integration/command.h"

namespace terrlab::testing {
namespace {

namespace fs = std::filesystem;

std::string closed_loop() { return std::string(TERRLAB_SOURCE_DIR) + "/scenarios/default.yaml"; }

CommandResult run_short(const fs::path& out, std::vector<std::string> extra = {}) {
  std::vector<std::string> argv = {bin("terrlab"), "run", closed_loop(), "--out", out.string(), "--set", "duration_s=60",
                                   "--set", "output.report=false", "--set", "evaluation.burn_in_s=20"};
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
    for (const char* key : {"rms_horizontal_error_m", "cep50_m", "cep95_m", "final_horizontal_error_m", "nees_mean",
                            "rms_after_burn_in_m", "nees_over_999_pct"}) {
      ASSERT_TRUE(e[key].is_number()) << name << " " << key;
      EXPECT_TRUE(std::isfinite(e[key].get<double>())) << name << " " << key;
    }
  }
  for (const char* f : {"truth.csv", "nav.csv", "fix_pmf.csv", "record.mcap", "scenario.yaml"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  // Decimation per sensor (issue 15): the PMF and PF use multibeam beams, not only the DVL's.
  for (const char* name : {"pmf", "pf"}) {
    const auto& used = m["estimators"][name]["beams_used"];
    ASSERT_TRUE(used.is_object()) << name << ": " << used;
    EXPECT_GT(used.value("dvl", 0), 0) << name;
    EXPECT_GT(used.value("mbes", 0), 0) << name;
  }
}

TEST(ClosedLoop, SameSeedGivesIdenticalFiles) {
  const auto a = fresh_dir("a");
  const auto b = fresh_dir("b");
  // 80 s: TERCOM's batches span 90 m of track (60 s at 1.5 m/s), so its first fix is in.
  ASSERT_EQ(run_short(a, {"--set", "duration_s=80"}).exit_code, 0);
  ASSERT_EQ(run_short(b, {"--set", "duration_s=80"}).exit_code, 0);
  for (const char* f : {"truth.csv", "nav.csv", "fix_pmf.csv", "fix_pf.csv", "fix_tercom.csv", "record.mcap"}) {
    EXPECT_TRUE(fs::exists(a / f)) << f;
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

  // The referee (issue 13) on the same run. Its per-epoch shares, recomputed here from nav.csv and the
  // fix files with nothing but the files' own columns.
  const double burn_in_s = ma["run"]["evaluation"]["burn_in_s"].get<double>();
  EXPECT_EQ(burn_in_s, 300.0);
  auto after_burn_in = [&](const fs::path& csv) {
    struct Share {
      double over_999_pct = 0, rms_m = 0;
    } out;
    std::istringstream in(read_file(csv));
    std::string line;
    std::getline(in, line);
    std::vector<std::string> header;
    {
      std::istringstream h(line);
      for (std::string c; std::getline(h, c, ',');) header.push_back(c);
    }
    const auto col = [&](const char* name) { return std::find(header.begin(), header.end(), name) - header.begin(); };
    const auto c_t = col("t_s"), c_h = col("horizontal_error_m"), c_nees = col("nees");
    std::size_t n = 0, over = 0, rows = 0;
    double sq = 0;
    while (std::getline(in, line)) {
      std::vector<std::string> cells;
      std::istringstream l(line);
      for (std::string c; std::getline(l, c, ',');) cells.push_back(c);
      cells.resize(header.size());
      if (std::stod(cells[c_t]) < burn_in_s || cells[c_h].empty()) continue;
      ++rows;
      sq += std::pow(std::stod(cells[c_h]), 2);
      const double nees = std::stod(cells[c_nees]);
      if (!std::isfinite(nees)) continue;
      ++n;
      over += nees > 13.815510557964274 ? 1 : 0;
    }
    out.over_999_pct = 100.0 * static_cast<double>(over) / static_cast<double>(n);
    out.rms_m = std::sqrt(sq / static_cast<double>(rows));
    return out;
  };
  const auto ins = after_burn_in(aided / "nav.csv");
  std::cout << "INS NEES over 13.8 after the burn-in: " << ma["ins"]["nees_over_999_pct"] << " % (from nav.csv "
            << ins.over_999_pct << " %)\n";
  EXPECT_NEAR(ma["ins"]["nees_over_999_pct"].get<double>(), ins.over_999_pct, 1.0);
  // The INS fuses each piece of terrain information once (issue 14; before, double counting the recursive
  // PMF's posteriors put 80 % of its epochs over 13.8): no epoch over 13.8, no fix refused as invalid, and
  // its RMS after the burn-in close to the PMF's.
  EXPECT_LE(ma["ins"]["nees_over_999_pct"].get<double>(), 1.0);
  EXPECT_EQ(ma["ins"]["fixes_rejected_invalid"].get<int>(), 0);
  // The INS takes the PMF's posterior as its position (feedback): its RMS after the burn-in within 1.2x
  // the PMF's (issue 14; 0.97-1.02 over seeds 1-10, docs/PERFORMANCE.md, "The closed loop").
  EXPECT_LE(ma["ins"]["rms_after_burn_in_m"].get<double>(), 1.2 * ma["estimators"]["pmf"]["rms_after_burn_in_m"].get<double>());
  EXPECT_EQ(ma["estimators"]["pmf"]["kind"], "feedback");
  EXPECT_GT(ma["ins"]["fixes_accepted"].get<int>(), 100) << "a posterior taken at every update";
  EXPECT_EQ(ma["ins"]["fixes_rejected_gate"].get<int>(), 0) << "feedback is not gated";
  // TERCOM's RMS after the burn-in is its real RMS after 300 s, large errors included.
  const auto tercom = after_burn_in(aided / "fix_tercom.csv");
  std::cout << "TERCOM RMS after the burn-in: " << ma["estimators"]["tercom"]["rms_after_burn_in_m"] << " m\n";
  EXPECT_NEAR(ma["estimators"]["tercom"]["rms_after_burn_in_m"].get<double>(), tercom.rms_m, 1e-6 * tercom.rms_m);
  // The INS's bookkeeping accounts for every fix it was offered.
  const auto& b = ma["ins"];
  EXPECT_EQ(b["fixes_accepted"].get<int>(), b["final_fixes_accepted"].get<int>());
  EXPECT_EQ(b["fixes_rejected_gate"].get<int>() + b["fixes_rejected_invalid"].get<int>() +
                b["fixes_rejected_late"].get<int>() + b["fixes_rejected_no_filter"].get<int>(),
            b["final_fixes_rejected"].get<int>());
  ASSERT_TRUE(b["nis_mean_accepted"].is_number());
  std::cout << "INS: fixes accepted " << b["fixes_accepted"] << ", rejected by the gate " << b["fixes_rejected_gate"]
            << ", invalid " << b["fixes_rejected_invalid"] << ", late " << b["fixes_rejected_late"]
            << "; mean NIS of the accepted " << b["nis_mean_accepted"] << " (band " << b["nis_band_95"] << ")\n";
}

}  // namespace
}  // namespace terrlab::testing

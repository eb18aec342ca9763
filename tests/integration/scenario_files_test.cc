/// The shipped scenarios of issue 8 through the real terrlab command (shortened where the figure allows):
/// Monterey with PMF and PF at Anonsen et al.'s 10-15 m after the burn-in,
/// the navigation and pings of that run replayed into the estimators reproducing their fixes, the hard
/// cases without overconfident false fixes, TerrLab's basic simulator, and the trajectory-file simulator.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>

#include <nlohmann/json.hpp>

#include "tests/integration/command.h"

namespace terrlab::testing {
namespace {

namespace fs = std::filesystem;

std::string shipped(const std::string& name) { return std::string(TERRLAB_SOURCE_DIR) + "/scenarios/" + name; }

nlohmann::json run_scenario(const std::string& file, const fs::path& out, std::vector<std::string> sets = {},
                            bool report = false) {
  std::vector<std::string> argv = {bin("terrlab"), "run", shipped(file), "--out", out.string()};
  if (!report) sets.push_back("output.report=false");
  for (const auto& s : sets) {
    argv.push_back("--set");
    argv.push_back(s);
  }
  const auto r = run(argv, std::chrono::seconds(400));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  if (r.exit_code != 0) return {};
  return nlohmann::json::parse(read_file(out / "metrics.json"));
}

double number(const nlohmann::json& j, const char* key) {
  return j.contains(key) && j[key].is_number() ? j[key].get<double>() : std::nan("");
}

/// The rows of a CSV file whose first column (t_s) is at most t_max.
std::string rows_until(const fs::path& file, double t_max) {
  std::istringstream in(read_file(file));
  std::string line, out;
  std::getline(in, line);
  out = line + "\n";
  while (std::getline(in, line)) {
    if (std::stod(line.substr(0, line.find(','))) > t_max) break;
    out += line + "\n";
  }
  return out;
}

// One Monterey run serves the accuracy check and, as the recording, the replay check (ctest runs every
// test in its own process, so they are one test).
TEST(Monterey, PmfAndPfReachAnonsensAccuracyAfterBurnInAndTheirReplayReproducesThem) {
  const auto mont = fresh_dir("monterey");
  const auto metrics = run_scenario("monterey_dvl.yaml", mont);
  ASSERT_TRUE(metrics.contains("estimators")) << metrics.dump(2);
  for (const char* name : {"pmf", "pf"}) {
    const auto& e = metrics["estimators"][name];
    const double rms = number(e, "rms_after_burn_in_m");
    std::printf("[ monterey ] %s: RMS after the 300 s burn-in %.2f m (Anonsen et al.: 10-15 m at 10 m DTM "
                "resolution), NEES mean %.2f, over 13.8 in %.1f %% of the epochs, convergence %s s, %d fixes\n",
                name, rms, number(e, "nees_mean"), number(e, "nees_over_999_pct"), e["convergence_time_s"].dump().c_str(),
                e["fixes"].get<int>());
    // Accuracy at Anonsen et al.'s level. Their consistency is the referee's business (campaigns over seeds,
    // docs/PERFORMANCE.md): today the PMF claims too little on Monterey (issue 15).
    EXPECT_LT(rms, 15.0) << name;
    EXPECT_GT(e["epochs_after_burn_in"].get<int>(), 100) << name;
  }

  ASSERT_TRUE(fs::exists(mont / "record.mcap"));
  const auto out = fresh_dir("replay");
  const auto m = run_scenario("replay_real_nav.yaml", out,
                              {"replay.recording=" + (mont / "record.mcap").string(), "duration_s=300"});
  ASSERT_TRUE(m.contains("estimators")) << m.dump(2);
  // Nothing was simulated: the recorded navigation and truth come back unchanged...
  EXPECT_EQ(rows_until(out / "nav.csv", 299.0), rows_until(mont / "nav.csv", 299.0));
  EXPECT_EQ(rows_until(out / "truth.csv", 299.0), rows_until(mont / "truth.csv", 299.0));
  // ...and the same estimators on the same samples give the same fixes, to the byte.
  for (const char* name : {"pmf", "pf"}) {
    EXPECT_EQ(rows_until(out / (std::string("fix_") + name + ".csv"), 299.0),
              rows_until(mont / (std::string("fix_") + name + ".csv"), 299.0))
        << name;
  }
  EXPECT_GT(m["estimators"]["pmf_adaptive"]["fixes"].get<int>(), 10);
}

TEST(HardCases, FlatPlainAndSelfSimilarTerrainGiveNoOverconfidentFalseFixes) {
  for (const char* file : {"flat_plain.yaml", "self_similar.yaml"}) {
    const auto m = run_scenario(file, fresh_dir(file), {"duration_s=300", "evaluation.burn_in_s=100"});
    ASSERT_TRUE(m.contains("estimators")) << file;
    for (const auto& [name, e] : m["estimators"].items()) {
      std::printf("[ %s ] %s: RMS after burn-in %.1f m, NEES mean %.2f, over 13.8 in %.2f %% of %d epochs, "
                  "%d divergence events\n",
                  file, name.c_str(), number(e, "rms_after_burn_in_m"), number(e, "nees_mean"),
                  number(e, "nees_over_999_pct"), e["epochs_after_burn_in"].get<int>(), e["divergence_events"].get<int>());
    }
    for (const char* name : {"pmf", "pf"}) {
      const auto& e = m["estimators"][name];
      EXPECT_GT(e["fixes"].get<int>(), 10) << file << " " << name;
      // Where no fix is possible an honest filter keeps its covariance wide: no epoch far out of its claim.
      EXPECT_LE(number(e, "nees_over_999_pct"), 1.0) << file << " " << name;
      EXPECT_EQ(e["divergence_events"].get<int>(), 0) << file << " " << name << ": claimed convergence while > 5 sigma off";
    }
  }
}

TEST(BasicSimulator, StraightLineWithBiasNavigationOverARealDtm) {
  const auto out = fresh_dir();
  const auto m = run_scenario("basic_straight_line.yaml", out);
  ASSERT_TRUE(m.contains("ins")) << m.dump(2);
  // Open loop with fixed heading/surge biases: the navigation error grows along the line...
  const double ins_final = number(m["ins"], "final_horizontal_error_m");
  EXPECT_GT(ins_final, 5.0);
  EXPECT_EQ(m["ins"]["final_fixes_accepted"].get<int>(), 0) << "basic simulator: no aiding";
  // ...and the terrain navigation over the canyon finds the vehicle better than it.
  for (const char* name : {"pmf", "pf"}) {
    const auto& e = m["estimators"][name];
    std::printf("[ basic ] %s: final %.1f m (navigation %.1f m), RMS %.1f m\n", name, number(e, "final_horizontal_error_m"),
                ins_final, number(e, "rms_horizontal_error_m"));
    EXPECT_LT(number(e, "final_horizontal_error_m"), ins_final) << name;
  }
}

TEST(TrajectorySimulator, TruthFollowsTheFilesAndTheFiltersFindTheTranslation) {
  const auto out = fresh_dir();
  const auto m = run_scenario("real_trajectory.yaml", out, {"duration_s=300"});
  ASSERT_TRUE(m.contains("ins")) << m.dump(2);
  // The navigation is the truth moved by (35, -25) m: 43.0 m off all along, never aided.
  EXPECT_NEAR(number(m["ins"], "rms_horizontal_error_m"), std::hypot(35.0, -25.0), 0.01);
  EXPECT_NEAR(number(m["ins"], "final_horizontal_error_m"), std::hypot(35.0, -25.0), 0.01);
  for (const char* name : {"pmf", "pf"}) {
    const auto& e = m["estimators"][name];
    EXPECT_LT(number(e, "final_horizontal_error_m"), 20.0) << name << ": " << e.dump();
  }
  // The truth at a position record's time is that record (the file's clock starts at 43200 s, the attitude
  // file's 30 ms later, which is simulation time 0: the record of 43210 s is at t = 9.97 s).
  std::istringstream truth(read_file(out / "truth.csv"));
  std::string line;
  bool found = false;
  while (std::getline(truth, line)) {
    if (line.rfind("9.970000000,", 0) == 0) {
      double t, lat, lon, depth;
      ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf", &t, &lat, &lon, &depth), 4);
      std::istringstream pos(read_file(shipped("data/real_trajectory/position.csv")));
      std::string p;
      while (std::getline(pos, p)) {
        if (p.rfind("43210.000,", 0) != 0) continue;
        double pt, plat, plon, pdepth;
        ASSERT_EQ(std::sscanf(p.c_str(), "%lf,%lf,%lf,%lf", &pt, &plat, &plon, &pdepth), 4);
        EXPECT_NEAR(lat, plat, 1e-8);
        EXPECT_NEAR(lon, plon, 1e-8);
        EXPECT_NEAR(depth, pdepth, 1e-6);
        found = true;
      }
    }
  }
  EXPECT_TRUE(found) << "no truth sample at t = 9.97 s";
}

}  // namespace
}  // namespace terrlab::testing

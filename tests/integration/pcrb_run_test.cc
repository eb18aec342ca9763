/// The PCRB in a real run (issue 13): the default closed loop for 400 s (past the 300 s burn-in) gives the
/// PMF a finite bound and efficiency, pcrb_<estimator>.csv beside the fixes, and `terrlab evaluate` on the
/// same folder recomputes the same bytes.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include <nlohmann/json.hpp>

#include "tests/integration/command.h"

namespace terrlab::testing {
namespace {

namespace fs = std::filesystem;

TEST(PcrbRun, DefaultRunHasAFiniteBoundForThePmf) {
  const auto out = fresh_dir();
  auto r = run({bin("terrlab"), "run", std::string(TERRLAB_SOURCE_DIR) + "/scenarios/default.yaml", "--out", out.string(),
                "--set", "duration_s=400", "--set", "output.report=false"},
               std::chrono::seconds(300));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto m = nlohmann::json::parse(read_file(out / "metrics.json"));
  const auto& pmf = m["estimators"]["pmf"];
  ASSERT_TRUE(pmf["pcrb_rms_m"].is_number()) << pmf.dump(2);
  ASSERT_TRUE(pmf["efficiency"].is_number()) << pmf.dump(2);
  const double pcrb = pmf["pcrb_rms_m"].get<double>();
  EXPECT_TRUE(std::isfinite(pcrb) && pcrb > 0.0) << pcrb;
  EXPECT_TRUE(std::isfinite(pmf["efficiency"].get<double>()));
  for (const auto& [name, e] : m["estimators"].items()) {
    std::cout << name << ": pcrb_rms_m " << e["pcrb_rms_m"] << ", efficiency " << e["efficiency"] << "\n";
  }
  ASSERT_TRUE(fs::exists(out / "pcrb_pmf.csv"));
  const std::string csv = read_file(out / "pcrb_pmf.csv");
  EXPECT_EQ(csv.rfind("t_s,pcrb_nn_m2,pcrb_ne_m2,pcrb_ee_m2,pcrb_sigma_m,beams,nis_at_truth,nis_dof\n", 0), 0U);
  // The measurement model at the truth: on the default loop each beam's claimed variance is within a few
  // tens of per cent of what its residuals show (0.96-1.18 over 10 seeds); a model off by a factor of two
  // in variance fails.
  const auto& cal = pmf["measurement_at_truth"];
  ASSERT_TRUE(cal["nis_per_dof"].is_number()) << pmf.dump(2);
  EXPECT_GT(cal["nis_per_dof"].get<double>(), 0.7) << cal.dump();
  EXPECT_LT(cal["nis_per_dof"].get<double>(), 1.5) << cal.dump();
  EXPECT_GT(cal["beams"].get<int>(), 50) << cal.dump();

  r = run({bin("terrlab"), "evaluate", out.string()}, std::chrono::seconds(120));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(read_file(out / "pcrb_pmf.csv") == csv) << "pcrb_pmf.csv differs when evaluated again";
  const auto again = nlohmann::json::parse(read_file(out / "metrics.json"));
  EXPECT_EQ(again["estimators"], m["estimators"]);
}

}  // namespace
}  // namespace terrlab::testing

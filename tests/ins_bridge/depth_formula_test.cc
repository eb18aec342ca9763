/// Pressure to depth: UNESCO 1983 (Fofonoff & Millard) and Saunders 1981 against their check values;
/// the inverse used to simulate the sensor; the `terrlab depth` entry point.
#include <gtest/gtest.h>

#include <CLI/CLI.hpp>

#include "common/core/rotations.h"
#include "scenarios/runner/commands/depth_command.h"
#include "ins_bridge/depth_formula.h"

namespace terrlab::ins {
namespace {

TEST(DepthFormula, Unesco1983CheckValue) {
  // Fofonoff & Millard 1983, p. 28: 10000 dbar at 30° → 9712.653 m.
  EXPECT_NEAR(unesco1983_depth(10000.0, deg_to_rad(30.0)), 9712.653, 0.0005);
}

TEST(DepthFormula, Saunders1981CheckValue) {
  // Millard's p80 check value: 7321.45 m at 30° ↔ 7500.004 dbar.
  EXPECT_NEAR(saunders1981_depth(7500.004, deg_to_rad(30.0)), 7321.45, 0.005);
  EXPECT_NEAR(depth_to_pressure(7321.45, deg_to_rad(30.0), DepthFormula::kSaunders1981), 7500.004, 0.005);
}

TEST(DepthFormula, FormulasAgreeWithinTheirKnownDifference) {
  // Saunders' quadratic stays within ~0.1 % of UNESCO 1983 over the ocean's depths.
  for (double p : {10.0, 100.0, 1000.0, 5000.0, 10000.0}) {
    for (double lat : {0.0, 30.0, 60.0, 90.0}) {
      const double u = unesco1983_depth(p, deg_to_rad(lat));
      const double s = saunders1981_depth(p, deg_to_rad(lat));
      EXPECT_NEAR(s, u, 1e-3 * u + 0.01) << p << " dbar at " << lat;
    }
  }
}

TEST(DepthFormula, InverseRoundTripsForBothFormulas) {
  for (auto f : {DepthFormula::kUnesco1983, DepthFormula::kSaunders1981}) {
    for (double d : {0.0, 0.5, 80.0, 1234.5, 6000.0, 10900.0}) {
      const double p = depth_to_pressure(d, deg_to_rad(47.0), f);
      EXPECT_NEAR(pressure_to_depth(p, deg_to_rad(47.0), f), d, 1e-6) << to_string(f);
    }
  }
  EXPECT_NEAR(depth_per_dbar(100.0, deg_to_rad(45.0), DepthFormula::kUnesco1983), 0.9914, 0.0005);
}

TEST(DepthFormula, Names) {
  EXPECT_EQ(parse_depth_formula("unesco1983"), DepthFormula::kUnesco1983);
  EXPECT_EQ(parse_depth_formula("saunders1981"), DepthFormula::kSaunders1981);
  EXPECT_FALSE(parse_depth_formula("leroy"));
}

int run_cli(std::vector<std::string> args, std::string& out, std::string& err) {
  CLI::App app{"t"};
  int exit_code = -1;
  add_depth_command(app, exit_code);
  args.insert(args.begin(), "terrlab");
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::ParseError& e) {
    exit_code = 100 + app.exit(e);
  }
  out = ::testing::internal::GetCapturedStdout();
  err = ::testing::internal::GetCapturedStderr();
  return exit_code;
}

TEST(DepthCommand, PrintsTheDepthInMetres) {
  std::string out, err;
  EXPECT_EQ(run_cli({"depth", "--pressure-dbar", "10000", "--lat", "30"}, out, err), 0);
  EXPECT_EQ(out, "9712.653\n");
  EXPECT_EQ(run_cli({"depth", "--pressure-dbar", "7500.004", "--lat", "30", "--formula", "saunders1981"}, out, err), 0);
  EXPECT_EQ(out, "7321.448\n");  // 7321.45 to the check value's 2 decimals
}

TEST(DepthCommand, BadArgumentsGiveOneErrorLine) {
  std::string out, err;
  EXPECT_EQ(run_cli({"depth", "--pressure-dbar", "100", "--lat", "30", "--formula", "leroy"}, out, err), 2);
  EXPECT_NE(err.find("--formula must be unesco1983 or saunders1981, got 'leroy'"), std::string::npos) << err;
  EXPECT_EQ(run_cli({"depth", "--pressure-dbar", "100", "--lat", "91"}, out, err), 2);
  EXPECT_NE(err.find("--lat must be in [-90, 90]"), std::string::npos) << err;
  EXPECT_EQ(run_cli({"depth", "--pressure-dbar", "-5", "--lat", "10"}, out, err), 2);
  EXPECT_NE(err.find("--pressure-dbar must be in [0, 12000]"), std::string::npos) << err;
  EXPECT_EQ(run_depth_command(10000, 30, "unesco1983"), 0);
}

}  // namespace
}  // namespace terrlab::ins

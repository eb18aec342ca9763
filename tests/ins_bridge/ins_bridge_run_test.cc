/// ins_bridge through the real `terrlab run`: started by the generic `participants:` list beside a test
/// truth publisher (VehicleTruth at 100 Hz, delayed TRN-like fixes, one far-off fix), the recorded
/// NavSolution checked: rate and stamps, error against the truth, fixes accepted and rejected, open
/// loop, the external CSV bridge, a bad `ins:` key, and byte-identical reruns.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>

#include "common/core/wgs84.h"
#include "common/dds/endpoints.h"
#include "common/dds/topics.h"
#include "tests/integration/command.h"
#include "tests/integration/mcap_check.h"
#include "terrlab_msgs/nav_solution.h"
#include "terrlab_msgs/vehicle_truth.h"

namespace terrlab::testing {
namespace {

namespace fs = std::filesystem;

std::string ins_scenario() { return std::string(TERRLAB_SOURCE_DIR) + "/tests/ins_bridge/scenarios/ins_closed_loop.yaml"; }

CommandResult run_ins(const fs::path& out, std::vector<std::string> sets = {}) {
  std::vector<std::string> argv = {bin("terrlab"), "run", ins_scenario(), "--out", out.string()};
  for (const auto& s : sets) {
    argv.push_back("--set");
    argv.push_back(s);
  }
  return run(argv, std::chrono::seconds(200));
}

template <class T>
std::vector<T> decode(const McapContent& c, const std::string& topic) {
  std::vector<T> out;
  const auto& info = dds::topic_info(topic);
  for (const auto& p : c.payloads(topic)) {
    out.push_back(*std::static_pointer_cast<T>(
        dds::deserialize(info, reinterpret_cast<const std::byte*>(p.data()), p.size())));
  }
  return out;
}

TEST(InsBridgeRun, ClosedLoopWithDelayedFixesAndTheGate) {
  const auto out = fresh_dir();
  const auto r = run_ins(out);
  ASSERT_EQ(r.exit_code, 0) << r.output << read_file(out / "logs" / "ins.log");
  const auto c = parse_mcap(read_file(out / "record.mcap"));
  const auto nav = decode<msg::NavSolution>(c, "NavSolution");
  const auto truth = decode<msg::VehicleTruth>(c, "VehicleTruth");
  // 10 Hz, stamped 0.1, 0.2, ..., 60.0 s (each step's tick, extrapolated from the truth of the step before).
  ASSERT_EQ(nav.size(), 600u);
  std::map<int64_t, const msg::VehicleTruth*> by_stamp;
  for (const auto& t : truth) by_stamp[t.header().stamp_ns()] = &t;
  double worst_after_first_fix = 0;
  for (std::size_t i = 0; i < nav.size(); ++i) {
    const auto& n = nav[i];
    EXPECT_EQ(n.header().stamp_ns(), static_cast<int64_t>(i + 1) * 100'000'000);
    EXPECT_EQ(n.header().source(), "ins");
    const auto* t = by_stamp.at(n.header().stamp_ns());
    const auto d = geo::displacement({t->lat_rad(), t->lon_rad()}, {n.lat_rad(), n.lon_rad()});
    const double err = std::hypot(d.north_m, d.east_m);
    if (n.header().stamp_ns() >= 6'000'000'000) worst_after_first_fix = std::max(worst_after_first_fix, err);
    EXPECT_NEAR(n.depth_m(), t->depth_m(), 0.5);
    EXPECT_GT(n.north_std_m(), 0.0);
    EXPECT_DOUBLE_EQ(n.cov_NE_m2()[0], n.north_std_m() * n.north_std_m());
  }
  std::cout << "closed loop: worst horizontal error after the first fix " << worst_after_first_fix
            << " m; final std N " << nav.back().north_std_m() << " m; fixes accepted "
            << nav.back().fixes_accepted() << ", rejected " << nav.back().fixes_rejected() << "\n";
  EXPECT_LT(worst_after_first_fix, 8.0);
  EXPECT_LT(nav.back().north_std_m(), 4.0);
  // Fixes at 5.01, 10.01, ..., 55.01 s accepted; the one 1 km off at 30.01 s rejected by the gate.
  EXPECT_EQ(nav.back().fixes_accepted(), 11u);
  EXPECT_EQ(nav.back().fixes_rejected(), 1u);
  EXPECT_EQ(nav[48].fixes_accepted(), 0u);   // 4.9 s: before the first fix
  EXPECT_EQ(nav[51].fixes_accepted(), 1u);   // 5.2 s: the fix of 5.01 s fused at step 5.2 (INS at 5.1 s)
}

TEST(InsBridgeRun, OpenLoopAndReruns) {
  const auto a = fresh_dir("a"), b = fresh_dir("b"), open = fresh_dir("open");
  ASSERT_EQ(run_ins(a, {"duration_s=20"}).exit_code, 0);
  ASSERT_EQ(run_ins(b, {"duration_s=20"}).exit_code, 0);
  const auto ca = parse_mcap(read_file(a / "record.mcap"));
  const auto cb = parse_mcap(read_file(b / "record.mcap"));
  EXPECT_TRUE(ca.payloads("NavSolution") == cb.payloads("NavSolution")) << "same seed, different NavSolution";
  const auto r = run_ins(open, {"duration_s=20", "participants.1.config.ins.aiding=[]"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto nav = decode<msg::NavSolution>(parse_mcap(read_file(open / "record.mcap")), "NavSolution");
  ASSERT_EQ(nav.size(), 200u);
  EXPECT_EQ(nav.back().fixes_accepted(), 0u);
  EXPECT_EQ(nav.back().fixes_rejected(), 0u);
  EXPECT_GT(nav.back().north_std_m(), 10.0);  // the initial 20 m, never corrected
}

TEST(InsBridgeRun, BiasModelClosedLoop) {
  const auto out = fresh_dir();
  const auto r = run_ins(out, {"duration_s=20", "participants.1.config.ins={model: bias, aiding: [pmf]}"});
  ASSERT_EQ(r.exit_code, 0) << r.output << read_file(out / "logs" / "ins.log");
  const auto c = parse_mcap(read_file(out / "record.mcap"));
  const auto nav = decode<msg::NavSolution>(c, "NavSolution");
  ASSERT_EQ(nav.size(), 200u);
  EXPECT_EQ(nav.back().fixes_accepted(), 3u);  // 5.01, 10.01, 15.01 s
  const auto truth = decode<msg::VehicleTruth>(c, "VehicleTruth");
  const auto* at = &truth.front();
  for (const auto& t : truth) {
    if (t.header().stamp_ns() == nav.back().header().stamp_ns()) at = &t;
  }
  ASSERT_EQ(at->header().stamp_ns(), nav.back().header().stamp_ns());
  EXPECT_NEAR(nav.back().depth_m(), at->depth_m() + 0.2, 0.02);  // the default depth bias (0.1 s extrapolated)
}

TEST(InsBridgeRun, ExternalCsvIsPublishedInLockstep) {
  const auto out = fresh_dir();
  const fs::path csv = out / "nav_in.csv";
  {
    std::ofstream f(csv);
    f.precision(12);
    f << "# a real system's log\n"
         "time_s,lat_deg,lon_deg,depth_m,roll_deg,pitch_deg,heading_deg,north_std_m,east_std_m,depth_std_m,"
         "roll_std_deg,pitch_std_deg,heading_std_deg,cov_ne_m2\n";
    for (int i = 0; i <= 50; ++i) {
      f << i * 0.2 << ",36.8," << -121.9 + i * 1e-6 << ",50,0,0,45,2,3,0.1,0.1,0.1,0.5,0.25\n";
    }
  }
  const auto r = run_ins(out, {"duration_s=5", "participants.1.config.ins={model: external, external: {csv: " + csv.string() + "}}"});
  ASSERT_EQ(r.exit_code, 0) << r.output << read_file(out / "logs" / "ins.log");
  const auto nav = decode<msg::NavSolution>(parse_mcap(read_file(out / "record.mcap")), "NavSolution");
  ASSERT_EQ(nav.size(), 26u);  // rows 0, 0.2, ..., 5.0 s, each at its step
  EXPECT_EQ(nav[5].header().stamp_ns(), 1'000'000'000);
  EXPECT_NEAR(nav[5].lon_rad(), (-121.9 + 5e-6) * M_PI / 180, 1e-15);
  EXPECT_DOUBLE_EQ(nav[5].cov_NE_m2()[1], 0.25);
  EXPECT_DOUBLE_EQ(nav[5].east_std_m(), 3.0);
}

TEST(InsBridgeRun, BadInsKeyFailsTheRunNamingKeyAndLine) {
  const auto out = fresh_dir();
  const auto r = run_ins(out, {"duration_s=2", "participants.1.config.ins.imu.gyro_bias_deg_per_h=-3"});
  EXPECT_NE(r.exit_code, 0);
  const std::string log = read_file(out / "logs" / "ins.log");
  EXPECT_NE(log.find("key 'ins.imu.gyro_bias_deg_per_h': must be in [0, 36000]"), std::string::npos) << log << r.output;
}

TEST(InsBridgeRun, BadExternalCsvFailsNamingTheLine) {
  const auto out = fresh_dir();
  const fs::path csv = out / "bad.csv";
  {
    std::ofstream f(csv);
    f << "time_s,lat_deg,lon_deg,depth_m,roll_deg,pitch_deg,heading_deg,north_std_m,east_std_m,depth_std_m,"
         "roll_std_deg,pitch_std_deg,heading_std_deg\n0,1,2,3,0,0,0,1,1,1,1,1,1\n0,1,2,3,0,0,0,1,1,1,1,1,1\n";
  }
  const auto r = run_ins(out, {"duration_s=2", "participants.1.config.ins={model: external, external: {csv: " + csv.string() + "}}"});
  EXPECT_NE(r.exit_code, 0);
  const std::string log = read_file(out / "logs" / "ins.log");
  EXPECT_NE(log.find("bad.csv:3: time_s 0 is not after 0 (line 2): time must increase"), std::string::npos) << log;
}

TEST(TerrlabDepth, PrintsTheDepthThroughTheRealCommand) {
  auto r = run({bin("terrlab"), "depth", "--pressure-dbar", "10000", "--lat", "30"});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("9712.653"), std::string::npos) << r.output;
  r = run({bin("terrlab"), "depth", "--pressure-dbar", "7500.004", "--lat", "30", "--formula", "saunders1981"});
  EXPECT_NE(r.output.find("7321.448"), std::string::npos) << r.output;
  r = run({bin("terrlab"), "depth", "--pressure-dbar", "100", "--lat", "30", "--formula", "leroy"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--formula must be unesco1983 or saunders1981"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace terrlab::testing

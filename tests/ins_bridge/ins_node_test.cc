/// The node's step logic without DDS: which samples go in, which NavSolution samples come out at each
/// lockstep step, the `ins.aiding` filter, the external log replayed step by step, the message mapping.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "common/dds/step_context.h"
#include "common/core/rotations.h"
#include "common/core/wgs84.h"
#include "common/node/truth_message.h"
#include "ins_bridge/node/ins_adapter.h"
#include "ins_bridge/node/ins_node.h"
#include "tests/ins_bridge/trajectory.h"

namespace terrlab::ins {
namespace {

msg::PositionFix fix_msg(const TruthSample& t, const std::string& estimator, double north_m) {
  msg::PositionFix f;
  f.header().stamp_ns(t.stamp.count());
  f.estimator(estimator);
  const auto p = geo::offset({t.lat_rad, t.lon_rad}, north_m, 0.0, -t.depth_m);
  f.lat_rad(p.lat_rad);
  f.lon_rad(p.lon_rad);
  f.cov_NED_m2({4, 0, 0, 0, 4, 0, 0, 0, 1});
  f.status(msg::FixStatus::CONVERGED);
  return f;
}

dds::StepContext step_of(std::uint64_t k) { return dds::uniform_step(k, std::chrono::milliseconds(100)); }

testing::Motion cruise(double) {
  testing::Motion m;
  m.speed_mps = 1.5;
  m.heading_rad = 1.0;
  return m;
}

TEST(InsNode, PublishesEachStepsTicksAndFusesOnlyTheAidingEstimators) {
  InsConfig cfg;
  cfg.aiding = {"pmf"};
  cfg.rate_hz = 20;
  InsNode node(cfg, 1);
  const auto truth = testing::make_trajectory(cruise, deg_to_rad(10), deg_to_rad(20), 30, 3.0, 100, 1);
  std::size_t next = 0;
  std::vector<msg::VehicleTruth> produced;  // what the truth writer wrote at the previous step
  for (std::uint64_t k = 0; k <= 30; ++k) {
    const auto ctx = step_of(k);
    std::vector<msg::PositionFix> fixes;
    if (k == 15) {  // one fix each from pmf and tercom, stamped 1.3 s (in the past for the INS)
      fixes.push_back(fix_msg(truth[130], "pmf", 0.0));
      fixes.push_back(fix_msg(truth[130], "tercom", 0.0));
      fixes.push_back(fix_msg(truth[131], "pmf", 0.0));
      fixes.back().status(msg::FixStatus::DIVERGED);
    }
    const auto out = node.step(ctx, produced, fixes);
    if (k == 0) {
      EXPECT_TRUE(out.empty());
    } else {
      ASSERT_EQ(out.size(), 2u) << "20 Hz, 0.1 s steps";
      EXPECT_EQ(out[0].header().stamp_ns(), ctx.t_prev.count() + 50'000'000);
      EXPECT_EQ(out[1].header().stamp_ns(), ctx.t.count());
      EXPECT_EQ(out[1].fixes_accepted(), k >= 15 ? 1u : 0u);
      EXPECT_EQ(out[1].fixes_rejected(), 0u);
    }
    produced.clear();
    while (next < truth.size() && truth[next].stamp <= ctx.t) produced.push_back(node::to_vehicle_truth(truth[next++]));
  }
  // The bookkeeping: the pmf fix accepted, the DIVERGED one ignored (never offered), tercom's not aiding.
  EXPECT_EQ(node.fix_counts().accepted, 1u);
  EXPECT_EQ(node.fixes_ignored_status(), 1u);
  const auto j = fix_metrics_json(node.fix_counts(), node.fixes_ignored_status());
  EXPECT_EQ(j["ins_bridge"]["fixes_accepted"], 1);
  EXPECT_EQ(j["ins_bridge"]["fixes_ignored_status"], 1);
  EXPECT_EQ(j["ins_bridge"]["fixes_rejected_gate"], 0);
  EXPECT_GT(j["ins_bridge"]["nis_sum_accepted"].get<double>(), 0.0);
}

TEST(InsNode, ExternalLogRowsArePublishedAtTheirSteps) {
  const auto dir = std::filesystem::temp_directory_path() / "ins_node_test";
  std::filesystem::create_directories(dir);
  const auto csv = dir / "nav.csv";
  {
    std::ofstream f(csv);
    f << "time_s,lat_deg,lon_deg,depth_m,roll_deg,pitch_deg,heading_deg,north_std_m,east_std_m,depth_std_m,"
         "roll_std_deg,pitch_std_deg,heading_std_deg\n";
    for (const char* t : {"0", "0.05", "0.1", "0.25", "0.3"}) f << t << ",1,2,3,0,0,10,1,2,0.1,0.1,0.1,0.1\n";
  }
  InsConfig cfg;
  cfg.model = InsModelKind::kExternal;
  cfg.external_csv = csv;
  InsNode node(cfg, 1);
  EXPECT_EQ(node.step(step_of(0), {}, {}).size(), 1u);  // t <= 0
  EXPECT_EQ(node.step(step_of(1), {}, {}).size(), 2u);  // (0, 0.1]
  EXPECT_EQ(node.step(step_of(2), {}, {}).size(), 0u);
  const auto out = node.step(step_of(3), {}, {});       // (0.2, 0.3]
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].header().stamp_ns(), 250'000'000);
  EXPECT_DOUBLE_EQ(out[0].heading_rad(), deg_to_rad(10));
  EXPECT_DOUBLE_EQ(out[0].cov_NE_m2()[3], 4.0);
  cfg.external_csv = dir / "missing.csv";
  EXPECT_THROW(InsNode(cfg, 1), std::runtime_error);
}

TEST(InsNode, MessageMapping) {
  msg::PositionFix f;
  f.header().stamp_ns(123);
  f.estimator("pmf");
  f.cov_NED_m2({1, 2, 3, 2, 5, 6, 3, 6, 9});
  const PositionFixSample s = to_fix_sample(f);
  EXPECT_EQ(s.t.count(), 123);
  EXPECT_EQ(s.cov_NED_m2(0, 1), 2.0);
  EXPECT_EQ(s.cov_NED_m2(2, 1), 6.0);
  NavOutput o;
  o.t = SimTime(5);
  o.cov_NE_m2 << 4, 1, 1, 9;
  o.v_N_mps = Eigen::Vector3d(1, 2, 3);
  o.fixes_accepted = 7;
  const msg::NavSolution n = to_nav_solution(o);
  EXPECT_EQ(n.cov_NE_m2()[1], 1.0);
  EXPECT_EQ(n.cov_NE_m2()[3], 9.0);
  EXPECT_EQ(n.v_N_mps().z(), 3.0);
  EXPECT_EQ(n.fixes_accepted(), 7u);
}

TEST(InsAdapter, ReadsItsFileResolvesTheLogBesideItAndWritesWhatTheNodeComputes) {
  const auto dir = std::filesystem::temp_directory_path() / "ins_adapter_test";
  std::filesystem::create_directories(dir / "logs");
  {
    std::ofstream f(dir / "logs" / "nav.csv");
    f << "time_s,lat_deg,lon_deg,depth_m,roll_deg,pitch_deg,heading_deg,north_std_m,east_std_m,depth_std_m,"
         "roll_std_deg,pitch_std_deg,heading_std_deg\n";
    for (const char* t : {"0", "0.05", "0.1"}) f << t << ",1,2,3,0,0,10,1,2,0.1,0.1,0.1,0.1\n";
  }
  std::ofstream(dir / "ins_bridge.yaml") << "scenario: {name: t, seed: 3, duration_s: 1, step_s: 0.1}\n"
                                            "ins: {model: external, external: {csv: logs/nav.csv}}\n";
  node::NodeFile file(dir / "ins_bridge.yaml");
  InsAdapter::Config config = InsAdapter::read_config(file);
  EXPECT_NO_THROW(file.finish());
  EXPECT_EQ(config.seed, 3u);
  EXPECT_EQ(config.ins.external_csv, dir / "logs" / "nav.csv");  // relative to the file's folder
  InsAdapter adapter(config, "ins_bridge");
  InsAdapter::Outputs out;
  adapter.step(step_of(0), InsAdapter::Inputs(), out);
  EXPECT_EQ(out.get<msg::NavSolution>().size(), 1u);
  out.clear();
  adapter.step(step_of(1), InsAdapter::Inputs(), out);
  ASSERT_EQ(out.get<msg::NavSolution>().size(), 2u);
  EXPECT_EQ(out.get<msg::NavSolution>()[1].header().stamp_ns(), 100'000'000);
  const auto metrics = adapter.finish();
  EXPECT_EQ(metrics["ins_bridge"]["fixes_accepted"], 0);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace terrlab::ins

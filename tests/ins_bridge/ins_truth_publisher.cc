/// A test-only lockstep participant for the ins_bridge integration test (not shipped): it publishes a
/// consistent VehicleTruth at 100 Hz from the kinematic trajectory of tests/ins_bridge/trajectory.h (an
/// S-turn at 50 m depth, 1.5 m/s) and, optionally, PositionFix samples made from the truth: at
/// n·S + 10 ms for every n >= 1 (S = --fix-every-s) a noise-free fix with covariance 9 m², and one fix
/// 1 km off at B + 10 ms (B = --bad-fix-at-s, for the NIS gate). Each fix is stamped at its truth
/// sample, inside the step that writes it (the lockstep contract); ins_bridge gets it one step later,
/// when its INS is already 90 ms past the stamp, so the fix is fused in the past (rewind, re-propagate).
///   ins_truth_publisher --name N --domain D --config FILE [--fix-every-s S] [--fix-estimator pmf]
///                       [--bad-fix-at-s B]
#include <cmath>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>
#include <yaml-cpp/yaml.h>

#include "common/core/rotations.h"
#include "common/core/wgs84.h"
#include "common/dds/lockstep_participant.h"
#include "common/dds/node_options.h"
#include "common/node/truth_message.h"
#include "tests/ins_bridge/trajectory.h"

namespace terrlab {

int truth_publisher_main(int argc, char** argv) {
  CLI::App app{"ins_bridge test truth publisher"};
  dds::NodeOptions node;
  dds::add_node_options(app, node);
  double fix_every_s = 0, bad_fix_at_s = -1;
  std::string fix_estimator = "pmf";
  app.add_option("--fix-every-s", fix_every_s);
  app.add_option("--fix-estimator", fix_estimator);
  app.add_option("--bad-fix-at-s", bad_fix_at_s);
  CLI11_PARSE(app, argc, argv);
  dds::start_node(node);
  try {
    const YAML::Node cfg = YAML::LoadFile(node.config_file.string());
    const double duration_s = cfg["scenario"]["duration_s"].as<double>();
    const auto truth = ins::testing::make_trajectory(ins::testing::s_turn, deg_to_rad(36.8), deg_to_rad(-121.9), 50.0,
                                                     duration_s + 1.0, 100.0, 2);
    dds::Participant participant(node.participant);
    dds::LockstepParticipant lockstep(participant, {"test", std::chrono::milliseconds(10000),
                                                    std::chrono::milliseconds(60000), &dds::stop_requested()});
    auto& truth_out = lockstep.publish<msg::VehicleTruth>();
    auto& fix_out = lockstep.publish<msg::PositionFix>();
    std::size_t next = 0;
    const std::int64_t fix_period_ns = fix_every_s > 0 ? from_seconds(fix_every_s).count() : 0;
    const std::int64_t bad_fix_ns = bad_fix_at_s >= 0 ? from_seconds(bad_fix_at_s).count() + 10'000'000 : -1;
    lockstep.run([&](const dds::StepContext& step) {
      while (next < truth.size() && truth[next].stamp <= step.t) {
        TruthSample t = truth[next++];
        t.v_B_mps = R_N_B_from_euler(t.attitude.roll, t.attitude.pitch, t.attitude.heading).transpose() * t.v_N_mps;
        msg::VehicleTruth s = node::to_vehicle_truth(t);
        truth_out.write(s);
        auto write_fix = [&](const TruthSample& at, double north_m) {
          msg::PositionFix f;
          f.header().stamp_ns(at.stamp.count());
          f.estimator(fix_estimator);
          const auto p = geo::offset({at.lat_rad, at.lon_rad}, north_m, 0.0, -at.depth_m);
          f.lat_rad(p.lat_rad);
          f.lon_rad(p.lon_rad);
          f.depth_m(at.depth_m);
          f.cov_NED_m2({9, 0, 0, 0, 9, 0, 0, 0, 1});
          f.status(msg::FixStatus::CONVERGED);
          fix_out.write(f);
        };
        const std::int64_t ns = t.stamp.count();
        if (fix_period_ns > 0 && ns > fix_period_ns && ns % fix_period_ns == 10'000'000) write_fix(t, 0.0);
        if (ns == bad_fix_ns) write_fix(t, 1000.0);
      }
    });
    return 0;
  } catch (const std::exception& e) {
    spdlog::error("{}: {}", node.participant.name, e.what());
    return 1;
  }
}

}  // namespace terrlab

int main(int argc, char** argv) { return terrlab::truth_publisher_main(argc, argv); }

/// Test-only truth source for the sensor_sim integration test: a lockstep participant publishing
/// VehicleTruth along a straight line at constant depth, heading and speed, at --rate-hz with exact
/// stamps j / rate in (t_{k-1}, t_k] (t = 0 at step 0).
///   sensor_test_truth --name N --domain D [--lat-deg 36.8] [--lon-deg -121.82] [--depth-m 40]
///                     [--heading-deg 0] [--speed-mps 1.5] [--rate-hz 50]
#include <cmath>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "common/core/rotations.h"
#include "common/core/wgs84.h"
#include "common/dds/lockstep_participant.h"
#include "common/dds/node_options.h"

namespace terrlab {
namespace {

int run(int argc, char** argv) {
  CLI::App app{"TerrLab test truth: straight-line VehicleTruth"};
  dds::NodeOptions node;
  dds::add_node_options(app, node);
  double lat_deg = 36.8, lon_deg = -121.82, depth_m = 40.0, heading_deg = 0.0, speed_mps = 1.5, rate_hz = 50.0;
  app.add_option("--lat-deg", lat_deg);
  app.add_option("--lon-deg", lon_deg);
  app.add_option("--depth-m", depth_m);
  app.add_option("--heading-deg", heading_deg);
  app.add_option("--speed-mps", speed_mps);
  app.add_option("--rate-hz", rate_hz)->check(CLI::Range(0.1, 1000.0));
  CLI11_PARSE(app, argc, argv);
  dds::start_node(node);
  try {
    dds::Participant participant(node.participant);
    dds::LockstepParticipant lockstep(participant, {"test", std::chrono::milliseconds(10000),
                                                    std::chrono::milliseconds(60000), &dds::stop_requested()});
    auto& out = lockstep.publish<msg::VehicleTruth>();
    const double lat0 = deg_to_rad(lat_deg);
    const double lon0 = deg_to_rad(lon_deg);
    const double heading = deg_to_rad(heading_deg);
    std::int64_t j = 0;
    lockstep.run([&](const dds::StepContext& step) {
      for (;; ++j) {
        const std::int64_t stamp = std::llround(static_cast<double>(j) * 1e9 / rate_hz);
        if (stamp > step.t.count()) break;
        const double t = static_cast<double>(stamp) * 1e-9;
        msg::VehicleTruth m;
        m.header().stamp_ns(stamp);
        const geo::GeoPoint p = geo::offset({lat0, lon0}, speed_mps * t * std::cos(heading), speed_mps * t * std::sin(heading));
        m.lat_rad(p.lat_rad);
        m.lon_rad(p.lon_rad);
        m.depth_m(depth_m);
        m.heading_rad(heading);
        m.v_B_mps().x(speed_mps);
        m.v_N_mps().x(speed_mps * std::cos(heading));
        m.v_N_mps().y(speed_mps * std::sin(heading));
        m.f_B_mps2().z(-9.81);
        m.altitude_valid(false);
        out.write(m);
      }
    });
    return 0;
  } catch (const std::exception& e) {
    spdlog::error("{}: {}", node.participant.name, e.what());
    return 1;
  }
}

}  // namespace
}  // namespace terrlab

int main(int argc, char** argv) { return terrlab::run(argc, argv); }

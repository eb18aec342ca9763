/// Test-only lockstep participant for the terrain_nav node: simulates a straight run over the
/// scenario's TRUE terrain with nav_sim (a constant navigation error, ray-traced pings with noise)
/// and publishes SensorInfo (step 0), then VehicleTruth, NavSolution and BathyPing at each ping's
/// exact stamp in the step that covers it. Reads `terrain:` and `scenario:` from --config.
///   nav_feeder --name N --domain D --config FILE [--sensor dvl|multibeam] [--error-north-m 60] [--error-east-m -70]
///              [--heading-deg 45] [--depth-m 55] [--speed-mps 2] [--start-north-m -300] [--start-east-m -300]
#include <iostream>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "common/config/config.h"
#include "common/core/rotations.h"
#include "common/dds/lockstep_participant.h"
#include "common/dds/node_options.h"
#include "common/terrain/make_map.h"
#include "common/terrain/terrain_config.h"
#include "terrlab_msgs/bathy_ping.h"
#include "terrlab_msgs/nav_solution.h"
#include "terrlab_msgs/sensor_info.h"
#include "terrlab_msgs/vehicle_truth.h"
#include "tests/terrain_nav/nav_sim.h"
#include "tests/terrain_nav/sim_messages.h"

using namespace terrlab;

int main(int argc, char** argv) {
  CLI::App app{"terrain_nav test feeder"};
  terrlab::dds::NodeOptions node;
  terrlab::dds::add_node_options(app, node);
  std::string sensor_kind = "dvl";
  double en = 60.0, ee = -70.0;
  app.add_option("--sensor", sensor_kind);
  app.add_option("--error-north-m", en);
  app.add_option("--error-east-m", ee);
  double heading_deg = 45.0, depth_m = 55.0, speed = 2.0, north0 = -300, east0 = -300;
  app.add_option("--heading-deg", heading_deg);
  app.add_option("--depth-m", depth_m);
  app.add_option("--speed-mps", speed);
  app.add_option("--start-north-m", north0);
  app.add_option("--start-east-m", east0);
  CLI11_PARSE(app, argc, argv);
  terrlab::dds::start_node(node);

  std::vector<nav::test::Sample> samples;
  std::vector<terrain::GeoPoint> truth_pos;
  const nav::test::SensorSim sensor = sensor_kind == "dvl" ? nav::test::dvl() : nav::test::multibeam(64);
  nav::test::RunSpec spec;
  try {
    auto doc = config::Document::from_file(node.config_file);
    auto root = doc.root();
    auto sc = root.section("scenario");
    std::uint64_t seed = 1;
    double duration_s = 0, step_s = 0.1;
    std::string name;
    sc.get("seed", seed);
    sc.get("duration_s", duration_s);
    sc.get("step_s", step_s);
    sc.get("name", name);
    const auto tc = terrain::read_terrain_config(root.section("terrain"));
    nav::test::World w;
    w.truth = terrain::build_truth(tc, seed);
    w.truth_map = terrain::make_map(w.truth, terrain::Interpolation::kBilinear);
    w.dtm_map = w.truth_map;  // only its frame is used by the simulation
    spec.pings = static_cast<int>(duration_s * spec.rate_hz) - 2;
    spec.nav_error_NE_m = Eigen::Vector2d(en, ee);
    spec.heading_rad = heading_deg * kDegToRad;
    spec.depth_m = depth_m;
    spec.speed_mps = speed;
    spec.start_NE_m = Eigen::Vector2d(north0, east0);
    samples = nav::test::simulate_run(w, sensor, spec, seed);
    for (const auto& smp : samples) {
      const terrain::NorthEast p = w.truth->frame().to_local({smp.nav.lat_rad, smp.nav.lon_rad});
      truth_pos.push_back(w.truth->frame().to_geodetic({p.north_m + smp.true_delta_NE_m.x(), p.east_m + smp.true_delta_NE_m.y()}));
    }
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  try {
    terrlab::dds::Participant participant(node.participant);
    terrlab::dds::LockstepParticipant lockstep(participant, {"test", std::chrono::milliseconds(10000), std::chrono::milliseconds(600000),
                                                    &terrlab::dds::stop_requested()});
    auto& info_out = lockstep.publish<msg::SensorInfo>();
    auto& truth_out = lockstep.publish<msg::VehicleTruth>();
    auto& nav_out = lockstep.publish<msg::NavSolution>();
    auto& ping_out = lockstep.publish<msg::BathyPing>();
    std::size_t next = 0;
    lockstep.run([&](const terrlab::dds::StepContext& step) {
      if (step.step == 0) {
        msg::SensorInfo info = nav::test::sensor_info_message(
            sensor, sensor_kind == "dvl" ? msg::SensorType::DVL : msg::SensorType::MULTIBEAM, spec.rate_hz);
        info.header().source(node.participant.name);
        info_out.write(info);
        return;
      }
      for (; next < samples.size() && samples[next].nav.stamp_ns <= step.t.count(); ++next) {
        const nav::test::Sample& s = samples[next];
        msg::VehicleTruth t;
        t.header().stamp_ns(s.nav.stamp_ns);
        t.lat_rad(truth_pos[next].lat_rad);
        t.lon_rad(truth_pos[next].lon_rad);
        t.depth_m(spec.depth_m);
        t.heading_rad(s.nav.attitude.heading);
        truth_out.write(t);
        msg::NavSolution n = nav::test::nav_message(s.nav);
        nav_out.write(n);
        msg::BathyPing p = nav::test::ping_message(s.bat);
        ping_out.write(p);
      }
    });
    return 0;
  } catch (const std::exception& e) {
    spdlog::error("{}: {}", node.participant.name, e.what());
    return 1;
  }
}

/// sensor_sim: the bathymetric sensor simulator node (DESIGN.md §2).
///   sensor_sim --name N --domain D --config FILE.yaml [--transport shm|udp] [--qos FILE.xml]
/// The config file holds `scenario: {seed, ...}`, `terrain:` (terrain_config.h) and `sensors:`
/// (sensor_config.h); other top-level sections are left to their owners. Relative terrain paths are
/// relative to `scenario.dir` when present (the scenario file's folder), else to the config file's folder.
///
/// Each step it appends the VehicleTruth samples released to it (stamped <= t_{k-1}) to the truth track,
/// then for every simulated sensor publishes the pings stamped j / rate_hz in (previous latest truth stamp,
/// latest truth stamp], each at the truth interpolated at its exact stamp; SensorInfo once at step 0.
#include <algorithm>
#include <tuple>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "common/config/config.h"
#include "common/dds/lockstep_participant.h"
#include "common/dds/node_options.h"
#include "common/terrain/terrain_config.h"
#include "sensor_sim/node/ping_messages.h"
#include "sensor_sim/sensor_config.h"
#include "sensor_sim/sensor_simulator.h"
#include "sensor_sim/terrain_tracer.h"
#include "sensor_sim/truth_track.h"

namespace terrlab {
namespace {

int run(int argc, char** argv) {
  CLI::App app{"TerrLab sensor_sim: bathymetric sensors by beam-cone ray tracing against the true terrain"};
  dds::NodeOptions node;
  dds::add_node_options(app, node);
  CLI11_PARSE(app, argc, argv);
  dds::start_node(node);

  try {
    if (node.config_file.empty()) throw config::Error("sensor_sim: --config FILE is required");
    auto doc = config::Document::from_file(node.config_file);
    auto root = doc.root();
    std::uint64_t seed = 0;
    auto scenario = root.section("scenario");
    scenario.get("seed", seed);
    // Relative terrain paths: against scenario.dir when the runner gives it, else the config file's folder.
    const terrain::TerrainConfig terrain_config =
        scenario.has("dir") ? [&] {
          std::string dir;
          scenario.get("dir", dir);
          return terrain::read_terrain_config(root.section("terrain"), dir);
        }()
                            : terrain::read_terrain_config(root.section("terrain"));
    const std::vector<sensor::SensorConfig> sensors = sensor::read_sensors_config(root);

    const auto truth = terrain::build_truth(terrain_config, seed);
    auto tracer = std::make_shared<const sensor::TerrainTracer>(truth);
    std::vector<std::unique_ptr<sensor::SensorSimulator>> sims;
    for (const auto& s : sensors) {
      if (s.source == sensor::SensorSource::kSimulated) sims.push_back(std::make_unique<sensor::SensorSimulator>(s, tracer, seed));
    }
    spdlog::info("{}: {} simulated sensors over a {}x{} truth grid ({} triangles)", node.participant.name, sims.size(),
                 truth->rows(), truth->cols(), tracer->triangle_count());

    dds::Participant participant(node.participant);
    dds::LockstepParticipant lockstep(participant, {"sensor_sim", std::chrono::milliseconds(10000),
                                                    std::chrono::milliseconds(600000), &dds::stop_requested()});
    auto& truth_in = lockstep.subscribe<msg::VehicleTruth>();
    auto& ping_out = lockstep.publish<msg::BathyPing>();
    auto& info_out = lockstep.publish<msg::SensorInfo>();

    sensor::TruthTrack track;
    std::vector<SimTime> done(sims.size(), SimTime(-1));
    std::uint64_t pings = 0;
    lockstep.run([&](const dds::StepContext& step) {
      if (step.step == 0) {
        for (const auto& sim : sims) {
          msg::SensorInfo info = sensor::to_message(sim->config());
          info_out.write(info);
        }
      }
      for (const auto& t : truth_in.samples()) track.add(sensor::from_message(t));
      const auto latest = track.latest();
      if (!latest) return;
      std::vector<std::tuple<SimTime, std::size_t, msg::BathyPing>> out;
      for (std::size_t s = 0; s < sims.size(); ++s) {
        for (const SimTime t : sims[s]->ping_times(done[s], *latest)) {
          const auto state = track.at(t);
          if (!state) continue;  // before the first truth sample
          const terrain::NorthEast ne = truth->frame().to_local(terrain::GeoPoint{state->lat_rad, state->lon_rad});
          sensor::VehiclePose pose;
          pose.p_N_B_m = Eigen::Vector3d(ne.north_m, ne.east_m, state->depth_m);
          pose.R_N_B = state->q_N_B.toRotationMatrix();
          out.emplace_back(t, s, sensor::to_message(sims[s]->ping(t, pose), sims[s]->config().name));
        }
        done[s] = *latest;
      }
      std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
        return std::tie(std::get<0>(a), std::get<1>(a)) < std::tie(std::get<0>(b), std::get<1>(b));
      });
      for (auto& [t, s, m] : out) ping_out.write(m);
      pings += out.size();
      track.forget_before(*latest);
    });
    spdlog::info("{}: finished, {} pings", node.participant.name, pings);
    return 0;
  } catch (const config::Error& e) {
    spdlog::error("{}: {}", node.participant.name, e.what());
    return 2;
  } catch (const std::exception& e) {
    spdlog::error("{}: {}", node.participant.name, e.what());
    return 1;
  }
}

}  // namespace
}  // namespace terrlab

int main(int argc, char** argv) { return terrlab::run(argc, argv); }

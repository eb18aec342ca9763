#include "sensor_sim/node/sensor_adapter.h"

#include <algorithm>
#include <tuple>

#include <spdlog/spdlog.h>

#include "common/node/truth_message.h"
#include "common/terrain/terrain_config.h"
#include "sensor_sim/node/ping_messages.h"

namespace terrlab::sensor {

SensorAdapter::Config SensorAdapter::read_config(node::NodeFile& file) {
  Config c;
  c.seed = file.scenario().seed;
  auto root = file.root();
  const terrain::TerrainConfig terrain_config = terrain::read_terrain_config(root.section("terrain"), file.base_dir());
  c.sensors = read_sensors_config(root);
  file.ignore_other_sections();  // left to their owners
  c.truth = terrain::build_truth(terrain_config, c.seed);
  return c;
}

SensorAdapter::SensorAdapter(Config config, const std::string& name)
    : config_(std::move(config)), name_(name), tracer_(std::make_shared<const TerrainTracer>(config_.truth)) {
  for (const auto& s : config_.sensors) {
    if (s.source == SensorSource::kSimulated) sims_.push_back(std::make_unique<SensorSimulator>(s, tracer_, config_.seed));
  }
  done_.assign(sims_.size(), SimTime(-1));
  spdlog::info("{}: {} simulated sensors over a {}x{} truth grid ({} triangles)", name_, sims_.size(),
               config_.truth->rows(), config_.truth->cols(), tracer_->triangle_count());
}

void SensorAdapter::step(const dds::StepContext& step, const Inputs& in, Outputs& out) {
  if (step.step == 0) {
    for (const auto& sim : sims_) out.write(to_message(sim->config()));
  }
  for (const auto& t : in.get<msg::VehicleTruth>()) track_.add(node::to_truth_sample(t));
  const auto latest = track_.latest();
  if (!latest) return;
  std::vector<std::tuple<SimTime, std::size_t, msg::BathyPing>> pings;
  for (std::size_t s = 0; s < sims_.size(); ++s) {
    for (const SimTime t : sims_[s]->ping_times(done_[s], *latest)) {
      const auto state = track_.at(t);
      if (!state) continue;  // before the first truth sample
      const terrain::NorthEast ne = config_.truth->frame().to_local(terrain::GeoPoint{state->lat_rad, state->lon_rad});
      VehiclePose pose;
      pose.p_N_B_m = Eigen::Vector3d(ne.north_m, ne.east_m, state->depth_m);
      pose.R_N_B = state->q_N_B.toRotationMatrix();
      pings.emplace_back(t, s, to_message(sims_[s]->ping(t, pose), sims_[s]->config().name));
    }
    done_[s] = *latest;
  }
  std::stable_sort(pings.begin(), pings.end(), [](const auto& a, const auto& b) {
    return std::tie(std::get<0>(a), std::get<1>(a)) < std::tie(std::get<0>(b), std::get<1>(b));
  });
  for (auto& [t, s, m] : pings) out.write(std::move(m));
  pings_ += pings.size();
  track_.forget_before(*latest);
}

nlohmann::ordered_json SensorAdapter::finish() {
  spdlog::info("{}: finished, {} pings", name_, pings_);
  return nullptr;
}

}  // namespace terrlab::sensor

#include "vehicle_sim/node/vehicle_adapter.h"

#include <cmath>
#include <cstdio>

#include <spdlog/spdlog.h>

#include "common/terrain/terrain_config.h"
#include "common/node/truth_message.h"
#include "vehicle_sim/node/truth_messages.h"

namespace terrlab::vehicle {

namespace {

namespace fs = std::filesystem;

fs::path executable_dir() {
  std::error_code ec;
  const auto exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

/// A cross-track figure as the node has always written it: 10 significant digits, a whole number without a
/// decimal point (so the run's metrics.json, which reads this file, shows the same "0" and not "0.0").
nlohmann::ordered_json ten_digits(double x) {
  if (!std::isfinite(x)) return nullptr;
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", x);
  return nlohmann::ordered_json::parse(text);
}

}  // namespace

VehicleAdapter::Config VehicleAdapter::read_config(node::NodeFile& file) {
  Config c;
  c.seed = file.scenario().seed;
  c.duration_s = file.scenario().duration_s;
  auto root = file.root();
  c.vehicle = read_vehicle_config(root.section("vehicle"));
  const terrain::TerrainConfig terrain_config = terrain::read_terrain_config(root.section("terrain"), file.base_dir());
  root.finish();
  const std::int64_t step_ns = from_seconds(file.scenario().step_s).count();
  if (step_ns % c.vehicle.period_ns() != 0) {
    throw config::Error("key 'vehicle.dynamics.rate_hz': the dynamics period (" + std::to_string(c.vehicle.period_ns()) +
                        " ns) must divide the macro step (" + std::to_string(step_ns) + " ns)");
  }
  c.truth = terrain::build_truth(terrain_config, c.seed);
  if (!c.vehicle.trajectory) {
    c.params_file = vehicle_file(c.vehicle, executable_dir());
    c.params = load_vehicle_params(c.params_file);
  }
  return c;
}

VehicleAdapter::VehicleAdapter(Config config, const std::string& name) : config_(std::move(config)), name_(name) {
  const VehicleConfig& v = config_.vehicle;
  if (v.trajectory) {
    try {
      trajectory_ = std::make_unique<TrueTrajectory>(*v.trajectory, config_.truth);
    } catch (const CsvError& e) {
      throw config::Error(v.trajectory->where + ": key 'vehicle.trajectory': " + e.what());
    }
    if (config_.duration_s > trajectory_->end_s() + 1e-9) {
      throw config::Error(v.trajectory->where + ": key 'vehicle.trajectory': the files cover " +
                          std::to_string(trajectory_->end_s()) + " s from start_time_s, the run lasts " +
                          std::to_string(config_.duration_s) + " s");
    }
    spdlog::info("{}: true trajectory from {} ({} records) and {} ({} records), {:.1f} s from trajectory time {:.3f} s",
                 name_, v.trajectory->position_csv.string(), trajectory_->position_records(),
                 v.trajectory->attitude_csv.string(), trajectory_->attitude_records(), trajectory_->end_s(),
                 trajectory_->start_time_s());
    return;
  }
  if (!config_.params) throw config::Error(v.model_where + ": no vehicle parameters");
  sim_ = std::make_unique<VehicleSimulator>(v, *config_.params, config_.truth, config_.seed);
  spdlog::info("{}: {} ({}), dynamics at {} Hz, steering on {}, {} waypoints, terrain {}", name_, config_.params->name,
               config_.params_file.string(), v.rate_hz, sim_->steers_on_nav() ? "nav" : "truth", sim_->path().size(),
               config_.truth->source());
  // From the start to the first waypoint, then along the path.
  land_crossings_ = find_land_crossings(planned_track(v, *config_.truth), *config_.truth);
  for (const auto& c : land_crossings_) {
    spdlog::warn("{}: the planned path crosses land on the leg to waypoint {} (path point {} of {}), first at "
                 "north {:.1f} m, east {:.1f} m (terrain {:.1f} m above the datum): the hull will hit the coast",
                 name_, c.leg, c.leg, sim_->path().size(), c.at.north_m - sim_->terrain_centre().north_m,
                 c.at.east_m - sim_->terrain_centre().east_m, -c.depth_m);
  }
}

void VehicleAdapter::step(const dds::StepContext& step, const Inputs& in, Outputs& out) {
  if (trajectory_) {
    step_trajectory(step, out);
  } else {
    step_dynamics(step, in, out);
  }
}

void VehicleAdapter::step_trajectory(const dds::StepContext& step, Outputs& out) {
  const SimTime period(config_.vehicle.period_ns());
  while (next_ <= step.t && to_seconds(next_) <= trajectory_->end_s() + 1e-9) {
    out.write(node::to_vehicle_truth(trajectory_->at(next_)));
    next_ += period;
  }
}

void VehicleAdapter::step_dynamics(const dds::StepContext& step, const Inputs& in, Outputs& out) {
  if (step.step == 0) {
    out.write(node::to_vehicle_truth(sim_->truth()));
    return;
  }
  if (sim_->steers_on_nav()) {
    for (const auto& s : in.get<msg::NavSolution>()) sim_->add_nav(from_message(s));
    if (!sim_->has_nav() && !warned_no_nav_ && step.t_prev >= std::chrono::seconds(1)) {
      spdlog::warn("{}: no NavSolution after {} s: steering on truth until one arrives", name_, to_seconds(step.t_prev));
      warned_no_nav_ = true;
    }
  }
  while (sim_->time() < step.t) {
    const TruthSample& t = sim_->step();
    out.write(node::to_vehicle_truth(t));
    if (sim_->contact_onsets() > contacts_logged_) {
      contacts_logged_ = sim_->contact_onsets();
      spdlog::warn("{}: seabed contact at t = {:.2f} s (north {:.1f} m, east {:.1f} m, depth {:.2f} m)", name_,
                   to_seconds(t.stamp), sim_->p_N_m().x(), sim_->p_N_m().y(), sim_->p_N_m().z());
    }
  }
}

nlohmann::ordered_json VehicleAdapter::finish() {
  std::optional<CrossTrackSummary> ct;
  if (sim_) {
    ct = sim_->cross_track();
    if (ct) {
      spdlog::info("{}: cross-track error of the true track: rms {:.2f} m, mean {:.2f} m, p95 {:.2f} m, max {:.2f} m "
                   "({} samples, path {})",
                   name_, ct->rms_m, ct->mean_m, ct->p95_m, ct->max_m, ct->samples,
                   sim_->path_finished() ? "finished" : "not finished");
    }
    spdlog::info("{}: finished, {} seabed contacts", name_, sim_->contact_onsets());
  }
  nlohmann::ordered_json j;
  j["seabed_contacts"] = sim_ ? sim_->contact_onsets() : 0;
  j["path_finished"] = sim_ ? sim_->path_finished() : true;
  j["path_legs_over_land"] = land_crossings_.size();
  if (ct) {
    nlohmann::ordered_json c;
    c["samples"] = ct->samples;
    c["rms_m"] = ten_digits(ct->rms_m);
    c["mean_m"] = ten_digits(ct->mean_m);
    c["p95_m"] = ten_digits(ct->p95_m);
    c["max_m"] = ten_digits(ct->max_m);
    j["cross_track"] = c;
  }
  nlohmann::ordered_json out;
  out["vehicle"] = j;
  return out;
}

}  // namespace terrlab::vehicle

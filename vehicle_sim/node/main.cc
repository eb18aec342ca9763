/// vehicle_sim: the lockstep participant that owns the true motion of the vehicle. It publishes
/// VehicleTruth at the dynamics rate (every sample exactly stamped, a macro step's samples in one batch)
/// and steers on NavSolution (or on truth with `vehicle.guidance.steer_on: truth`).
///   vehicle_sim --name N --domain D --config FILE.yaml [--transport shm|udp] [--qos FILE.xml]
/// FILE.yaml holds `vehicle:` (vehicle_config.h), `terrain:` (common/terrain/terrain_config.h) and
/// `scenario: {seed, step_s, dir, ...}` (dir: the scenario file's folder, for relative paths).
/// At the end it logs the cross-track statistics of the true track against the planned path and
/// writes them to FILE.metrics.json beside FILE.yaml.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <vector>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "common/config/config.h"
#include "common/dds/lockstep_participant.h"
#include "common/dds/node_options.h"
#include "common/terrain/terrain_config.h"
#include "vehicle_sim/land_crossing.h"
#include "vehicle_sim/node/truth_messages.h"
#include "vehicle_sim/trajectory_file.h"
#include "vehicle_sim/vehicle_config.h"
#include "vehicle_sim/vehicle_simulator.h"

namespace {

namespace fs = std::filesystem;
using namespace terrlab;

fs::path executable_dir() {
  std::error_code ec;
  const auto exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

void write_metrics(const fs::path& file, const std::optional<vehicle::CrossTrackSummary>& ct, int contacts,
                   bool finished, std::size_t land_crossings) {
  std::ofstream out(file);
  out.precision(10);
  out << "{\n  \"vehicle\": {\n    \"seabed_contacts\": " << contacts << ",\n    \"path_finished\": "
      << (finished ? "true" : "false") << ",\n    \"path_legs_over_land\": " << land_crossings;
  if (ct) {
    out << ",\n    \"cross_track\": {\"samples\": " << ct->samples << ", \"rms_m\": " << ct->rms_m
        << ", \"mean_m\": " << ct->mean_m << ", \"p95_m\": " << ct->p95_m << ", \"max_m\": " << ct->max_m << "}";
  }
  out << "\n  }\n}\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"TerrLab vehicle_sim: AUV dynamics, autopilot and guidance"};
  terrlab::dds::NodeOptions node;
  terrlab::dds::add_node_options(app, node);
  CLI11_PARSE(app, argc, argv);
  terrlab::dds::start_node(node);

  vehicle::VehicleConfig config;
  terrain::TerrainConfig terrain_config;
  std::uint64_t seed = 1;
  double step_s = 0.1;
  std::unique_ptr<vehicle::VehicleSimulator> sim;
  std::unique_ptr<vehicle::TrueTrajectory> trajectory;
  std::vector<vehicle::LandCrossing> land_crossings;
  try {
    if (node.config_file.empty()) throw config::Error("vehicle_sim: --config FILE is required");
    auto doc = config::Document::from_file(node.config_file);
    auto root = doc.root();
    // The runner's section (its other keys are the runner's business, so no finish() on it).
    auto scenario = root.section("scenario");
    std::string dir;
    scenario.get("seed", seed);
    scenario.get("step_s", step_s, config::Check::positive());
    scenario.get("dir", dir);
    double duration_s = 0;
    scenario.get("duration_s", duration_s);
    config = vehicle::read_vehicle_config(root.section("vehicle"));
    // Relative terrain paths are relative to the scenario file's folder when the runner names it.
    terrain_config = dir.empty() ? terrain::read_terrain_config(root.section("terrain"))
                                 : terrain::read_terrain_config(root.section("terrain"), dir);
    root.finish();
    const std::int64_t step_ns = from_seconds(step_s).count();
    if (step_ns % config.period_ns() != 0) {
      throw config::Error("key 'vehicle.dynamics.rate_hz': the dynamics period (" +
                          std::to_string(config.period_ns()) + " ns) must divide the macro step (" +
                          std::to_string(step_ns) + " ns)");
    }
    auto truth = terrain::build_truth(terrain_config, seed);
    if (config.trajectory) {
      try {
        trajectory = std::make_unique<vehicle::TrueTrajectory>(*config.trajectory, truth);
      } catch (const CsvError& e) {
        throw config::Error(config.trajectory->where + ": key 'vehicle.trajectory': " + e.what());
      }
      if (duration_s > trajectory->end_s() + 1e-9) {
        throw config::Error(config.trajectory->where + ": key 'vehicle.trajectory': the files cover " +
                            std::to_string(trajectory->end_s()) + " s from start_time_s, the run lasts " +
                            std::to_string(duration_s) + " s");
      }
      spdlog::info("{}: true trajectory from {} ({} records) and {} ({} records), {:.1f} s from trajectory time {:.3f} s",
                   node.participant.name, config.trajectory->position_csv.string(), trajectory->position_records(),
                   config.trajectory->attitude_csv.string(), trajectory->attitude_records(), trajectory->end_s(),
                   trajectory->start_time_s());
    } else {
      const auto params = vehicle::load_vehicle_params(vehicle::vehicle_file(config, executable_dir()));
      sim = std::make_unique<vehicle::VehicleSimulator>(config, params, truth, seed);
      spdlog::info("{}: {} ({}), dynamics at {} Hz, steering on {}, {} waypoints, terrain {}", node.participant.name,
                   params.name, vehicle::vehicle_file(config, executable_dir()).string(), config.rate_hz,
                   sim->steers_on_nav() ? "nav" : "truth", sim->path().size(), truth->source());
      // From the start to the first waypoint, then along the path.
      land_crossings = vehicle::find_land_crossings(vehicle::planned_track(config, *truth), *truth);
      for (const auto& c : land_crossings) {
        spdlog::warn("{}: the planned path crosses land on the leg to waypoint {} (path point {} of {}), first at "
                     "north {:.1f} m, east {:.1f} m (terrain {:.1f} m above the datum): the hull will hit the coast",
                     node.participant.name, c.leg, c.leg, sim->path().size(), c.at.north_m - sim->terrain_centre().north_m,
                     c.at.east_m - sim->terrain_centre().east_m, -c.depth_m);
      }
    }
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  if (trajectory) {
    // Simulator 2: publish the file's truth at the dynamics rate; nothing steers.
    try {
      terrlab::dds::Participant participant(node.participant);
      terrlab::dds::LockstepParticipant lockstep(participant, {"vehicle_sim", std::chrono::milliseconds(10000),
                                                      std::chrono::milliseconds(600000), &terrlab::dds::stop_requested()});
      auto& truth_out = lockstep.publish<msg::VehicleTruth>();
      const SimTime period(config.period_ns());
      SimTime next(0);
      lockstep.run([&](const terrlab::dds::StepContext& step) {
        while (next <= step.t && to_seconds(next) <= trajectory->end_s() + 1e-9) {
          auto m = vehicle::to_message(trajectory->at(next));
          truth_out.write(m);
          next += period;
        }
      });
      write_metrics(fs::path(node.config_file).replace_extension(".metrics.json"), std::nullopt, 0, true, 0);
      return 0;
    } catch (const std::exception& e) {
      spdlog::error("{}: {}", node.participant.name, e.what());
      return 1;
    }
  }
  try {
    terrlab::dds::Participant participant(node.participant);
    terrlab::dds::LockstepParticipant lockstep(participant, {"vehicle_sim", std::chrono::milliseconds(10000),
                                                    std::chrono::milliseconds(600000), &terrlab::dds::stop_requested()});
    auto& truth_out = lockstep.publish<msg::VehicleTruth>();
    terrlab::dds::LockstepInput<msg::NavSolution>* nav_in =
        sim->steers_on_nav() ? &lockstep.subscribe<msg::NavSolution>() : nullptr;
    bool warned_no_nav = false;
    int contacts_logged = 0;
    lockstep.run([&](const terrlab::dds::StepContext& step) {
      if (step.step == 0) {
        auto m = vehicle::to_message(sim->truth());
        truth_out.write(m);
        return;
      }
      if (nav_in) {
        for (const auto& s : nav_in->samples()) sim->add_nav(vehicle::from_message(s));
        if (!sim->has_nav() && !warned_no_nav && step.t_prev >= std::chrono::seconds(1)) {
          spdlog::warn("{}: no NavSolution after {} s: steering on truth until one arrives", node.participant.name,
                       to_seconds(step.t_prev));
          warned_no_nav = true;
        }
      }
      while (sim->time() < step.t) {
        const vehicle::TruthSample& t = sim->step();
        auto m = vehicle::to_message(t);
        truth_out.write(m);
        if (sim->contact_onsets() > contacts_logged) {
          contacts_logged = sim->contact_onsets();
          spdlog::warn("{}: seabed contact at t = {:.2f} s (north {:.1f} m, east {:.1f} m, depth {:.2f} m)",
                       node.participant.name, to_seconds(t.stamp), t.p_N_m.x(), t.p_N_m.y(), t.p_N_m.z());
        }
      }
    });
    const auto ct = sim->cross_track();
    if (ct) {
      spdlog::info("{}: cross-track error of the true track: rms {:.2f} m, mean {:.2f} m, p95 {:.2f} m, max {:.2f} m "
                   "({} samples, path {})",
                   node.participant.name, ct->rms_m, ct->mean_m, ct->p95_m, ct->max_m, ct->samples,
                   sim->path_finished() ? "finished" : "not finished");
    }
    fs::path metrics = node.config_file;
    metrics.replace_extension(".metrics.json");
    write_metrics(metrics, ct, sim->contact_onsets(), sim->path_finished(), land_crossings.size());
    spdlog::info("{}: finished, {} seabed contacts", node.participant.name, sim->contact_onsets());
    return 0;
  } catch (const std::exception& e) {
    spdlog::error("{}: {}", node.participant.name, e.what());
    return 1;
  }
}

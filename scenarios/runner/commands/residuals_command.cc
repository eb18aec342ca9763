#include "scenarios/runner/commands/residuals_command.h"

#include <algorithm>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "common/config/config.h"
#include "common/dds/endpoints.h"
#include "common/dds/recording_walk.h"
#include "common/node/truth_message.h"
#include "common/process/run_process.h"
#include "common/terrain/terrain_config.h"
#include "sensor_sim/beam_footprint.h"
#include "sensor_sim/node/ping_messages.h"
#include "sensor_sim/truth_track.h"
#include "common/node/vector_message.h"

namespace terrlab::sensor {
namespace {

namespace fs = std::filesystem;

struct BeamRow {
  std::string sensor;
  std::size_t beam = 0;
  std::int64_t stamp_ns = 0;
  Eigen::Vector3d foot_N;
  double residual_m = 0.0;
};

nlohmann::json to_json(const ResidualStats& s) {
  auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  return {{"count", s.count}, {"mean_m", num(s.mean_m)}, {"std_m", num(s.std_m)},
          {"p05_m", num(s.p05_m)}, {"p50_m", num(s.p50_m)}, {"p95_m", num(s.p95_m)}};
}

fs::path plot_script() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec && fs::exists(exe.parent_path() / "plot_sensor_residuals.py")) return exe.parent_path() / "plot_sensor_residuals.py";
  return fs::path(TERRLAB_SENSOR_PLOT_SOURCE_FILE);
}

/// The terrain section and seed a run's filters got, and the DTM built from them exactly as the filters build it.
struct RunTerrain {
  fs::path config_file;
  terrain::TerrainConfig config;
  std::shared_ptr<const terrain::Grid> truth;
  std::shared_ptr<const terrain::Map> map;  ///< the DTM
};

RunTerrain run_terrain(const ResidualsOptions& options) {
  RunTerrain t;
  t.config_file = options.config_file.value_or(options.run_dir / "config" / "sensor_sim.yaml");
  if (!options.config_file && !fs::exists(t.config_file)) t.config_file = options.run_dir / "scenario.yaml";
  auto doc = config::Document::from_file(t.config_file);
  auto root = doc.root();
  std::uint64_t seed = 0;
  if (root.has("scenario")) {
    root.section("scenario").get("seed", seed);
  } else {
    root.get("seed", seed);
  }
  if (!root.has("terrain")) throw std::runtime_error(t.config_file.string() + ": no terrain: section");
  const fs::path base = options.base_dir.value_or(fs::absolute(t.config_file).parent_path());
  t.config = terrain::read_terrain_config(root.section("terrain"), base);
  t.truth = terrain::build_truth(t.config, seed);
  const auto dtm = terrain::build_dtm(t.config, *t.truth, seed);
  t.map = terrain::build_dtm_map(t.config, dtm);
  return t;
}

/// The recording: truth, sensor descriptions, pings (in log-time order).
struct RecordedPings {
  TruthTrack track;
  std::map<std::string, Eigen::Vector3d> lever_arm;  ///< p_B_S by sensor
  std::vector<msg::BathyPing> pings;
};

RecordedPings read_pings(const fs::path& record) {
  RecordedPings r;
  std::vector<TruthSample> truth;
  dds::for_each_recorded_sample(record, [&](const dds::TopicInfo& topic, const mcap::Message& m) {
    auto sample = [&] { return dds::deserialize(topic, m.data.data(), m.data.size()); };
    if (topic.name == "VehicleTruth") {
      truth.push_back(node::to_truth_sample(*std::static_pointer_cast<msg::VehicleTruth>(sample())));
    } else if (topic.name == "SensorInfo") {
      const auto s = std::static_pointer_cast<msg::SensorInfo>(sample());
      r.lever_arm[s->sensor()] = node::from_vector3(s->p_B_S_m());
    } else if (topic.name == "BathyPing") {
      r.pings.push_back(*std::static_pointer_cast<msg::BathyPing>(sample()));
    }
  });
  std::stable_sort(truth.begin(), truth.end(), [](const TruthSample& a, const TruthSample& b) { return a.stamp < b.stamp; });
  for (const auto& t : truth) r.track.add(t);
  return r;
}

struct PerSensor {
  std::size_t pings = 0, invalid = 0, off_map = 0, no_truth = 0;
  std::map<std::size_t, std::vector<double>> by_beam;
  std::vector<double> all;
};

/// Every valid beam of one ping put on the seabed from the true pose and compared with the DTM there.
void add_ping(const msg::BathyPing& p, const RecordedPings& rec, const RunTerrain& terrain, PerSensor& ps,
              std::vector<BeamRow>& rows) {
  ++ps.pings;
  const auto state = rec.track.at(SimTime(p.header().stamp_ns()));
  if (!state) {
    ++ps.no_truth;
    return;
  }
  const terrain::NorthEast ne = terrain.truth->frame().to_local(terrain::GeoPoint{state->lat_rad, state->lon_rad});
  VehiclePose pose;
  pose.p_N_B_m = Eigen::Vector3d(ne.north_m, ne.east_m, state->depth_m);
  pose.R_N_B = state->q_N_B.toRotationMatrix();
  const auto arm = rec.lever_arm.find(p.sensor());
  const Eigen::Vector3d p_B_S = arm == rec.lever_arm.end() ? Eigen::Vector3d::Zero() : arm->second;
  const OutputGeometry geometry = p.geometry() == msg::BeamGeometry::RANGE_B ? OutputGeometry::kRangeB : OutputGeometry::kVectorBm;
  for (std::size_t b = 0; b < p.beams().size(); ++b) {
    const auto& beam = p.beams()[b];
    if (!beam.valid()) {
      ++ps.invalid;
      continue;
    }
    const Eigen::Vector3d foot = footprint_N(geometry, beam.triple(), pose, p_B_S);
    // The DTM shares the truth's frame (terrain_config.h), so N/E mean the same in both.
    const terrain::MapSample s = terrain.map->query(terrain::NorthEast{foot.x(), foot.y()}, terrain::MapFields::kDepth);
    if (!s.ok()) {
      ++ps.off_map;
      continue;
    }
    const double r = foot.z() - s.depth_m;
    ps.by_beam[b].push_back(r);
    ps.all.push_back(r);
    rows.push_back({p.sensor(), b, p.header().stamp_ns(), foot, r});
  }
}

/// sensor_residuals.json's content.
nlohmann::json residuals_json(const ResidualsOptions& options, const RunTerrain& terrain,
                              const std::map<std::string, PerSensor>& sensors) {
  nlohmann::json out;
  out["run_dir"] = fs::absolute(options.run_dir).string();
  out["config"] = fs::absolute(terrain.config_file).string();
  out["residual"] = "measured footprint depth - DTM depth (m), footprint from the true pose (eq. 1)";
  out["dtm"] = {{"interpolation", terrain::to_string(terrain.config.dtm.interpolation)},
                {"node_std_m", terrain.config.dtm.node_std_m}};
  for (auto& [name, ps] : sensors) {
    nlohmann::json js;
    js["pings"] = ps.pings;
    js["invalid_beams"] = ps.invalid;
    js["off_map_beams"] = ps.off_map;
    js["pings_without_truth"] = ps.no_truth;
    js["all"] = to_json(residual_stats(ps.all));
    nlohmann::json beams = nlohmann::json::array();
    for (auto& [b, v] : ps.by_beam) {
      nlohmann::json jb = to_json(residual_stats(v));
      jb["beam"] = b;
      beams.push_back(jb);
    }
    js["beams"] = beams;
    out["sensors"][name] = js;
  }
  return out;
}

void write_rows_csv(const fs::path& file, const std::vector<BeamRow>& rows) {
  std::ofstream csv(file);
  csv << "sensor,beam,stamp_ns,north_m,east_m,depth_m,residual_m\n" << std::setprecision(10);
  for (const BeamRow& r : rows) {
    csv << r.sensor << ',' << r.beam << ',' << r.stamp_ns << ',' << r.foot_N.x() << ',' << r.foot_N.y() << ','
        << r.foot_N.z() << ',' << r.residual_m << '\n';
  }
  if (!csv) throw std::runtime_error("cannot write " + file.string());
}

}  // namespace

int run_residuals(const ResidualsOptions& options) {
  try {
    const fs::path record = options.run_dir / "record.mcap";
    if (!fs::exists(record)) throw std::runtime_error("no recording " + record.string());
    const RunTerrain terrain = run_terrain(options);
    const RecordedPings rec = read_pings(record);
    std::map<std::string, PerSensor> sensors;
    std::vector<BeamRow> rows;
    for (const auto& p : rec.pings) add_ping(p, rec, terrain, sensors[p.sensor()], rows);
    const nlohmann::json out = residuals_json(options, terrain, sensors);
    const fs::path json_file = options.run_dir / "sensor_residuals.json";
    std::ofstream(json_file) << out.dump(2) << "\n";
    write_rows_csv(options.run_dir / "sensor_residuals.csv", rows);
    if (options.plot && fs::exists("/usr/bin/python3")) {
      process::RunOptions quiet;
      quiet.output = process::RunOptions::Output::kDiscard;
      const std::vector<std::string> plot = {"/usr/bin/python3", plot_script().string(), json_file.string(),
                                             (options.run_dir / "sensor_residuals.png").string()};
      if (!process::run(plot, quiet).ok()) std::cerr << "terrlab sensor residuals: no plot (python3-matplotlib missing?)\n";
    }
    std::cout << out["sensors"].dump() << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "terrlab sensor residuals: " << e.what() << "\n";
    return 1;
  }
}

void add_sensor_command(CLI::App& app, int& exit_code) {
  auto* sensor = app.add_subcommand("sensor", "sensor evaluation tools");
  sensor->require_subcommand(1);
  auto options = std::make_shared<ResidualsOptions>();
  auto* residuals = sensor->add_subcommand("residuals", "recorded pings against the DTM: residual statistics per beam");
  residuals->add_option("run_dir", options->run_dir, "the run's output folder")->required()->check(CLI::ExistingDirectory);
  residuals->add_option("--config", options->config_file, "terrain section and seed (default: RUN_DIR/config/sensor_sim.yaml, else RUN_DIR/scenario.yaml)");
  residuals->add_option("--base-dir", options->base_dir, "base of relative terrain paths (default: the config file's folder)");
  residuals->add_flag("!--no-plot", options->plot, "skip the PNG");
  residuals->callback([options, &exit_code] { exit_code = run_residuals(*options); });
}

}  // namespace terrlab::sensor

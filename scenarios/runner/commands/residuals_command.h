#pragma once

/// `terrlab sensor residuals RUN_DIR [--config FILE] [--base-dir DIR] [--no-plot]`: TerrLab's sensor
/// evaluation tool. Every valid recorded beam (record.mcap: BathyPing, SensorInfo for the lever arms,
/// VehicleTruth interpolated at the ping stamps) is put on the seabed by eq. (1) with the TRUE pose, and
/// its depth compared with the scenario's DTM there (terrain.dtm, built as the filters get it from
/// scenario.seed): residual = measured footprint depth - DTM depth. Writes RUN_DIR/sensor_residuals.json
/// (per sensor, per beam and all beams: count, mean_m, std_m, p05_m, p50_m, p95_m; invalid and off-map
/// beams counted), RUN_DIR/sensor_residuals.csv (one row a beam) and, when Debian's python3-matplotlib is
/// there, RUN_DIR/sensor_residuals.png (mean and 5-95 % band per beam).

#include <filesystem>
#include <optional>

namespace CLI {
class App;
}

namespace terrlab::sensor {

struct ResidualsOptions {
  std::filesystem::path run_dir;
  /// The terrain section and seed: default RUN_DIR/config/sensor_sim.yaml, else RUN_DIR/scenario.yaml.
  std::optional<std::filesystem::path> config_file;
  /// Base of relative terrain paths; default the config file's folder.
  std::optional<std::filesystem::path> base_dir;
  bool plot = true;
};

/// Returns 0, or 1 with one error line on stderr (no recording, no terrain section, unreadable DTM).
int run_residuals(const ResidualsOptions& options);

/// Adds `sensor residuals ...` to app; when it runs it sets exit_code. exit_code must outlive app.
void add_sensor_command(CLI::App& app, int& exit_code);

}  // namespace terrlab::sensor

/// A scenario whose truth comes from trajectory files is checked, before anything starts, to be covered by
/// them for its whole duration, the default 60 s included when duration_s is absent (it was checked for
/// 0 s: a run then failed after its start).
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "common/config/config.h"
#include "scenarios/runner/scenario.h"

namespace terrlab::runner {
namespace {

namespace fs = std::filesystem;

/// A scenario with a small synthetic seabed and the vehicle's trajectory files (the shipped stand-in, 43200-43810 s on its clock)
/// starting at `start_time_s`, with `duration` (empty: no duration_s key).
std::string load(double start_time_s, const std::string& duration) {
  const fs::path dir = fs::temp_directory_path() / ("terrlab_trajectory_duration_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path data = fs::path(TERRLAB_SOURCE_DIR) / "scenarios" / "data" / "real_trajectory";
  const fs::path file = dir / "probe.yaml";
  std::ofstream(file) << "name: probe\n" << (duration.empty() ? "" : "duration_s: " + duration + "\n")
                      << "terrain:\n  truth:\n    source: synthetic\n    origin: {lat_deg: 36.795, lon_deg: -121.817}\n"
                         "    synthetic: {size_north_m: 2000, size_east_m: 2000, spacing_m: 20, base_depth_m: 60}\n"
                         "  dtm: {from: truth, spacing_m: 20}\n"
                      << "vehicle:\n  trajectory:\n    position_csv: " << (data / "position.csv").string()
                      << "\n    attitude_csv: " << (data / "attitude.csv").string() << "\n    start_time_s: "
                      << start_time_s << "\n";
  std::string error;
  try {
    (void)load_scenario(file, {});
  } catch (const config::Error& e) {
    error = e.what();
  }
  fs::remove_all(dir);
  return error;
}

TEST(TrajectoryDuration, TheDefaultDurationMustBeCoveredToo) {
  EXPECT_EQ(load(43700.0, ""), "");          // 110 s of files left: the default 60 s fit
  EXPECT_NE(load(43780.0, ""), "");          // 30 s left: the default 60 s do not
  EXPECT_EQ(load(43780.0, "20"), "");        // 20 s asked for: they fit
  EXPECT_NE(load(43780.0, "40"), "");        // 40 s asked for: they do not
}

}  // namespace
}  // namespace terrlab::runner

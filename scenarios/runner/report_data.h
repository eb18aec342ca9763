#pragma once
/// The data behind the report's figures that the tidy CSV files do not hold, written beside them from
/// record.mcap and the scenario's terrain (DESIGN.md section 8):
///   dtm_grid.csv            the DTM the filters carry, thinned to about 300 x 300 nodes (hillshade)
///   snapshot_<est>.csv      up to four FilterSnapshots per estimator spread over the run: PMF density
///                           cells (those above 1e-3 of the peak) or the particle cloud, as lat/lon + value
///   residuals_<sensor>.csv  each beam's measured bottom depth minus the DTM at its footprint, with the
///                           footprint placed by the true pose (sensor + DTM errors) and by the navigation
///                           (what the filters see: also the navigation error); at most ~20,000 beams
#include <filesystem>

namespace terrlab::runner {

/// Throws std::runtime_error (or config::Error for the terrain) naming the file. Relative terrain paths
/// of scenario_file are resolved against base_dir. Without a terrain section only the snapshots are written.
void write_report_data(const std::filesystem::path& run_dir, const std::filesystem::path& scenario_file,
                       const std::filesystem::path& base_dir);

}  // namespace terrlab::runner

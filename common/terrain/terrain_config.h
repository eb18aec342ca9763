#pragma once

/// The scenario's `terrain:` section (DESIGN.md §7): where the true terrain comes from (what sensors
/// and the hull hit) and how the DTM the filters carry is made from it or read from a survey, for example
///
///   terrain:
///     truth: {source: file, path: [tiles/*.tif], nodata: land}    # or source: synthetic, synthetic: {...}
///     dtm: {from: truth, spacing_m: 10, node_std_m: 0.5, interpolation: bilinear}   # or from: file, path: ...
///
/// Every key with its type, default, unit, range and meaning: `terrlab scenario keys terrain` (declared once
/// in terrain_keys.cc; read_terrain_config reads only those). What some of them mean:
/// - truth.path, dtm.path: one raster or a list, '*' and '?' allowed in the file name; tiles in other CRSs
///   or resolutions are layers, finer data wins (raster_layers.h).
/// - truth.nodata, what the truth's nodes without data (land, survey gaps) are: error, a truth with holes is
///   a config error; land, solid land at land_elevation_m above the datum (hull contact, rays hit it); fill,
///   from truth.background where it has data, then GDAL's FillNodata.
/// - dtm.grid (from: file): native uses a survey in a projected CRS (UTM, polar stereographic, ...; not Web
///   Mercator) of one layer in its own cell lattice (native_grid.h); others, or with spacing_m, are
///   resampled onto the local grid.
/// - dtm.background fills the DTM's holes (inside its footprint) from a coarser DTM with its larger node std.
///
/// The filters' DTM keeps its holes (land, gaps of the survey): a DTM made from a truth with holes
/// is made from the truth as surveyed, before its nodata policy, so the filters never read land or
/// a smooth fill as a measured depth. Only dtm.background fills it.
///
/// Relative paths are relative to the folder of the YAML file the key was read from (the scenario
/// file; for a --set value or a document not read from a file: the current directory), unless the
/// caller passes an explicit base directory. TerrainConfig holds them resolved (absolute, globs
/// expanded, sorted), so it can be handed to another process as is.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/config/config.h"
#include "common/terrain/grid.h"
#include "common/terrain/make_map.h"
#include "common/terrain/map.h"
#include "common/terrain/synthetic_seabed.h"

namespace terrlab::terrain {

enum class TruthSource { kSynthetic, kFile };
enum class DtmSource { kTruth, kFile };
/// `terrain.truth.nodata`.
enum class NodataPolicy { kError, kLand, kFill };
const char* to_string(NodataPolicy p);

/// `terrain.truth`.
struct TruthConfig {
  TruthSource source = TruthSource::kSynthetic;
  std::vector<std::filesystem::path> paths;  ///< file: existing files, absolute, globs expanded
  std::optional<double> spacing_m;           ///< file: node spacing; default native
  /// Frame origin; synthetic default below, file default the raster centre.
  std::optional<double> origin_lat_deg;
  std::optional<double> origin_lon_deg;
  SyntheticSeabedSpec synthetic;
  std::string where;  ///< "file:line" of `synthetic` or `path`, for errors found when building
  NodataPolicy nodata = NodataPolicy::kError;
  double land_elevation_m = kDefaultLandElevationM;        ///< land: above the datum (depth = -this)
  std::vector<std::filesystem::path> background_paths;     ///< fill: optional coarser raster(s)
  std::string nodata_where;  ///< "file:line" of `nodata` (or of the section), for the hole check

  static constexpr double kDefaultLandElevationM = 2.0;
};

/// `terrain.dtm`.
struct DtmConfig {
  DtmSource from = DtmSource::kTruth;
  std::vector<std::filesystem::path> paths;  ///< file: existing files, absolute, globs expanded
  std::optional<double> spacing_m;           ///< truth: default 10 m; file: default native
  double node_std_m = 0.5;
  double node_correlation = 0.0;
  Interpolation interpolation = Interpolation::kBilinear;
  std::string where;  ///< "file:line" of `path` (file) or of the section, for errors found when building
  std::vector<std::filesystem::path> background_paths;  ///< optional coarser DTM for the holes
  double background_node_std_m = kDefaultBackgroundNodeStdM;
  std::string background_where;
  /// file: use a projected survey in its own grid (grid: native, the default, and no spacing_m).
  bool native_grid = true;

  /// DTM spacing used with from: truth.
  static constexpr double kDefaultSpacingM = 10.0;
  static constexpr double kDefaultBackgroundNodeStdM = 2.0;
};

struct TerrainConfig {
  TruthConfig truth;
  DtmConfig dtm;

  /// Origin of a synthetic truth when the scenario gives none (Monterey Bay).
  static constexpr double kDefaultOriginLatDeg = 36.8;
  static constexpr double kDefaultOriginLonDeg = -121.82;
};

/// Reads and validates `terrain:` (unknown keys, wrong types, bad values, missing or unmatched
/// files are config::Error "FILE:LINE: key 'terrain.truth.path': ..."). Relative paths: against the
/// folder of the file the key came from (see the header comment).
TerrainConfig read_terrain_config(terrlab::config::Section terrain);
/// As above, relative paths against `base_dir` (e.g. when the section came from a generated file).
TerrainConfig read_terrain_config(terrlab::config::Section terrain, const std::filesystem::path& base_dir);

/// The true terrain (what sensors and the hull hit), in its local N/E/D frame. Deterministic from
/// (config, seed): synthetic relief from RandomStream(seed, "terrain/truth"), or the file(s)
/// mosaicked and gridded, with truth.nodata applied (no holes left). Throws config::Error (naming
/// the section's file:line) when the files cannot be read or mosaicked, the synthetic relief comes
/// out above the surface, or the truth has holes with nodata: error (naming 'terrain.truth.nodata'
/// and how many nodes) or holes a fill could not reach.
std::shared_ptr<const Grid> build_truth(const TerrainConfig& config, std::uint64_t scenario_seed);

/// The true terrain as surveyed: like build_truth but before truth.nodata (holes kept as NaN).
std::shared_ptr<const Grid> build_truth_as_surveyed(const TerrainConfig& config, std::uint64_t scenario_seed);

/// What the scenario loader checks before any process starts: builds the truth of a file source
/// (so holes with nodata: error, unreadable background files and unfillable holes are exit-2
/// errors naming the key) and reads the DTM's background files; a native DTM (dtm.grid) is built, so
/// a transform that does not fit is an error before any process starts. Synthetic truths are not built.
/// Returns the truth it built (file sources), null otherwise.
std::shared_ptr<const Grid> validate_terrain(const TerrainConfig& config);

/// The DTM grid the filters carry (never the truth itself unless dtm.from: truth with node_std_m: 0),
/// noise from RandomStream(seed, "terrain/dtm"). A DTM from a file is laid in the truth's frame
/// (same origin), so N/E positions mean the same in both. From a file truth with a nodata policy
/// the DTM is simulated from the truth as surveyed (holes kept; the files are read again); then
/// dtm.background fills its holes. Throws config::Error like build_truth.
std::shared_ptr<const Grid> build_dtm(const TerrainConfig& config, const Grid& truth, std::uint64_t scenario_seed);

/// The Map plug-in of dtm.interpolation over the DTM, with dtm.node_correlation as its error model.
/// A DTM from a file in a projected CRS (dtm.grid native, no spacing_m) is used in its own grid
/// instead (native_grid.h; the files are read again, dtm.background fills its holes in the file's
/// cells), in `dtm`'s frame; a mosaic of layers with a projected one becomes a LayeredMap (each
/// projected layer native, finest first; the background fills the coarsest layer's holes). `how`
/// (if given) then says so, with the transform's error.
/// Throws config::Error like build_dtm.
std::unique_ptr<Map> build_dtm_map(const TerrainConfig& config, std::shared_ptr<const Grid> dtm,
                                   std::string* how = nullptr);

}  // namespace terrlab::terrain

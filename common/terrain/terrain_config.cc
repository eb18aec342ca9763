#include "common/terrain/terrain_config.h"

#include <algorithm>
#include <cmath>
#include <fnmatch.h>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <utility>

#include "common/config/readers.h"
#include "common/core/random_stream.h"
#include "common/terrain/dtm_simulator.h"
#include "common/terrain/gdal_raster.h"
#include "common/terrain/native_grid.h"
#include "common/terrain/raster_layers.h"
#include "common/terrain/nodata_fill.h"
#include "common/terrain/raster_to_grid.h"
#include "common/terrain/terrain_error.h"
#include "common/terrain/terrain_keys.h"

namespace terrlab::terrain {
namespace {

namespace fs = std::filesystem;
using config::Section;

/// The folder of the file `where` ("dir/file.yaml:12") names, or the current directory for a
/// --set value or a name that is not an existing file.
fs::path folder_of(const std::string& where) {
  if (where.rfind("--set", 0) == 0) return fs::current_path();
  const auto colon = where.rfind(':');
  const fs::path file = colon == std::string::npos ? fs::path(where) : fs::path(where.substr(0, colon));
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return fs::current_path();
  return fs::absolute(file).parent_path();
}

bool has_wildcard(const std::string& s) { return s.find_first_of("*?[") != std::string::npos; }

/// One path entry resolved against `base`: an existing file, or the sorted files its file-name
/// pattern matches (wildcards in the last component only). Errors name the entry.
std::vector<fs::path> resolve_entry(const Section& sec, const std::string& entry, const fs::path& base) {
  fs::path p(entry);
  if (p.is_relative()) p = base / p;
  p = p.lexically_normal();
  std::error_code ec;
  const std::string name = p.filename().string();
  if (!has_wildcard(name)) {
    if (has_wildcard(p.parent_path().string())) sec.fail("path", "wildcards only in the file name, got '" + entry + "'");
    if (!fs::exists(p, ec)) sec.fail("path", "no such file: " + p.string());
    if (!fs::is_regular_file(p, ec)) sec.fail("path", "not a regular file: " + p.string());
    return {p};
  }
  if (!fs::is_directory(p.parent_path(), ec)) sec.fail("path", "no such folder: " + p.parent_path().string());
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(p.parent_path(), ec)) {
    if (e.is_regular_file(ec) && ::fnmatch(name.c_str(), e.path().filename().c_str(), 0) == 0) out.push_back(e.path());
  }
  if (out.empty()) sec.fail("path", "no file matches '" + p.string() + "'");
  std::sort(out.begin(), out.end());
  return out;
}

/// `path`: one string or a list of strings, resolved; required (the caller asks only when needed).
std::vector<fs::path> read_paths(Section& sec, const std::optional<fs::path>& base_dir) {
  if (!sec.has("path")) sec.fail("path", "missing required key (a file or a list of files)");
  const fs::path base = base_dir ? fs::absolute(*base_dir) : folder_of(sec.where("path"));
  const YAML::Node n = sec.node("path");
  std::vector<std::string> entries;
  if (n.IsScalar()) {
    entries.push_back(n.Scalar());
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) {
      if (!n[i].IsScalar()) sec.fail("path", "expected a file name, got a " + std::string(n[i].IsMap() ? "map" : "list") + " at index " + std::to_string(i));
      entries.push_back(n[i].Scalar());
    }
  } else {
    sec.fail("path", "expected a file name or a list of file names");
  }
  if (entries.empty()) sec.fail("path", "empty list of files");
  std::vector<fs::path> out;
  for (const std::string& e : entries) {
    if (e.empty()) sec.fail("path", "empty file name");
    for (fs::path& p : resolve_entry(sec, e, base)) {
      if (std::find(out.begin(), out.end(), p) == out.end()) out.push_back(std::move(p));
    }
  }
  return out;
}

NorthEast read_point(Section sec) {
  NorthEast p;
  sec.require("north_m", p.north_m);
  sec.require("east_m", p.east_m);
  sec.finish();
  return p;
}

NorthEastBounds read_region(Section parent) {
  if (!parent.has("region")) parent.fail("region", "missing required key ({north_min_m, north_max_m, east_min_m, east_max_m})");
  Section sec = parent.section("region");
  NorthEastBounds b;
  sec.require("north_min_m", b.north_min_m);
  sec.require("north_max_m", b.north_max_m);
  sec.require("east_min_m", b.east_min_m);
  sec.require("east_max_m", b.east_max_m);
  if (b.north_max_m <= b.north_min_m) sec.fail("north_max_m", "must be > north_min_m");
  if (b.east_max_m <= b.east_min_m) sec.fail("east_max_m", "must be > east_min_m");
  sec.finish();
  return b;
}

SyntheticSeabedSpec read_synthetic(Section sec) {
  SyntheticSeabedSpec s;
  sec.get("size_north_m", s.size_north_m);
  sec.get("size_east_m", s.size_east_m);
  sec.get("spacing_m", s.spacing_m);
  if (s.spacing_m > std::min(s.size_north_m, s.size_east_m) / 2.0) {
    sec.fail("spacing_m", "must give at least 3x3 nodes over the size");
  }
  sec.get("base_depth_m", s.base_depth_m);
  sec.get("slope_north", s.slope_north);
  sec.get("slope_east", s.slope_east);
  {
    Section f = sec.section("fractal");
    f.get("amplitude_m", s.fractal.amplitude_m);
    f.get("roughness", s.fractal.roughness);
    f.get("wavelength_m", s.fractal.wavelength_m);
    f.finish();
  }
  config::read_entries(sec.list("seamounts"), s.seamounts, [](Section& e, Seamount& m) {
    e.get("north_m", m.north_m);
    e.get("east_m", m.east_m);
    e.get("height_m", m.height_m);
    e.get("radius_m", m.radius_m);
  });
  config::read_entries(sec.list("canyons"), s.canyons, [](Section& e, Canyon& c) {
    if (!e.has("start")) e.fail("start", "missing required key ({north_m, east_m})");
    if (!e.has("end")) e.fail("end", "missing required key ({north_m, east_m})");
    c.start = read_point(e.section("start"));
    c.end = read_point(e.section("end"));
    e.get("depth_m", c.depth_m);
    e.get("width_m", c.width_m);
  });
  config::read_entries(sec.list("ridge_fields"), s.ridge_fields, [](Section& e, RidgeField& r) {
    r.region = read_region(e);
    e.get("count", r.count);
    e.get("height_m", r.height_m);
    e.get("width_m", r.width_m);
  });
  config::read_entries(sec.list("plains"), s.plains, [](Section& e, FlatPlain& p) {
    p.region = read_region(e);
    e.get("depth_m", p.depth_m);
    e.get("taper_m", p.taper_m);
  });
  config::read_entries(sec.list("parallel_ridges"), s.parallel_ridges, [](Section& e, ParallelRidges& p) {
    p.region = read_region(e);
    e.get("depth_m", p.depth_m);
    e.get("amplitude_m", p.amplitude_m);
    e.get("wavelength_m", p.wavelength_m);
    config::get_deg(e, "azimuth_deg", p.azimuth_rad);
    e.get("taper_m", p.taper_m);
  });
  sec.finish();
  return s;
}

void read_origin(Section parent, TruthConfig& t) {
  if (!parent.has("origin")) return;
  Section o = parent.section("origin");
  o.require("lat_deg", t.origin_lat_deg);
  o.require("lon_deg", t.origin_lon_deg);
  o.finish();
}

TerrainConfig read(Section section, const std::optional<fs::path>& base_dir) {
  Section terrain = section.with_keys(terrain_keys());
  TerrainConfig c;
  {
    Section t = terrain.section("truth");
    std::string source = "synthetic";
    t.get("source", source);
    c.truth.source = source == "file" ? TruthSource::kFile : TruthSource::kSynthetic;
    read_origin(t, c.truth);
    c.truth.nodata_where = t.where("nodata");
    if (c.truth.source == TruthSource::kSynthetic) {
      for (const char* key : {"nodata", "land_elevation_m", "background"}) {
        if (t.has(key)) t.fail(key, "only with source: file (a synthetic truth has no holes)");
      }
      if (t.has("path")) t.fail("path", "only with source: file");
      if (t.has("spacing_m")) t.fail("spacing_m", "only with source: file (synthetic: use synthetic.spacing_m)");
      c.truth.where = t.where("synthetic");
      c.truth.synthetic = read_synthetic(t.section("synthetic"));
    } else {
      if (t.has("synthetic")) t.fail("synthetic", "only with source: synthetic");
      c.truth.where = t.where("path");
      c.truth.paths = read_paths(t, base_dir);
      t.get("spacing_m", c.truth.spacing_m);
      std::string nodata = "error";
      t.get("nodata", nodata);
      c.truth.nodata = nodata == "land" ? NodataPolicy::kLand : nodata == "fill" ? NodataPolicy::kFill : NodataPolicy::kError;
      // Read (and so written into the resolved scenario) only with land, so the participants' copies
      // of the section stay valid.
      if (c.truth.nodata == NodataPolicy::kLand) {
        t.get("land_elevation_m", c.truth.land_elevation_m);
      } else if (t.has("land_elevation_m")) {
        t.fail("land_elevation_m", "only with nodata: land");
      }
      if (t.has("background")) {
        if (c.truth.nodata != NodataPolicy::kFill) t.fail("background", "only with nodata: fill");
        Section b = t.section("background");
        c.truth.background_paths = read_paths(b, base_dir);
        b.finish();
      }
    }
    t.finish();
  }
  {
    Section d = terrain.section("dtm");
    std::string from = "truth";
    d.get("from", from);
    c.dtm.from = from == "file" ? DtmSource::kFile : DtmSource::kTruth;
    c.dtm.where = d.where(c.dtm.from == DtmSource::kFile ? "path" : "");
    if (c.dtm.from == DtmSource::kFile) {
      c.dtm.paths = read_paths(d, base_dir);
    } else if (d.has("path")) {
      d.fail("path", "only with from: file");
    }
    if (d.has("spacing_m") || c.dtm.from == DtmSource::kTruth) {
      double spacing = DtmConfig::kDefaultSpacingM;
      d.get("spacing_m", spacing);
      c.dtm.spacing_m = spacing;
    }
    d.get("node_std_m", c.dtm.node_std_m);
    d.get("node_correlation", c.dtm.node_correlation);
    std::string interpolation = "bilinear";
    d.get("interpolation", interpolation);
    c.dtm.interpolation = parse_interpolation(interpolation);
    if (d.has("grid")) {
      if (c.dtm.from != DtmSource::kFile) d.fail("grid", "only with from: file");
      std::string grid = "native";
      d.get("grid", grid);
      if (grid == "native" && d.has("spacing_m")) {
        d.fail("grid", "native uses the file's own cells; remove spacing_m, or set grid: resampled");
      }
      c.dtm.native_grid = grid == "native";
    }
    if (c.dtm.from == DtmSource::kFile && d.has("spacing_m")) c.dtm.native_grid = false;
    if (c.dtm.from != DtmSource::kFile) c.dtm.native_grid = false;
    if (d.has("background")) {
      c.dtm.background_where = d.where("background");
      Section b = d.section("background");
      c.dtm.background_paths = read_paths(b, base_dir);
      b.get("node_std_m", c.dtm.background_node_std_m);
      b.finish();
    }
    d.finish();
  }
  terrain.finish();
  return c;
}

[[noreturn]] void rethrow_as_config(const std::string& where, const std::string& key, const std::exception& e) {
  throw config::Error(where + ": key '" + key + "': " + e.what());
}

GridFromRasterOptions raster_options(std::optional<double> spacing_m, std::optional<GeoPoint> origin) {
  GridFromRasterOptions o;
  o.spacing_m = spacing_m;
  o.origin = origin;
  return o;
}

/// A length for messages: up to millimetres, no trailing zeros.
std::string metres(double v) {
  std::ostringstream o;
  o << std::round(v * 1000.0) / 1000.0;
  return o.str();
}

std::vector<std::string> as_strings(const std::vector<fs::path>& paths) {
  std::vector<std::string> out;
  out.reserve(paths.size());
  for (const auto& p : paths) out.push_back(p.string());
  return out;
}

}  // namespace

TerrainConfig read_terrain_config(Section terrain) { return read(std::move(terrain), std::nullopt); }

TerrainConfig read_terrain_config(Section terrain, const fs::path& base_dir) {
  return read(std::move(terrain), base_dir);
}

const char* to_string(NodataPolicy p) {
  switch (p) {
    case NodataPolicy::kError: return "error";
    case NodataPolicy::kLand: return "land";
    case NodataPolicy::kFill: return "fill";
  }
  return "?";
}

std::shared_ptr<const Grid> build_truth_as_surveyed(const TerrainConfig& config, std::uint64_t scenario_seed) {
  const TruthConfig& t = config.truth;
  std::optional<GeoPoint> origin;
  if (t.origin_lat_deg && t.origin_lon_deg) origin = GeoPoint{deg_to_rad(*t.origin_lat_deg), deg_to_rad(*t.origin_lon_deg)};
  if (t.source == TruthSource::kSynthetic) {
    RandomStream stream(scenario_seed, "terrain/truth");
    const GeoPoint o = origin.value_or(GeoPoint{deg_to_rad(TerrainConfig::kDefaultOriginLatDeg),
                                                deg_to_rad(TerrainConfig::kDefaultOriginLonDeg)});
    try {
      return std::make_shared<const Grid>(make_synthetic_seabed(t.synthetic, o, stream.next_u64()));
    } catch (const std::invalid_argument& e) {
      rethrow_as_config(t.where, "terrain.truth.synthetic", e);
    }
  }
  try {
    const std::vector<Raster> layers = read_raster_layers(as_strings(t.paths));
    return std::make_shared<const Grid>(layers_to_grid(layers, raster_options(t.spacing_m, origin)));
  } catch (const TerrainError& e) {
    rethrow_as_config(t.where, "terrain.truth.path", e);
  } catch (const std::invalid_argument& e) {
    rethrow_as_config(t.where, "terrain.truth", e);
  }
}

std::shared_ptr<const Grid> build_truth(const TerrainConfig& config, std::uint64_t scenario_seed) {
  auto surveyed = build_truth_as_surveyed(config, scenario_seed);
  const TruthConfig& t = config.truth;
  const std::size_t holes = surveyed->nodata_count();
  if (holes == 0) return surveyed;
  const std::string counted = std::to_string(holes) + " of " + std::to_string(surveyed->geometry().node_count()) +
                              " nodes without data";
  if (t.nodata == NodataPolicy::kError) {
    throw config::Error(t.nodata_where + ": key 'terrain.truth.nodata': the truth (" + surveyed->source() + ") has " +
                        counted + " (land or survey gaps) and nodata is 'error'; set terrain.truth.nodata to "
                        "'land' (solid land at land_elevation_m) or 'fill' (background raster, then a smooth fill)");
  }
  Grid grid = *surveyed;
  std::string how;
  if (t.nodata == NodataPolicy::kLand) {
    fill_nodata_constant(grid, static_cast<float>(-t.land_elevation_m));
    how = "land at +" + metres(t.land_elevation_m) + " m";
  } else {
    std::size_t from_background = 0;
    if (!t.background_paths.empty()) {
      try {
        from_background = fill_nodata_from_background(grid, read_rasters(as_strings(t.background_paths)));
      } catch (const TerrainError& e) {
        rethrow_as_config(t.nodata_where, "terrain.truth.background.path", e);
      }
    }
    std::size_t smooth = 0;
    try {
      smooth = fill_nodata_smooth(grid);
    } catch (const TerrainError& e) {
      rethrow_as_config(t.nodata_where, "terrain.truth.nodata", e);
    }
    if (grid.nodata_count() > 0) {
      throw config::Error(t.nodata_where + ": key 'terrain.truth.nodata': the fill left " +
                          std::to_string(grid.nodata_count()) + " nodes without data");
    }
    how = "filled: " + std::to_string(from_background) + " from background, " + std::to_string(smooth) + " smooth";
  }
  grid.set_source(surveyed->source() + " (" + counted + ", " + how + ")");
  return std::make_shared<const Grid>(std::move(grid));
}

namespace {
std::unique_ptr<Map> native_dtm_map(const TerrainConfig& config, const LocalFrame& frame, std::string* how);
}  // namespace

std::shared_ptr<const Grid> validate_terrain(const TerrainConfig& config) {
  // A file truth does not depend on the seed.
  std::shared_ptr<const Grid> truth;
  if (config.truth.source == TruthSource::kFile) truth = build_truth(config, 0);
  if (!config.dtm.background_paths.empty()) {
    try {
      read_rasters(as_strings(config.dtm.background_paths));
    } catch (const TerrainError& e) {
      rethrow_as_config(config.dtm.background_where, "terrain.dtm.background.path", e);
    }
  }
  // A native DTM's transform is fitted and checked against PROJ now, not when terrain_nav starts.
  if (config.dtm.from == DtmSource::kFile && config.dtm.native_grid) {
    const TruthConfig& t = config.truth;
    const LocalFrame frame =
        truth ? truth->frame()
              : LocalFrame(GeoPoint{deg_to_rad(t.origin_lat_deg.value_or(TerrainConfig::kDefaultOriginLatDeg)),
                                    deg_to_rad(t.origin_lon_deg.value_or(TerrainConfig::kDefaultOriginLonDeg))});
    (void)native_dtm_map(config, frame, nullptr);
  }
  return truth;
}

std::shared_ptr<const Grid> build_dtm(const TerrainConfig& config, const Grid& truth, std::uint64_t scenario_seed) {
  const DtmConfig& d = config.dtm;
  RandomStream stream(scenario_seed, "terrain/dtm");
  Grid dtm;
  if (d.from == DtmSource::kTruth) {
    DtmSimSpec spec;
    spec.spacing_m = d.spacing_m.value_or(DtmConfig::kDefaultSpacingM);
    spec.node_std_m = d.node_std_m;
    spec.node_correlation = d.node_correlation;
    // The filters' DTM keeps the survey's holes: simulate it from the truth before its nodata policy.
    std::shared_ptr<const Grid> surveyed;
    if (config.truth.source == TruthSource::kFile && config.truth.nodata != NodataPolicy::kError) {
      surveyed = build_truth_as_surveyed(config, scenario_seed);
    }
    try {
      dtm = simulate_dtm(surveyed ? *surveyed : truth, spec, stream.next_u64());
    } catch (const std::invalid_argument& e) {
      rethrow_as_config(d.where, "terrain.dtm", e);
    }
  } else {
    try {
      const std::vector<Raster> layers = read_raster_layers(as_strings(d.paths));
      GridFromRasterOptions o = raster_options(d.spacing_m, truth.frame().origin());
      o.node_std_m = d.node_std_m;
      dtm = layers_to_grid(layers, o);
    } catch (const TerrainError& e) {
      rethrow_as_config(d.where, "terrain.dtm.path", e);
    } catch (const std::invalid_argument& e) {
      rethrow_as_config(d.where, "terrain.dtm", e);
    }
  }
  if (!d.background_paths.empty() && dtm.nodata_count() > 0) {
    try {
      const std::size_t holes = dtm.nodata_count();
      const std::size_t filled = fill_nodata_from_background(dtm, read_rasters(as_strings(d.background_paths)),
                                                             static_cast<float>(d.background_node_std_m));
      dtm.set_source(dtm.source() + " (" + std::to_string(filled) + " of " + std::to_string(holes) +
                     " holes from the background, std " + metres(d.background_node_std_m) + " m)");
    } catch (const TerrainError& e) {
      rethrow_as_config(d.background_where, "terrain.dtm.background.path", e);
    }
  }
  return std::make_shared<const Grid>(std::move(dtm));
}

namespace {

/// The native map of a file DTM (see build_dtm_map), or null when the DTM is not used natively.
std::unique_ptr<Map> native_dtm_map(const TerrainConfig& config, const LocalFrame& frame, std::string* how) {
  const DtmConfig& d = config.dtm;
  if (d.from != DtmSource::kFile || !d.native_grid) return nullptr;
  MapErrorModel model;
  model.node_correlation = d.node_correlation;
  std::vector<Raster> layers;
  try {
    layers = read_raster_layers(as_strings(d.paths));
  } catch (const TerrainError& e) {
    rethrow_as_config(d.where, "terrain.dtm.path", e);
  }
  if (layers.size() > 1) {
    // A mosaic of layers: each projected layer in its own grid, finest first (LayeredMap); the
    // background fills the coarsest layer's holes.
    if (std::none_of(layers.begin(), layers.end(), [](const Raster& r) { return native_grid_refusal(r).empty(); })) {
      return nullptr;
    }
    try {
      if (!d.background_paths.empty() && layers.back().nodata_count() > 0) {
        fill_raster_from_background(layers.back(), read_rasters(as_strings(d.background_paths)),
                                    static_cast<float>(d.background_node_std_m), static_cast<float>(d.node_std_m));
      }
    } catch (const TerrainError& e) {
      rethrow_as_config(d.background_where, "terrain.dtm.background.path", e);
    }
    try {
      std::string layered;
      auto map = make_layered_map(layers, frame, d.interpolation, model, d.node_std_m, &layered);
      if (how != nullptr) *how = "layered map: " + layered;
      return map;
    } catch (const TerrainError& e) {
      rethrow_as_config(d.where, "terrain.dtm.path", e);
    }
  }
  if (!native_grid_refusal(layers.front()).empty()) return nullptr;
  Raster& raster = layers.front();
  if (!d.background_paths.empty() && raster.nodata_count() > 0) {
    try {
      fill_raster_from_background(raster, read_rasters(as_strings(d.background_paths)),
                                  static_cast<float>(d.background_node_std_m), static_cast<float>(d.node_std_m));
    } catch (const TerrainError& e) {
      rethrow_as_config(d.background_where, "terrain.dtm.background.path", e);
    }
  }
  try {
    NativeMapReport report;
    auto map = make_native_map(raster, frame, d.interpolation, model, d.node_std_m, &report);
    if (how != nullptr) {
      std::ostringstream o;
      o << "native grid of " << raster.source << " (" << raster.width << " x " << raster.height << " cells, "
        << report.crs_name << "; local N/E to the CRS by a degree-" << report.transform_degree << " polynomial, "
        << report.transform_max_error_m * 1e3 << " mm from PROJ at most)";
      *how = o.str();
    }
    return map;
  } catch (const TerrainError& e) {
    rethrow_as_config(d.where, "terrain.dtm.path", e);
  }
}

}  // namespace

std::unique_ptr<Map> build_dtm_map(const TerrainConfig& config, std::shared_ptr<const Grid> dtm, std::string* how) {
  if (how != nullptr) how->clear();
  if (auto native = native_dtm_map(config, dtm->frame(), how)) return native;
  MapErrorModel model;
  model.node_correlation = config.dtm.node_correlation;
  return make_map(std::move(dtm), config.dtm.interpolation, model);
}

}  // namespace terrlab::terrain

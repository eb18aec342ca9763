#include "common/terrain/terrain_keys.h"

namespace terrlab::terrain {
namespace {

using config::Key;

/// A point of the synthetic relief (read_point in terrain_config.cc): each end of a canyon.
const config::KeyTable& point_keys() {
  static const config::KeyTable table("terrain point", {
      Key::of<double>("north_m", "m").required().doc("north of the origin"),
      Key::of<double>("east_m", "m").required().doc("east of the origin"),
  });
  return table;
}

/// A region of the synthetic relief (read_region): where a ridge field, a plain or parallel ridges lie.
const config::KeyTable& region_keys() {
  static const config::KeyTable table("terrain region", {
      Key::of<double>("north_min_m", "m").required().doc("south edge"),
      Key::of<double>("north_max_m", "m").required().doc("north edge"),
      Key::of<double>("east_min_m", "m").required().doc("west edge"),
      Key::of<double>("east_max_m", "m").required().doc("east edge"),
  });
  return table;
}

}  // namespace

const config::KeyTable& terrain_keys() {
  using config::Check;
  const Check positive = Check::positive();
  const Check non_negative = Check::non_negative();
  const Check size_m{0.0, 10000.0, true, false, {}};
  const std::string paths = "path|[path]";
  const std::string synthetic = "truth.synthetic.";
  static const config::KeyTable table("terrain", {
      Key::map("truth").doc("the true terrain: what the sensors and the hull hit"),
      Key::of<std::string>("truth.source").def("synthetic").check(Check::choices({"synthetic", "file"}))
          .doc("synthetic relief, or GDAL rasters"),
      Key::map("truth.origin").doc("the frame origin (absent: 36.8, -121.82 for synthetic; the raster centre for file)"),
      Key::of<double>("truth.origin.lat_deg", "deg").required().check(Check::range(-89.0, 89.0)).doc("latitude"),
      Key::of<double>("truth.origin.lon_deg", "deg").required().check(Check::range(-180.0, 180.0)).doc("longitude"),
      Key::yaml("truth.path", paths).required().file().when("truth.source", "file")
          .doc("one raster or a list; '*' and '?' in file names; finer layers win (raster_layers.h)"),
      Key::of<double>("truth.spacing_m", "m").def_note("native").check(positive)
          .when("truth.source", "file").doc("grid spacing of the truth (absent: the raster's native ground spacing)"),
      Key::of<std::string>("truth.nodata").def("error").check(Check::choices({"error", "land", "fill"}))
          .when("truth.source", "file")
          .doc("nodes without data: an error, solid land at land_elevation_m, or filled (background, then FillNodata)"),
      Key::of<double>("truth.land_elevation_m", "m").def("2").check(Check::range(0.0, 9000.0))
          .when("truth.source", "file").when("truth.nodata", "land").doc("height of the land above the datum"),
      Key::map("truth.background").when("truth.source", "file").when("truth.nodata", "fill")
          .doc("a coarser raster (any CRS) under the survey, used first to fill it"),
      Key::yaml("truth.background.path", paths).required().file().doc("its raster(s)"),
      Key::map("truth.synthetic").when("truth.source", "synthetic").doc("the synthetic relief (synthetic_seabed.h)"),
      Key::of<double>(synthetic + "size_north_m", "m").def("4000").check(size_m).doc("extent north, centred on the origin"),
      Key::of<double>(synthetic + "size_east_m", "m").def("4000").check(size_m).doc("extent east"),
      Key::of<double>(synthetic + "spacing_m", "m").def("10").check(positive).doc("node spacing (at least 3 x 3 nodes)"),
      Key::of<double>(synthetic + "base_depth_m", "m").def("100").check(non_negative).doc("depth at the origin"),
      Key::of<double>(synthetic + "slope_north").def("0").check(Check::range(-1.0, 1.0))
          .doc("regional trend, d(depth)/d(north)"),
      Key::of<double>(synthetic + "slope_east").def("0").check(Check::range(-1.0, 1.0))
          .doc("regional trend, d(depth)/d(east)"),
      Key::map(synthetic + "fractal").doc("fractal relief (octaves of gradient noise)"),
      Key::of<double>(synthetic + "fractal.amplitude_m", "m").def("10").check(non_negative)
          .doc("relief within about +-amplitude_m (0: none)"),
      Key::of<double>(synthetic + "fractal.roughness").def("0.5").check({0.0, 1.0, false, true, {}})
          .doc("amplitude ratio between octaves: 0.5 smooth, 0.7 rough"),
      Key::of<double>(synthetic + "fractal.wavelength_m", "m").def("1500").check(positive)
          .doc("wavelength of the first octave"),
      Key::list(synthetic + "seamounts").doc("Gaussian seamounts"),
      Key::of<double>(synthetic + "seamounts[].north_m", "m").def("0").doc("centre north of the origin"),
      Key::of<double>(synthetic + "seamounts[].east_m", "m").def("0").doc("centre east of the origin"),
      Key::of<double>(synthetic + "seamounts[].height_m", "m").def("100").doc("rise above the seabed"),
      Key::of<double>(synthetic + "seamounts[].radius_m", "m").def("400").check(positive).doc("Gaussian radius"),
      Key::list(synthetic + "canyons").doc("canyons along segments"),
      Key::map(synthetic + "canyons[].start").required().keys(point_keys()).doc("one end of the axis"),
      Key::map(synthetic + "canyons[].end").required().keys(point_keys()).doc("the other end"),
      Key::of<double>(synthetic + "canyons[].depth_m", "m").def("50").doc("depth below the seabed on the axis"),
      Key::of<double>(synthetic + "canyons[].width_m", "m").def("300").check(positive).doc("full width"),
      Key::list(synthetic + "ridge_fields").doc("fields of straight ridges drawn from the seed"),
      Key::map(synthetic + "ridge_fields[].region").required().keys(region_keys())
          .doc("where: north_min_m, north_max_m, east_min_m, east_max_m"),
      Key::of<int>(synthetic + "ridge_fields[].count").def("8").check(Check::range(0, 10000)).doc("number of ridges"),
      Key::of<double>(synthetic + "ridge_fields[].height_m", "m").def("20").doc("rise of each ridge"),
      Key::of<double>(synthetic + "ridge_fields[].width_m", "m").def("150").check(positive)
          .doc("cross-section width (Gaussian of std width_m / 4)"),
      Key::list(synthetic + "plains").doc("flat plains replacing the relief (a hard case for TRN)"),
      Key::map(synthetic + "plains[].region").required().keys(region_keys())
          .doc("where: north_min_m, north_max_m, east_min_m, east_max_m"),
      Key::of<double>(synthetic + "plains[].depth_m", "m").def("100").check(non_negative).doc("depth of the plain"),
      Key::of<double>(synthetic + "plains[].taper_m", "m").def("100").check(non_negative).doc("blend at the border"),
      Key::list(synthetic + "parallel_ridges").doc("self-similar parallel ridges replacing the relief (a hard case)"),
      Key::map(synthetic + "parallel_ridges[].region").required().keys(region_keys())
          .doc("where: north_min_m, north_max_m, east_min_m, east_max_m"),
      Key::of<double>(synthetic + "parallel_ridges[].depth_m", "m").def("100").check(non_negative).doc("mean depth"),
      Key::of<double>(synthetic + "parallel_ridges[].amplitude_m", "m").def("5").check(non_negative)
          .doc("depth_m + amplitude_m sin(2 pi x / wavelength_m)"),
      Key::of<double>(synthetic + "parallel_ridges[].wavelength_m", "m").def("200").check(positive)
          .doc("distance between ridges"),
      Key::of<double>(synthetic + "parallel_ridges[].azimuth_deg", "deg").def("0").check(Check::range(-360.0, 360.0))
          .doc("direction x is measured along (the ridges run across it)"),
      Key::of<double>(synthetic + "parallel_ridges[].taper_m", "m").def("100").check(non_negative).doc("blend at the border"),
      Key::map("dtm").doc("the DTM the filters carry: made from the truth, or a survey read as is"),
      Key::of<std::string>("dtm.from").def("truth").check(Check::choices({"truth", "file"}))
          .doc("truth: resampled with node noise (the DTM simulator); file: a survey"),
      Key::yaml("dtm.path", paths).required().file().when("dtm.from", "file").doc("the survey: one raster or a list"),
      Key::of<double>("dtm.spacing_m", "m").def_note("10 or native").check(positive)
          .doc("DTM node spacing (from truth: 10; from file: the raster's native spacing)"),
      Key::of<double>("dtm.node_std_m", "m").def("0.5").check(non_negative)
          .doc("from truth: noise added and stored; from file: the stored accuracy only"),
      Key::of<double>("dtm.node_correlation").def("0").check({0.0, 1.0, false, true, {}})
          .doc("correlation of neighbouring node errors"),
      Key::of<std::string>("dtm.interpolation").def("bilinear").check(Check::choices({"nearest", "bilinear", "bicubic"}))
          .doc("the Map plug-in"),
      Key::of<std::string>("dtm.grid").def_note("native").check(Check::choices({"native", "resampled"})).when("dtm.from", "file")
          .doc("native: a projected one-layer survey in its own cells (native_grid.h), resampled with spacing_m"),
      Key::map("dtm.background").doc("fills the DTM's holes inside its footprint from a coarser DTM"),
      Key::yaml("dtm.background.path", paths).required().file().doc("its raster(s)"),
      Key::of<double>("dtm.background.node_std_m", "m").def("2").check(non_negative).doc("its node std"),
  });
  return table;
}

}  // namespace terrlab::terrain

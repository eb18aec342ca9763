#pragma once
/// Native grids: a DTM in a projected CRS (UTM, polar stereographic, Lambert, ...) used in its own
/// cell lattice, so the Map's values at the file's nodes are the file's values (no resampling onto
/// the local N/E grid). Queries stay in the local N/E frame: positions go to the CRS through a
/// polynomial fitted to GDAL/PROJ (OGRCoordinateTransformation) over the map's extent and checked
/// against PROJ at load time (max error reported, 0.05 mm by default); gradients come back to local
/// north/east through the transform's Jacobian (grid convergence rotates the axes, the scale factor
/// scales them). Geographic and Web Mercator rasters stay on the resampled path (raster_to_grid.h).

#include <array>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "common/terrain/grid.h"
#include "common/terrain/make_map.h"
#include "common/terrain/map.h"
#include "common/terrain/raster.h"
#include "common/terrain/raster_to_grid.h"

namespace terrlab::terrain {

/// Why `raster` cannot be used in its own grid ("" if it can): it must have a projected CRS other
/// than Web Mercator and an axis-aligned geotransform.
std::string native_grid_refusal(const Raster& raster);

/// The raster's cells as a Grid in its CRS: node (row, col) at northing y = north0_m + row * dnorth_m,
/// easting x = east0_m + col * deast_m (CRS units), row 0 the south edge, column 0 the west edge,
/// the file's values exactly; the per-cell std band if any (its holes: node_std_m), else node_std_m.
/// The Grid's frame() is `frame` but its geometry is NOT in that frame: use it through NativeGridMap.
/// Throws TerrainError with native_grid_refusal's reason if the raster cannot be used natively.
Grid native_grid(const Raster& raster, const LocalFrame& frame, double node_std_m);

/// Local N/E (of a LocalFrame) -> x/y of a projected CRS, as a bivariate polynomial of total degree
/// d in normalised coordinates over a rectangle of the local frame, fitted by least squares to the
/// exact chain LocalFrame::to_geodetic (GeographicLib) + OGRCoordinateTransformation (PROJ) on a
/// Chebyshev lattice, and checked against that chain on a uniform 49 x 49 lattice (edges included):
/// the lowest degree (2..10) whose max error is within the tolerance is kept.
class LocalToProjected {
 public:
  static constexpr double kDefaultToleranceM = 5e-5;
  /// Throws TerrainError naming `what` if the CRS cannot be transformed or no degree up to 10 fits
  /// within tolerance_m (a region too large for one polynomial).
  LocalToProjected(const LocalFrame& frame, const std::string& crs_wkt, const NorthEastBounds& region,
                   const std::string& what, double tolerance_m = kDefaultToleranceM);

  /// Whether p lies in the fitted region (outside it the polynomial is not valid).
  bool inside(const NorthEast& p) const {
    return p.north_m >= region_.north_min_m && p.north_m <= region_.north_max_m && p.east_m >= region_.east_min_m &&
           p.east_m <= region_.east_max_m;
  }
  /// x (easting) and y (northing) in CRS units.
  void to_xy(const NorthEast& p, double& x, double& y) const;
  /// Jacobian d(x, y)/d(north, east): j[0] = dx/dn, j[1] = dx/de, j[2] = dy/dn, j[3] = dy/de.
  void jacobian(const NorthEast& p, std::array<double, 4>& j) const;

  /// A lattice row at fixed north: the polynomial collapsed to one variable (east), so each point of
  /// the row costs a Horner evaluation of degree d per output.
  struct Row {
    std::array<double, 11> x, y, dx_dn, dy_dn;  ///< coefficients of v^k, k = 0..degree (set by row())
    int degree = 0;
    double e_centre = 0.0, inv_half = 1.0;
  };
  void row(double north_m, Row& out) const;
  /// x, y (and the Jacobian if j != nullptr) at east_m on a Row.
  static void eval_row(const Row& r, double east_m, double& x, double& y, std::array<double, 4>* j = nullptr);

  int degree() const { return degree_; }
  double max_error_m() const { return max_error_m_; }  ///< against PROJ on the check lattice
  const NorthEastBounds& region() const { return region_; }

 private:
  double u_of(double north_m) const { return (north_m - n_centre_) * inv_half_; }
  double v_of(double east_m) const { return (east_m - e_centre_) * inv_half_; }

  NorthEastBounds region_;
  double n_centre_ = 0.0, e_centre_ = 0.0, inv_half_ = 1.0;
  double x0_ = 0.0, y0_ = 0.0;  ///< exact x, y at the centre (the polynomial fits the offsets)
  int degree_ = 0;
  /// Coefficient of u^i v^k at [i][k] (i + k <= degree), for x - x0 and y - y0.
  std::array<std::array<double, 11>, 11> cx_{}, cy_{};
  double max_error_m_ = 0.0;
};

/// A Map over a native grid (native_grid()): the interpolation kernel (nearest, bilinear or
/// bicubic, the same kernels as the local-grid plug-ins) runs on the file's lattice; positions in
/// frame() go to the CRS through LocalToProjected, gradients come back through its Jacobian.
/// Everything else as in map.h (kOutside off the raster, kNoData in its holes, const, thread-safe).
template <class Kernel>
class NativeGridMap final : public Map {
 public:
  NativeGridMap(std::shared_ptr<const Grid> native, std::shared_ptr<const LocalToProjected> transform,
                const NorthEastBounds& coverage, const MapErrorModel& model);

  std::string_view name() const override { return kernel_.name(); }
  const LocalFrame& frame() const override { return kernel_.grid().frame(); }
  NorthEastBounds coverage() const override { return coverage_; }
  using Map::query;
  MapSample query(const NorthEast& p_ne, MapFields fields = MapFields::kAll) const override;
  void query_batch(std::span<const NorthEast> points, MapFields fields, MapSamples& out) const override;
  void query_offsets(const NorthEast& centre, const OffsetGrid& offsets, MapFields fields,
                     MapSamples& out) const override;

  const Grid& native_grid() const { return kernel_.grid(); }
  const LocalToProjected& transform() const { return *transform_; }
  const Kernel& kernel() const { return kernel_; }

 private:
  MapSample at(double x, double y, const std::array<double, 4>* j, MapFields fields) const;

  Kernel kernel_;
  std::shared_ptr<const LocalToProjected> transform_;
  NorthEastBounds coverage_;
  double y0_ = 0.0, x0_ = 0.0, inv_dy_ = 1.0, inv_dx_ = 1.0;
  double snap_rows_ = 0.0, snap_cols_ = 0.0;  ///< fractional indices this far outside snap onto the edge
};

/// What make_native_map built (for logs and `terrlab map info`).
struct NativeMapReport {
  int transform_degree = 0;
  double transform_max_error_m = 0.0;  ///< polynomial vs PROJ over the map's extent
  std::string crs_name;
};

/// A NativeGridMap of the given interpolation over `raster` in `frame` (its coverage: the largest
/// N/E rectangle inside the raster's cell-centre footprint, as raster_to_grid's). Throws
/// TerrainError if the raster cannot be used natively (see native_grid_refusal) or the transform
/// does not fit.
std::unique_ptr<Map> make_native_map(const Raster& raster, const LocalFrame& frame, Interpolation interpolation,
                                     const MapErrorModel& model, double node_std_m,
                                     NativeMapReport* report = nullptr);

/// The Map of one raster as the scenario and `terrlab map query` build it: native (make_native_map)
/// when the CRS allows and allow_native, else the resampled local grid (raster_to_grid at the native
/// spacing, or only its nodes inside `window`, a query's neighbourhood).
struct FileMap {
  std::unique_ptr<Map> map;
  bool native = false;
  std::string why_resampled;  ///< native_grid_refusal, or "native grids disabled"
  NativeMapReport native_report;
};
FileMap make_file_map(const Raster& raster, const LocalFrame& frame, Interpolation interpolation,
                      const MapErrorModel& model, double node_std_m, bool allow_native = true,
                      const std::optional<NorthEastBounds>& window = std::nullopt);

/// Layers of a mosaic (raster_layers.h), finest first, as one Map: a query takes the first layer
/// that answers (finer data wins); kNoData if some layer covers the point but none has data there,
/// else kOutside. Each layer is its own Map (native for a projected layer), all in one frame.
class LayeredMap final : public Map {
 public:
  /// Throws std::invalid_argument on no layers or layers in different frames (origins).
  explicit LayeredMap(std::vector<std::unique_ptr<Map>> layers);

  std::string_view name() const override { return layers_.front()->name(); }
  const LocalFrame& frame() const override { return layers_.front()->frame(); }
  NorthEastBounds coverage() const override { return coverage_; }
  using Map::query;
  MapSample query(const NorthEast& p_ne, MapFields fields = MapFields::kAll) const override;
  void query_batch(std::span<const NorthEast> points, MapFields fields, MapSamples& out) const override;
  void query_offsets(const NorthEast& centre, const OffsetGrid& offsets, MapFields fields,
                     MapSamples& out) const override;
  const std::vector<std::unique_ptr<Map>>& layers() const { return layers_; }

 private:
  /// Fills the entries of `out` that are not kOk from the layers after the first.
  void fill_from_coarser(std::span<const NorthEast> points, MapFields fields, MapSamples& out) const;

  std::vector<std::unique_ptr<Map>> layers_;
  NorthEastBounds coverage_;
};

/// The Map of layers (finest first) in `frame`: each projected layer native (make_native_map),
/// others resampled (raster_to_grid at their native spacing); one layer: that layer's map.
/// `how` (if given) lists what each layer became.
std::unique_ptr<Map> make_layered_map(const std::vector<Raster>& layers, const LocalFrame& frame,
                                      Interpolation interpolation, const MapErrorModel& model, double node_std_m,
                                      std::string* how = nullptr);

/// Fills the raster's nodata cells from a background raster (any CRS, bilinear where it has data),
/// setting their std to std_m when given (creating the std band, node_std_m elsewhere). Returns
/// how many cells were filled.
std::size_t fill_raster_from_background(Raster& raster, const Raster& background, std::optional<float> std_m,
                                        float node_std_m);

/// How far the resampled local grid (raster_to_grid at the native spacing, origin the raster
/// centre) answers from the file's own value at the file's nodes: bilinear Map of that grid at each
/// valid cell centre (every stride-th cell, so that at most max_points are checked) minus the cell.
struct ResamplingError {
  double max_abs_m = 0.0;
  double rms_m = 0.0;
  std::size_t points = 0;
};
ResamplingError resampling_error(const Raster& raster, std::size_t max_points = 250000);

}  // namespace terrlab::terrain

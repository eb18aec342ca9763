#include "common/terrain/native_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include <Eigen/Dense>
#include <ogr_spatialref.h>

#include "common/terrain/bicubic_map.h"
#include "common/terrain/bilinear_map.h"
#include "common/terrain/gdal_session.h"
#include "common/terrain/nearest_map.h"
#include "common/terrain/raster_georef.h"
#include "common/terrain/terrain_error.h"

namespace terrlab::terrain {

namespace {

constexpr int kMaxDegree = 10;
constexpr double kPi = 3.14159265358979323846;

struct TransformDeleter {
  void operator()(OGRCoordinateTransformation* ct) const { OGRCoordinateTransformation::DestroyCT(ct); }
};
using TransformPtr = std::unique_ptr<OGRCoordinateTransformation, TransformDeleter>;

/// The exact chain local N/E -> WGS84 (GeographicLib) -> CRS x/y (PROJ), batched.
class ExactChain {
 public:
  ExactChain(const LocalFrame& frame, const std::string& crs_wkt, const std::string& what) : frame_(frame) {
    GdalSession session;
    if (native_.importFromWkt(crs_wkt.c_str()) != OGRERR_NONE) {
      throw TerrainError(what + ": cannot parse its CRS: " + gdal_last_error());
    }
    native_.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    wgs84_.SetWellKnownGeogCS("WGS84");
    wgs84_.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    ct_.reset(OGRCreateCoordinateTransformation(&wgs84_, &native_));
    if (!ct_) throw TerrainError(what + ": no transform from WGS84 to its CRS: " + gdal_last_error());
  }
  /// x, y of the points; throws naming `what` if PROJ fails on one.
  void run(const std::vector<NorthEast>& p, std::vector<double>& x, std::vector<double>& y,
           const std::string& what) const {
    x.resize(p.size());
    y.resize(p.size());
    for (std::size_t k = 0; k < p.size(); ++k) {
      const GeoPoint g = frame_.to_geodetic(p[k]);
      x[k] = rad_to_deg(g.lon_rad);
      y[k] = rad_to_deg(g.lat_rad);
    }
    std::vector<int> ok(p.size(), 0);
    GdalSession session;
    ct_->Transform(p.size(), x.data(), y.data(), nullptr, ok.data());
    for (std::size_t k = 0; k < p.size(); ++k) {
      if (ok[k] == 0 || !std::isfinite(x[k]) || !std::isfinite(y[k])) {
        std::ostringstream msg;
        msg << what << ": PROJ cannot transform the local point (north " << p[k].north_m << " m, east " << p[k].east_m
            << " m) to the raster's CRS";
        throw TerrainError(msg.str());
      }
    }
  }

 private:
  const LocalFrame& frame_;
  OGRSpatialReference native_, wgs84_;
  TransformPtr ct_;
};

double horner(const std::array<double, 11>& c, int degree, double v) {
  double s = c[static_cast<std::size_t>(degree)];
  for (int k = degree - 1; k >= 0; --k) s = s * v + c[static_cast<std::size_t>(k)];
  return s;
}

/// Horner of the derivative: sum k c_k v^(k-1).
double horner_derivative(const std::array<double, 11>& c, int degree, double v) {
  if (degree < 1) return 0.0;
  double s = degree * c[static_cast<std::size_t>(degree)];
  for (int k = degree - 1; k >= 1; --k) s = s * v + k * c[static_cast<std::size_t>(k)];
  return s;
}

bool is_web_mercator(const OGRSpatialReference& srs, const Raster& raster) {
  if (raster.crs.authority == "EPSG:3857" || raster.crs.authority == "EPSG:900913" ||
      raster.crs.authority == "EPSG:3785") {
    return true;
  }
  const char* method = srs.GetAttrValue("PROJECTION");
  const std::string m = method != nullptr ? method : "";
  return m.find("Pseudo") != std::string::npos || raster.crs.wkt.find("Pseudo Mercator") != std::string::npos ||
         raster.crs.wkt.find("Pseudo-Mercator") != std::string::npos;
}

}  // namespace

std::string native_grid_refusal(const Raster& raster) {
  GdalSession session;
  OGRSpatialReference srs;
  if (srs.importFromWkt(raster.crs.wkt.c_str()) != OGRERR_NONE) return "its CRS cannot be parsed";
  if (srs.IsGeographic() || !srs.IsProjected()) return "geographic CRS '" + raster.crs.name + "' (not projected)";
  if (is_web_mercator(srs, raster)) return "Web Mercator ('" + raster.crs.name + "'): resampled";
  const auto& gt = raster.geotransform;
  if (gt[2] != 0.0 || gt[4] != 0.0) return "rotated geotransform";
  return {};
}

Grid native_grid(const Raster& raster, const LocalFrame& frame, double node_std_m) {
  const std::string why = native_grid_refusal(raster);
  if (!why.empty()) throw TerrainError(raster.source + ": cannot be used in its own grid: " + why);
  const auto& gt = raster.geotransform;
  const bool flip_rows = gt[5] < 0.0;  // north-up file: file row 0 is the north edge
  const bool flip_cols = gt[1] < 0.0;
  GridGeometry g;
  g.rows = raster.height;
  g.cols = raster.width;
  g.dnorth_m = std::abs(gt[5]);
  g.deast_m = std::abs(gt[1]);
  const double y_first = gt[3] + 0.5 * gt[5];
  const double y_last = gt[3] + (raster.height - 0.5) * gt[5];
  const double x_first = gt[0] + 0.5 * gt[1];
  const double x_last = gt[0] + (raster.width - 0.5) * gt[1];
  g.north0_m = std::min(y_first, y_last);
  g.east0_m = std::min(x_first, x_last);
  Grid grid(frame, g);
  grid.set_source(raster.source + " (native grid, " + raster.crs.name + ")");
  const bool has_std = !raster.std_m.empty();
  std::vector<float> std_m;
  if (has_std) std_m.resize(g.node_count());
  for (int r = 0; r < g.rows; ++r) {
    const int fr = flip_rows ? raster.height - 1 - r : r;
    for (int c = 0; c < g.cols; ++c) {
      const int fc = flip_cols ? raster.width - 1 - c : c;
      const float d = raster.depth_at(fc, fr);
      grid.set_depth_m(r, c, d);
      if (has_std) {
        const float s = raster.std_m[raster.index(fc, fr)];
        std_m[grid.index(r, c)] = std::isnan(d) ? Grid::kNoData : (std::isnan(s) ? static_cast<float>(node_std_m) : s);
      }
    }
  }
  if (has_std) {
    grid.set_node_std_m(std::move(std_m));
  } else {
    grid.set_uniform_node_std_m(static_cast<float>(node_std_m));
  }
  return grid;
}

LocalToProjected::LocalToProjected(const LocalFrame& frame, const std::string& crs_wkt, const NorthEastBounds& region,
                                   const std::string& what, double tolerance_m)
    : region_(region) {
  if (!(region.north_max_m > region.north_min_m) || !(region.east_max_m > region.east_min_m)) {
    throw TerrainError(what + ": empty region for the local-to-CRS transform");
  }
  n_centre_ = 0.5 * (region.north_min_m + region.north_max_m);
  e_centre_ = 0.5 * (region.east_min_m + region.east_max_m);
  const double half_n = 0.5 * (region.north_max_m - region.north_min_m);
  const double half_e = 0.5 * (region.east_max_m - region.east_min_m);
  const double half = std::max(half_n, half_e);
  inv_half_ = 1.0 / half;
  const ExactChain chain(frame, crs_wkt, what);
  {
    std::vector<double> x, y;
    chain.run({{n_centre_, e_centre_}}, x, y, what);
    x0_ = x[0];
    y0_ = y[0];
  }
  // Fit lattice: Chebyshev nodes along each axis (well conditioned up to degree 10).
  constexpr int kFit = 2 * kMaxDegree + 4;
  std::vector<NorthEast> fit_pts;
  for (int a = 0; a < kFit; ++a) {
    const double ca = std::cos(kPi * (a + 0.5) / kFit);
    for (int b = 0; b < kFit; ++b) {
      const double cb = std::cos(kPi * (b + 0.5) / kFit);
      fit_pts.push_back({n_centre_ + ca * half_n, e_centre_ + cb * half_e});
    }
  }
  std::vector<double> fx, fy;
  chain.run(fit_pts, fx, fy, what);
  constexpr int kCheck = 49;
  std::vector<NorthEast> check_pts;
  for (int a = 0; a < kCheck; ++a) {
    for (int b = 0; b < kCheck; ++b) {
      check_pts.push_back({region.north_min_m + (region.north_max_m - region.north_min_m) * a / (kCheck - 1),
                           region.east_min_m + (region.east_max_m - region.east_min_m) * b / (kCheck - 1)});
    }
  }
  std::vector<double> kx, ky;
  chain.run(check_pts, kx, ky, what);

  double best_error = std::numeric_limits<double>::infinity();
  for (int d = 2; d <= kMaxDegree; ++d) {
    std::vector<std::pair<int, int>> terms;
    for (int i = 0; i <= d; ++i) {
      for (int k = 0; k + i <= d; ++k) terms.emplace_back(i, k);
    }
    Eigen::MatrixXd A(static_cast<Eigen::Index>(fit_pts.size()), static_cast<Eigen::Index>(terms.size()));
    Eigen::MatrixXd rhs(static_cast<Eigen::Index>(fit_pts.size()), 2);
    for (std::size_t p = 0; p < fit_pts.size(); ++p) {
      const double u = u_of(fit_pts[p].north_m), v = v_of(fit_pts[p].east_m);
      for (std::size_t t = 0; t < terms.size(); ++t) {
        A(static_cast<Eigen::Index>(p), static_cast<Eigen::Index>(t)) =
            std::pow(u, terms[t].first) * std::pow(v, terms[t].second);
      }
      rhs(static_cast<Eigen::Index>(p), 0) = fx[p] - x0_;
      rhs(static_cast<Eigen::Index>(p), 1) = fy[p] - y0_;
    }
    const Eigen::MatrixXd coef = A.colPivHouseholderQr().solve(rhs);
    degree_ = d;
    for (auto& row : cx_) row.fill(0.0);
    for (auto& row : cy_) row.fill(0.0);
    for (std::size_t t = 0; t < terms.size(); ++t) {
      const auto i = static_cast<std::size_t>(terms[t].first), k = static_cast<std::size_t>(terms[t].second);
      cx_[i][k] = coef(static_cast<Eigen::Index>(t), 0);
      cy_[i][k] = coef(static_cast<Eigen::Index>(t), 1);
    }
    double err = 0.0;
    for (std::size_t p = 0; p < check_pts.size(); ++p) {
      double x = 0.0, y = 0.0;
      to_xy(check_pts[p], x, y);
      err = std::max(err, std::hypot(x - kx[p], y - ky[p]));
    }
    best_error = std::min(best_error, err);
    if (err <= tolerance_m) {
      max_error_m_ = err;
      return;
    }
  }
  std::ostringstream msg;
  msg << what << ": no polynomial up to degree " << kMaxDegree << " maps the local frame to the raster's CRS within "
      << tolerance_m * 1e3 << " mm over " << 2 * half_n << " m x " << 2 * half_e << " m (best " << best_error * 1e3
      << " mm): the area is too large for one native grid";
  throw TerrainError(msg.str());
}

void LocalToProjected::row(double north_m, Row& out) const {
  const double u = u_of(north_m);
  out.degree = degree_;
  out.e_centre = e_centre_;
  out.inv_half = inv_half_;
  for (int k = 0; k <= degree_; ++k) {
    const int top = degree_ - k;  // highest power of u with this power of v
    double sx = cx_[static_cast<std::size_t>(top)][static_cast<std::size_t>(k)];
    double sy = cy_[static_cast<std::size_t>(top)][static_cast<std::size_t>(k)];
    double dx = top * sx;
    double dy = top * sy;
    for (int i = top - 1; i >= 0; --i) {
      sx = sx * u + cx_[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)];
      sy = sy * u + cy_[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)];
      if (i >= 1) {
        dx = dx * u + i * cx_[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)];
        dy = dy * u + i * cy_[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)];
      }
    }
    if (top == 0) dx = dy = 0.0;
    const auto kk = static_cast<std::size_t>(k);
    out.x[kk] = sx;
    out.y[kk] = sy;
    out.dx_dn[kk] = dx * inv_half_;
    out.dy_dn[kk] = dy * inv_half_;
  }
  out.x[0] += x0_;
  out.y[0] += y0_;
}

void LocalToProjected::eval_row(const Row& r, double east_m, double& x, double& y, std::array<double, 4>* j) {
  const double v = (east_m - r.e_centre) * r.inv_half;
  x = horner(r.x, r.degree, v);
  y = horner(r.y, r.degree, v);
  if (j != nullptr) {
    (*j)[0] = horner(r.dx_dn, r.degree, v);
    (*j)[1] = horner_derivative(r.x, r.degree, v) * r.inv_half;
    (*j)[2] = horner(r.dy_dn, r.degree, v);
    (*j)[3] = horner_derivative(r.y, r.degree, v) * r.inv_half;
  }
}

void LocalToProjected::to_xy(const NorthEast& p, double& x, double& y) const {
  Row r;
  row(p.north_m, r);
  eval_row(r, p.east_m, x, y);
}

void LocalToProjected::jacobian(const NorthEast& p, std::array<double, 4>& j) const {
  Row r;
  row(p.north_m, r);
  double x = 0.0, y = 0.0;
  eval_row(r, p.east_m, x, y, &j);
}

template <class Kernel>
NativeGridMap<Kernel>::NativeGridMap(std::shared_ptr<const Grid> native, std::shared_ptr<const LocalToProjected> transform,
                                     const NorthEastBounds& coverage, const MapErrorModel& model)
    : kernel_(std::move(native), model), transform_(std::move(transform)), coverage_(coverage) {
  if (transform_ == nullptr) throw std::invalid_argument("NativeGridMap: null transform");
  const GridGeometry& g = kernel_.grid().geometry();
  y0_ = g.north0_m;
  x0_ = g.east0_m;
  inv_dy_ = 1.0 / g.dnorth_m;
  inv_dx_ = 1.0 / g.deast_m;
  // Nodes on the raster's outer edge must answer although the transform puts them a few hundredths
  // of a millimetre off: snap fractional indices that close onto the node extent.
  const double snap_m = transform_->max_error_m() + 1e-5;
  snap_rows_ = snap_m * inv_dy_;
  snap_cols_ = snap_m * inv_dx_;
}

template <class Kernel>
MapSample NativeGridMap<Kernel>::at(double x, double y, const std::array<double, 4>* j, MapFields fields) const {
  double fi = (y - y0_) * inv_dy_;
  double fj = (x - x0_) * inv_dx_;
  // A position within the transform's error of a node line is on it: the file's nodes (the outer
  // ones too) answer their own value.
  const double ri = std::round(fi), rj = std::round(fj);
  const bool on_row = std::abs(fi - ri) <= snap_rows_;
  const bool on_col = std::abs(fj - rj) <= snap_cols_;
  if (on_row) fi = ri;
  if (on_col) fj = rj;
  MapSample s = kernel_.sample(fi, fj, fields);
  if (s.status == MapStatus::kNoData && (on_row || on_col)) {
    // On a node or a cell edge next to a hole: the cell on the other side of the line (which the
    // point belongs to as much) may have all its nodes; the answer is then the limit from there.
    const double below_i = std::nextafter(fi, -1.0), below_j = std::nextafter(fj, -1.0);
    for (const double ai : {fi, on_row ? below_i : fi}) {
      for (const double aj : {fj, on_col ? below_j : fj}) {
        if ((ai == fi && aj == fj) || ai < 0.0 || aj < 0.0) continue;
        const MapSample t = kernel_.sample(ai, aj, fields);
        if (t.ok()) {
          s = t;
          break;
        }
      }
      if (s.ok()) break;
    }
  }
  if (s.ok() && has(fields, MapFields::kGradient) && j != nullptr) {
    // s holds d(depth)/dy and d(depth)/dx in the CRS; chain rule through d(x, y)/d(n, e).
    const double gy = s.ddepth_dnorth, gx = s.ddepth_deast;
    s.ddepth_dnorth = gx * (*j)[0] + gy * (*j)[2];
    s.ddepth_deast = gx * (*j)[1] + gy * (*j)[3];
  }
  return s;
}

template <class Kernel>
MapSample NativeGridMap<Kernel>::query(const NorthEast& p_ne, MapFields fields) const {
  if (!transform_->inside(p_ne)) {
    MapSample s;
    s.status = MapStatus::kOutside;
    return s;
  }
  LocalToProjected::Row r;
  transform_->row(p_ne.north_m, r);
  double x = 0.0, y = 0.0;
  std::array<double, 4> j{};
  const bool grad = has(fields, MapFields::kGradient);
  LocalToProjected::eval_row(r, p_ne.east_m, x, y, grad ? &j : nullptr);
  return at(x, y, grad ? &j : nullptr, fields);
}


template <class Kernel>
void NativeGridMap<Kernel>::query_batch(std::span<const NorthEast> points, MapFields fields, MapSamples& out) const {
  out.resize(points.size(), fields);
  for (std::size_t i = 0; i < points.size(); ++i) store_sample(out, i, query(points[i], fields));
}

template <class Kernel>
void NativeGridMap<Kernel>::query_offsets(const NorthEast& centre, const OffsetGrid& offsets, MapFields fields,
                                          MapSamples& out) const {
  out.resize(offsets.size(), fields);
  const NorthEastBounds& reg = transform_->region();
  const bool grad = has(fields, MapFields::kGradient);
  LocalToProjected::Row r;
  std::array<double, 4> j{};
  MapSample outside;
  outside.status = MapStatus::kOutside;
  std::size_t i = 0;
  for (int a = 0; a < offsets.n_north; ++a) {
    const double n = centre.north_m + offsets.north0_m + a * offsets.dnorth_m;
    const bool row_in = n >= reg.north_min_m && n <= reg.north_max_m;
    if (row_in) transform_->row(n, r);
    for (int b = 0; b < offsets.n_east; ++b, ++i) {
      const double e = centre.east_m + offsets.east0_m + b * offsets.deast_m;
      if (!row_in || !(e >= reg.east_min_m && e <= reg.east_max_m)) {
        store_sample(out, i, outside);
        continue;
      }
      double x = 0.0, y = 0.0;
      LocalToProjected::eval_row(r, e, x, y, grad ? &j : nullptr);
      store_sample(out, i, at(x, y, grad ? &j : nullptr, fields));
    }
  }
}

template class NativeGridMap<NearestMap>;
template class NativeGridMap<BilinearMap>;
template class NativeGridMap<BicubicMap>;

std::unique_ptr<Map> make_native_map(const Raster& raster, const LocalFrame& frame, Interpolation interpolation,
                                     const MapErrorModel& model, double node_std_m, NativeMapReport* report) {
  auto grid = std::make_shared<const Grid>(native_grid(raster, frame, node_std_m));
  // The transform's region: the local bounding box of the raster's cell-centre extent, two cells wider.
  const RasterGeoref georef(raster);
  NorthEastBounds box{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                      std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  constexpr int kSamples = 128;
  const double w = raster.width - 1, h = raster.height - 1;
  for (int k = 0; k <= kSamples; ++k) {
    const double f = static_cast<double>(k) / kSamples;
    for (const CellCoord& c : {CellCoord{f * w, 0.0}, CellCoord{f * w, h}, CellCoord{0.0, f * h}, CellCoord{w, f * h}}) {
      const NorthEast p = frame.to_local(georef.cell_to_geodetic(c));
      box.north_min_m = std::min(box.north_min_m, p.north_m);
      box.north_max_m = std::max(box.north_max_m, p.north_m);
      box.east_min_m = std::min(box.east_min_m, p.east_m);
      box.east_max_m = std::max(box.east_max_m, p.east_m);
    }
  }
  const auto [sx, sy] = georef.ground_spacing_m({0.5 * w, 0.5 * h});
  const double margin = 2.0 * std::max(sx, sy);
  box.north_min_m -= margin;
  box.north_max_m += margin;
  box.east_min_m -= margin;
  box.east_max_m += margin;
  auto transform = std::make_shared<const LocalToProjected>(frame, raster.crs.wkt, box, raster.source);
  const NorthEastBounds coverage = raster_footprint(raster, frame);
  if (report != nullptr) {
    report->transform_degree = transform->degree();
    report->transform_max_error_m = transform->max_error_m();
    report->crs_name = raster.crs.name;
  }
  switch (interpolation) {
    case Interpolation::kNearest:
      return std::make_unique<NativeGridMap<NearestMap>>(std::move(grid), std::move(transform), coverage, model);
    case Interpolation::kBicubic:
      return std::make_unique<NativeGridMap<BicubicMap>>(std::move(grid), std::move(transform), coverage, model);
    case Interpolation::kBilinear:
      break;
  }
  return std::make_unique<NativeGridMap<BilinearMap>>(std::move(grid), std::move(transform), coverage, model);
}

FileMap make_file_map(const Raster& raster, const LocalFrame& frame, Interpolation interpolation,
                      const MapErrorModel& model, double node_std_m, bool allow_native,
                      const std::optional<NorthEastBounds>& window) {
  FileMap f;
  f.why_resampled = allow_native ? native_grid_refusal(raster) : "native grids disabled";
  if (f.why_resampled.empty()) {
    f.map = make_native_map(raster, frame, interpolation, model, node_std_m, &f.native_report);
    f.native = true;
    return f;
  }
  GridFromRasterOptions o;
  o.origin = frame.origin();
  o.node_std_m = node_std_m;
  o.window = window;
  f.map = make_map(std::make_shared<const Grid>(raster_to_grid(raster, o)), interpolation, model);
  return f;
}

LayeredMap::LayeredMap(std::vector<std::unique_ptr<Map>> layers) : layers_(std::move(layers)) {
  if (layers_.empty()) throw std::invalid_argument("LayeredMap: no layers");
  const GeoPoint o = layers_.front()->frame().origin();
  coverage_ = layers_.front()->coverage();
  for (const auto& l : layers_) {
    if (l == nullptr) throw std::invalid_argument("LayeredMap: null layer");
    if (l->frame().origin().lat_rad != o.lat_rad || l->frame().origin().lon_rad != o.lon_rad) {
      throw std::invalid_argument("LayeredMap: layers in different local frames");
    }
    const NorthEastBounds c = l->coverage();
    coverage_.north_min_m = std::min(coverage_.north_min_m, c.north_min_m);
    coverage_.north_max_m = std::max(coverage_.north_max_m, c.north_max_m);
    coverage_.east_min_m = std::min(coverage_.east_min_m, c.east_min_m);
    coverage_.east_max_m = std::max(coverage_.east_max_m, c.east_max_m);
  }
}

MapSample LayeredMap::query(const NorthEast& p_ne, MapFields fields) const {
  MapSample best;
  best.status = MapStatus::kOutside;
  for (const auto& l : layers_) {
    const MapSample s = l->query(p_ne, fields);
    if (s.ok()) return s;
    if (s.status == MapStatus::kNoData) best.status = MapStatus::kNoData;
  }
  return best;
}

void LayeredMap::fill_from_coarser(std::span<const NorthEast> points, MapFields fields, MapSamples& out) const {
  std::vector<std::size_t> open;
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (out.status[i] != MapStatus::kOk) open.push_back(i);
  }
  std::vector<NorthEast> pts;
  MapSamples s;
  for (std::size_t k = 1; k < layers_.size() && !open.empty(); ++k) {
    pts.resize(open.size());
    for (std::size_t j = 0; j < open.size(); ++j) pts[j] = points[open[j]];
    layers_[k]->query_batch(pts, fields, s);
    std::vector<std::size_t> still;
    for (std::size_t j = 0; j < open.size(); ++j) {
      const std::size_t i = open[j];
      if (s.status[j] == MapStatus::kOk) {
        out.status[i] = MapStatus::kOk;
        if (!out.depth_m.empty()) out.depth_m[i] = s.depth_m[j];
        if (!out.std_m.empty()) out.std_m[i] = s.std_m[j];
        if (!out.ddepth_dnorth.empty()) {
          out.ddepth_dnorth[i] = s.ddepth_dnorth[j];
          out.ddepth_deast[i] = s.ddepth_deast[j];
        }
        continue;
      }
      if (s.status[j] == MapStatus::kNoData) out.status[i] = MapStatus::kNoData;
      still.push_back(i);
    }
    open.swap(still);
  }
}

void LayeredMap::query_batch(std::span<const NorthEast> points, MapFields fields, MapSamples& out) const {
  layers_.front()->query_batch(points, fields, out);
  fill_from_coarser(points, fields, out);
}

void LayeredMap::query_offsets(const NorthEast& centre, const OffsetGrid& offsets, MapFields fields,
                               MapSamples& out) const {
  layers_.front()->query_offsets(centre, offsets, fields, out);
  if (layers_.size() == 1 ||
      std::all_of(out.status.begin(), out.status.end(), [](MapStatus s) { return s == MapStatus::kOk; })) {
    return;
  }
  std::vector<NorthEast> points(offsets.size());
  std::size_t i = 0;
  for (int a = 0; a < offsets.n_north; ++a) {
    for (int b = 0; b < offsets.n_east; ++b, ++i) {
      points[i] = {centre.north_m + offsets.north0_m + a * offsets.dnorth_m,
                   centre.east_m + offsets.east0_m + b * offsets.deast_m};
    }
  }
  fill_from_coarser(points, fields, out);
}

std::unique_ptr<Map> make_layered_map(const std::vector<Raster>& layers, const LocalFrame& frame,
                                      Interpolation interpolation, const MapErrorModel& model, double node_std_m,
                                      std::string* how) {
  if (layers.empty()) throw TerrainError("mosaic: no layers given");
  std::vector<std::unique_ptr<Map>> maps;
  std::ostringstream o;
  for (const Raster& r : layers) {
    FileMap f = make_file_map(r, frame, interpolation, model, node_std_m);
    o << (maps.empty() ? "" : ", over ") << (f.native ? "the native grid of " : "the resampled grid of ") << r.source;
    if (f.native) {
      o << " (" << r.crs.name << ", degree-" << f.native_report.transform_degree << " polynomial, "
        << f.native_report.transform_max_error_m * 1e3 << " mm from PROJ at most)";
    }
    maps.push_back(std::move(f.map));
  }
  if (how != nullptr) *how = o.str();
  if (maps.size() == 1) return std::move(maps.front());
  return std::make_unique<LayeredMap>(std::move(maps));
}

std::size_t fill_raster_from_background(Raster& raster, const Raster& background, std::optional<float> std_m,
                                        float node_std_m) {
  const RasterGeoref own(raster);
  const RasterGeoref bg(background);
  if (std_m && raster.std_m.empty()) {
    raster.std_m.assign(raster.depth_m.size(), node_std_m);
  }
  std::size_t n = 0;
  for (int row = 0; row < raster.height; ++row) {
    for (int col = 0; col < raster.width; ++col) {
      const std::size_t i = raster.index(col, row);
      if (!std::isnan(raster.depth_m[i])) continue;
      CellCoord cell;
      if (!bg.geodetic_to_cell(own.cell_to_geodetic({static_cast<double>(col), static_cast<double>(row)}), cell)) {
        continue;
      }
      const double d = sample_raster_bilinear(background, cell);
      if (std::isnan(d)) continue;
      raster.depth_m[i] = static_cast<float>(d);
      if (std_m) raster.std_m[i] = *std_m;
      ++n;
    }
  }
  return n;
}

ResamplingError resampling_error(const Raster& raster, std::size_t max_points) {
  auto grid = std::make_shared<const Grid>(raster_to_grid(raster));
  const BilinearMap map(grid);
  const RasterGeoref georef(raster);
  const double total = static_cast<double>(raster.width) * raster.height;
  const int step = std::max(1, static_cast<int>(std::ceil(std::sqrt(total / static_cast<double>(max_points)))));
  ResamplingError e;
  double sum2 = 0.0;
  for (int row = 0; row < raster.height; row += step) {
    for (int col = 0; col < raster.width; col += step) {
      const float v = raster.depth_at(col, row);
      if (std::isnan(v)) continue;
      const GeoPoint p = georef.cell_to_geodetic({static_cast<double>(col), static_cast<double>(row)});
      const MapSample s = map.query(grid->frame().to_local(p), MapFields::kDepth);
      if (!s.ok()) continue;
      const double d = s.depth_m - v;
      e.max_abs_m = std::max(e.max_abs_m, std::abs(d));
      sum2 += d * d;
      ++e.points;
    }
  }
  e.rms_m = e.points > 0 ? std::sqrt(sum2 / static_cast<double>(e.points)) : 0.0;
  return e;
}

}  // namespace terrlab::terrain

#pragma once

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "common/terrain/grid.h"
#include "common/terrain/map.h"

namespace terrlab::terrain {

/// Read-only view of a Grid in the form the interpolation kernels use: its geometry and data, and the
/// constants the kernels derive from them and the error model.
struct GridView : GridGeometry {
  const float* depth_m = nullptr;
  const float* node_std_m = nullptr;  ///< nullptr: uniform_std_m for every node
  double uniform_std_m = 0.0;
  double inv_dnorth = 1.0;
  double inv_deast = 1.0;
  double rho = 0.0;            ///< node correlation per row/column step
  double interp_var_m2 = 0.0;  ///< interpolation error variance added to every answer

  double std_at(std::size_t i) const { return node_std_m != nullptr ? node_std_m[i] : uniform_std_m; }
};

/// Common part of the grid-based Map plug-ins: owns (shares) the grid, validates the error model,
/// and runs the batched loops over the Derived kernel
/// `MapSample Derived::sample(double fi, double fj, MapFields) const` (fi, fj: fractional row/col).
/// Sample i of a batch answer, in the fields `out` holds (an empty field vector was not asked for).
inline void store_sample(MapSamples& out, std::size_t i, const MapSample& s) {
  out.status[i] = s.status;
  if (!out.depth_m.empty()) out.depth_m[i] = s.depth_m;
  if (!out.std_m.empty()) out.std_m[i] = s.std_m;
  if (!out.ddepth_dnorth.empty()) {
    out.ddepth_dnorth[i] = s.ddepth_dnorth;
    out.ddepth_deast[i] = s.ddepth_deast;
  }
}

template <class Derived>
class GridMapBase : public Map {
 public:
  /// Throws std::invalid_argument on a null grid or an error model out of range.
  GridMapBase(std::shared_ptr<const Grid> grid, const MapErrorModel& model) : grid_(std::move(grid)), model_(model) {
    if (grid_ == nullptr) {
      throw std::invalid_argument("Map: null grid");
    }
    if (!(model.node_correlation >= 0.0 && model.node_correlation <= 1.0)) {
      throw std::invalid_argument("Map: node_correlation must be in [0, 1], got " +
                                  std::to_string(model.node_correlation));
    }
    if (!(model.interpolation_std_m >= 0.0) || !std::isfinite(model.interpolation_std_m)) {
      throw std::invalid_argument("Map: interpolation_std_m must be finite and >= 0, got " +
                                  std::to_string(model.interpolation_std_m));
    }
    const GridGeometry& g = grid_->geometry();
    static_cast<GridGeometry&>(view_) = g;
    view_.depth_m = grid_->depth_data().data();
    view_.node_std_m = grid_->has_node_std_per_node() ? grid_->node_std_data().data() : nullptr;
    view_.uniform_std_m = grid_->uniform_node_std_m();
    view_.inv_dnorth = 1.0 / g.dnorth_m;
    view_.inv_deast = 1.0 / g.deast_m;
    view_.rho = model.node_correlation;
    view_.interp_var_m2 = model.interpolation_std_m * model.interpolation_std_m;
  }

  const LocalFrame& frame() const override { return grid_->frame(); }
  NorthEastBounds coverage() const override {
    const GridGeometry& g = grid_->geometry();
    return {g.north0_m, g.north_max_m(), g.east0_m, g.east_max_m()};
  }
  const Grid& grid() const { return *grid_; }
  const MapErrorModel& error_model() const { return model_; }

  using Map::query;
  MapSample query(const NorthEast& p_ne, MapFields fields = MapFields::kAll) const override {
    return derived().sample((p_ne.north_m - view_.north0_m) * view_.inv_dnorth,
                            (p_ne.east_m - view_.east0_m) * view_.inv_deast, fields);
  }

  void query_batch(std::span<const NorthEast> points, MapFields fields, MapSamples& out) const override {
    out.resize(points.size(), fields);
    for (std::size_t i = 0; i < points.size(); ++i) {
      store(out, i, query(points[i], fields));
    }
  }

  void query_offsets(const NorthEast& centre, const OffsetGrid& offsets, MapFields fields,
                     MapSamples& out) const override {
    out.resize(offsets.size(), fields);
    std::size_t i = 0;
    for (int a = 0; a < offsets.n_north; ++a) {
      const double fi = (centre.north_m + offsets.north0_m + a * offsets.dnorth_m - view_.north0_m) * view_.inv_dnorth;
      for (int b = 0; b < offsets.n_east; ++b, ++i) {
        const double fj = (centre.east_m + offsets.east0_m + b * offsets.deast_m - view_.east0_m) * view_.inv_deast;
        store(out, i, derived().sample(fi, fj, fields));
      }
    }
  }

 protected:
  /// Fractional indices within this many cells outside the node extent snap onto it (round-off).
  static constexpr double kEdgeCells = 1e-9;

  const GridView& view() const { return view_; }

  static void store(MapSamples& out, std::size_t i, const MapSample& s) { store_sample(out, i, s); }

  static MapSample make(MapStatus status) {
    MapSample s;
    s.status = status;
    return s;
  }

  /// Whether fractional indices (fi, fj) lie within the node extent, kEdgeCells of round-off allowed.
  bool within_nodes(double fi, double fj) const {
    return fi >= -kEdgeCells && fi <= view_.rows - 1 + kEdgeCells && fj >= -kEdgeCells &&
           fj <= view_.cols - 1 + kEdgeCells;
  }

  /// The cell (i0, j0)..(i0 + 1, j0 + 1) of a point within the node extent (the last cell for points on the
  /// far edges) and the point's fractions s (north) and t (east) in it.
  struct Cell {
    int i0 = 0, j0 = 0;
    double s = 0.0, t = 0.0;
  };
  Cell cell_of(double fi, double fj) const {
    fi = std::clamp(fi, 0.0, view_.rows - 1.0);
    fj = std::clamp(fj, 0.0, view_.cols - 1.0);
    Cell c;
    c.i0 = std::min(static_cast<int>(fi), view_.rows - 2);
    c.j0 = std::min(static_cast<int>(fj), view_.cols - 2);
    c.s = fi - c.i0;
    c.t = fj - c.j0;
    return c;
  }

  /// kNoData for a NaN depth, else kOk holding the depth when `fields` asks for it.
  static MapSample with_depth(double depth, MapFields fields) {
    if (std::isnan(depth)) return make(MapStatus::kNoData);
    MapSample out = make(MapStatus::kOk);
    if (has(fields, MapFields::kDepth)) out.depth_m = depth;
    return out;
  }

 private:
  const Derived& derived() const { return static_cast<const Derived&>(*this); }

  std::shared_ptr<const Grid> grid_;
  MapErrorModel model_;
  GridView view_;
};

}  // namespace terrlab::terrain

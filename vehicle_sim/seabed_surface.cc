#include "vehicle_sim/seabed_surface.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace terrlab::vehicle {

SeabedSurface::SeabedSurface(std::shared_ptr<const terrain::Grid> grid) : grid_(std::move(grid)) {
  if (!grid_) throw std::invalid_argument("SeabedSurface: no grid");
}

bool SeabedSurface::contains(double north_m, double east_m) const {
  const auto& g = grid_->geometry();
  return north_m >= g.north0_m && north_m <= g.north_max_m() && east_m >= g.east0_m && east_m <= g.east_max_m();
}

std::optional<double> SeabedSurface::depth_m(double north_m, double east_m) const {
  if (!contains(north_m, east_m)) return std::nullopt;
  const auto& g = grid_->geometry();
  const double fr = (north_m - g.north0_m) / g.dnorth_m;
  const double fc = (east_m - g.east0_m) / g.deast_m;
  const int r = std::clamp(static_cast<int>(std::floor(fr)), 0, g.rows - 2);
  const int c = std::clamp(static_cast<int>(std::floor(fc)), 0, g.cols - 2);
  const double s = fr - r;  // along north
  const double t = fc - c;  // along east
  const double z00 = grid_->depth_m(r, c);
  const double z11 = grid_->depth_m(r + 1, c + 1);
  double z;
  if (s >= t) {  // triangle (00, 11, 10)
    const double z10 = grid_->depth_m(r + 1, c);
    z = z00 + s * (z10 - z00) + t * (z11 - z10);
  } else {  // triangle (00, 01, 11)
    const double z01 = grid_->depth_m(r, c + 1);
    z = z00 + t * (z01 - z00) + s * (z11 - z01);
  }
  if (std::isnan(z)) return std::nullopt;
  return z;
}

}  // namespace terrlab::vehicle

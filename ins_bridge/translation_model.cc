#include "ins_bridge/translation_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/core/rotations.h"
#include "common/core/wgs84.h"

namespace terrlab::ins {

TranslationModel::TranslationModel(const TranslationOptions& o) : EpochNavModel(o.history_s), options_(o) {
  for (double v : {o.north_m, o.east_m, o.down_m}) {
    if (!std::isfinite(v)) throw std::invalid_argument("translation model: the translation must be finite");
  }
  for (double v : {o.horizontal_std_m, o.depth_std_m, o.attitude_std_rad}) {
    if (!(v >= 0) || !std::isfinite(v)) throw std::invalid_argument("translation model: standard deviations must be >= 0");
  }
}

void TranslationModel::add_truth(const TruthSample& truth) {
  if (!history_.empty() && truth.stamp <= history_.latest().t) return;
  history_.push({truth.stamp, truth});
}

FixOutcome TranslationModel::add_fix(const PositionFixSample&) { return reject_no_filter(); }

NavOutput TranslationModel::translated(const TruthSample& truth) const {
  NavOutput o;
  o.t = truth.stamp;
  // The offset is applied at the truth's own depth, so the translation is the same metres everywhere.
  const auto p = geo::offset({truth.lat_rad, truth.lon_rad}, options_.north_m, options_.east_m, -truth.depth_m);
  o.lat_rad = p.lat_rad;
  o.lon_rad = p.lon_rad;
  o.depth_m = truth.depth_m + options_.down_m;
  o.roll_rad = truth.attitude.roll;
  o.pitch_rad = truth.attitude.pitch;
  o.heading_rad = truth.attitude.heading;
  o.north_std_m = o.east_std_m = options_.horizontal_std_m;
  o.depth_std_m = options_.depth_std_m;
  o.roll_std_rad = o.pitch_std_rad = o.heading_std_rad = options_.attitude_std_rad;
  o.cov_NE_m2 = Eigen::Matrix2d::Identity() * options_.horizontal_std_m * options_.horizontal_std_m;
  o.v_N_mps = truth.v_N_mps;
  o.fixes_rejected = counts_.rejected();
  return o;
}

std::optional<NavOutput> TranslationModel::predict(SimTime t) const {
  if (history_.empty() || t < history_.latest().t) return std::nullopt;
  TruthSample moved = history_.latest().truth;
  const double dt_s = to_seconds(t - moved.stamp);
  if (dt_s > 0) {
    const auto p = geo::offset({moved.lat_rad, moved.lon_rad}, moved.v_N_mps.x() * dt_s, moved.v_N_mps.y() * dt_s,
                               -moved.depth_m);
    moved.lat_rad = p.lat_rad;
    moved.lon_rad = p.lon_rad;
    moved.depth_m += moved.v_N_mps.z() * dt_s;
    moved.stamp = t;
  }
  return translated(moved);
}

}  // namespace terrlab::ins

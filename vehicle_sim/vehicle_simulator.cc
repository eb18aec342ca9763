#include "vehicle_sim/vehicle_simulator.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/config/config.h"
#include "vehicle_sim/land_crossing.h"

namespace terrlab::vehicle {
namespace {

/// Truth kept for matching NavSolution stamps [samples].
constexpr std::size_t kHistory = 2000;

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(1);
  s << std::fixed << v;
  return s.str();
}

Waypoint centre_of(const terrain::Grid& g) {
  const auto& geo = g.geometry();
  return {0.5 * (geo.north0_m + geo.north_max_m()), 0.5 * (geo.east0_m + geo.east_max_m())};
}

}  // namespace

VehicleSimulator::VehicleSimulator(const VehicleConfig& config, const VehicleParams& params,
                                   std::shared_ptr<const terrain::Grid> truth, std::uint64_t seed)
    : config_(config),
      params_(params),
      grid_(std::move(truth)),
      seabed_(grid_),
      centre_(centre_of(*grid_)),
      period_(config.period_ns()),
      dt_s_(to_seconds(period_)),
      dyn_(params, grid_, config.current.make(), dt_s_),
      autopilot_(params),
      altimeter_noise_(seed, "vehicle_sim/altimeter") {
  const StartConfig& st = config.start;
  const auto fail = [&](const std::string& problem) {
    throw config::Error(st.where + ": key 'vehicle.start': " + problem);
  };
  double north = centre_.north_m, east = centre_.east_m;
  if (st.lat_deg) {
    const auto ne = grid_->frame().to_local({deg_to_rad(*st.lat_deg), deg_to_rad(*st.lon_deg)});
    north = ne.north_m;
    east = ne.east_m;
  } else {
    north += st.north_m.value_or(0.0);
    east += st.east_m.value_or(0.0);
  }
  if (!seabed_.contains(north, east)) {
    const auto& g = grid_->geometry();
    fail("start position (north " + fmt(north - centre_.north_m) + " m, east " + fmt(east - centre_.east_m) +
         " m from the terrain centre) is outside the terrain (north " + fmt(g.north0_m - centre_.north_m) + ".." +
         fmt(g.north_max_m() - centre_.north_m) + " m, east " + fmt(g.east0_m - centre_.east_m) + ".." +
         fmt(g.east_max_m() - centre_.east_m) + " m)");
  }
  const auto seabed = seabed_.depth_m(north, east);
  if (!seabed) fail("start position is over a hole in the terrain (no depth)");
  const double radius = 0.5 * params.hull.diameter_m;
  if (st.depth_m + radius > *seabed) {
    fail("start depth " + fmt(st.depth_m) + " m is at or below the seabed (" + fmt(*seabed) +
         " m at the start position, hull radius " + std::to_string(radius) + " m)");
  }
  Vector6d nu = Vector6d::Zero();
  nu[0] = st.speed_mps;
  dyn_.reset({north, east, st.depth_m}, Euler{0, 0, deg_to_rad(st.heading_deg)}, nu);

  const GuidanceConfig& gc = config.guidance;
  path_ = guidance_path(gc, centre_);
  if (!path_.empty()) {
    guidance_.emplace(path_, LosSettings{gc.lookahead_m, gc.acceptance_radius_m, gc.integral_gain});
    guidance_->start(north, east);
    stats_.emplace(path_);
  }
  depth_cmd_ = gc.depth_m.value_or(st.depth_m);
  update_truth(true);
}

void VehicleSimulator::update_truth(bool initial) {
  const VehicleState& s = dyn_.state();
  TruthSample t;
  t.stamp = time_;
  const auto geo = grid_->frame().to_geodetic({s.p_N_m.x(), s.p_N_m.y()});
  t.lat_rad = geo.lat_rad;
  t.lon_rad = geo.lon_rad;
  t.depth_m = s.p_N_m.z();
  t.attitude = s.euler();
  t.v_N_mps = s.v_N_mps;
  t.v_B_mps = s.v_B_mps();
  t.w_B_rps = s.w_B_rps;
  const Eigen::Vector3d a_N = initial ? Eigen::Vector3d::Zero() : s.a_N_mps2;
  t.f_B_mps2 = s.R_N_B.transpose() * (a_N - Eigen::Vector3d(0, 0, params_.gravity_mps2));
  if (const auto d = seabed_.depth_m(s.p_N_m.x(), s.p_N_m.y())) {
    t.altitude_m = *d - s.p_N_m.z();
    t.altitude_valid = true;
  }
  t.seabed_contact = s.seabed_contact;
  if (t.seabed_contact && !truth_.seabed_contact) ++contact_onsets_;
  truth_ = t;
  p_N_m_ = s.p_N_m;
  history_.push_back(PastStep{t.stamp, s.p_N_m, t.v_N_mps, t.attitude});
  if (history_.size() > kHistory) history_.pop_front();
}

void VehicleSimulator::add_nav(const NavSample& nav) {
  if (!steers_on_nav() || history_.empty()) return;
  // The truth at the nav stamp: exact when stamps share the dynamics grid, else the latest before.
  auto it = std::upper_bound(history_.begin(), history_.end(), nav.stamp,
                             [](SimTime t, const PastStep& s) { return t < s.stamp; });
  const PastStep& ref = it == history_.begin() ? history_.front() : *std::prev(it);
  const auto ne = grid_->frame().to_local({nav.lat_rad, nav.lon_rad});
  nav_dp_ = Eigen::Vector3d(ne.north_m, ne.east_m, nav.depth_m) - ref.p_N_m;
  nav_dv_ = nav.v_N_mps - ref.v_N_mps;
  nav_dheading_ = wrap_pi(nav.attitude.heading - ref.attitude.heading);
  nav_dpitch_ = nav.attitude.pitch - ref.attitude.pitch;
  have_nav_ = true;
}

VehicleSimulator::Belief VehicleSimulator::belief() const {
  Belief b;
  b.p_N_m = p_N_m_;
  b.heading = truth_.attitude.heading;
  b.pitch = truth_.attitude.pitch;
  b.v_N_mps = truth_.v_N_mps;
  if (steers_on_nav() && have_nav_) {
    b.p_N_m += nav_dp_;
    b.heading = wrap_pi(b.heading + nav_dheading_);
    b.pitch += nav_dpitch_;
    b.v_N_mps += nav_dv_;
  }
  return b;
}

const TruthSample& VehicleSimulator::step() {
  const GuidanceConfig& gc = config_.guidance;
  const Belief b = belief();
  AutopilotCommand cmd;
  cmd.speed_mps = gc.speed_mps;
  cmd.heading_rad = deg_to_rad(config_.start.heading_deg);
  if (guidance_) {
    const LosOutput los = guidance_->update(b.p_N_m.x(), b.p_N_m.y(), dt_s_);
    cmd.heading_rad = los.course_rad;
    pattern_reached_ = pattern_reached_ || los.segment > 0;
    pattern_done_ = pattern_done_ || los.finished;
  }
  if (gc.altitude_m) {
    // Terrain following on the vehicle's own altimeter: filtered seabed depth minus the altitude.
    if (truth_.altitude_valid) {
      const double measured = truth_.altitude_m + altimeter_noise_.normal(0.0, gc.altimeter_noise_std_m);
      const double seabed = b.p_N_m.z() + measured;
      const double a = gc.altitude_filter_s > 0 ? std::min(1.0, dt_s_ / gc.altitude_filter_s) : 1.0;
      seabed_estimate_ = seabed_estimate_ ? *seabed_estimate_ + a * (seabed - *seabed_estimate_) : seabed;
      depth_cmd_ = std::max(0.5, *seabed_estimate_ - *gc.altitude_m);
    }
  }
  cmd.depth_m = depth_cmd_;
  AutopilotMeasurement m;
  m.heading_rad = b.heading;
  m.pitch_rad = b.pitch;
  m.depth_m = b.p_N_m.z();
  m.speed_mps = (Eigen::AngleAxisd(b.heading, Eigen::Vector3d::UnitZ()).inverse() * b.v_N_mps).x();
  m.yaw_rate_rps = truth_.w_B_rps.z();
  m.pitch_rate_rps = truth_.w_B_rps.y();
  act_ = autopilot_.update(cmd, m, dt_s_);
  dyn_.step(act_);
  time_ += period_;
  update_truth(false);
  if (stats_ && pattern_reached_ && !pattern_done_) stats_->add(p_N_m_.x(), p_N_m_.y());
  return truth_;
}

std::optional<CrossTrackSummary> VehicleSimulator::cross_track() const {
  if (!stats_) return std::nullopt;
  return stats_->summary();
}

}  // namespace terrlab::vehicle

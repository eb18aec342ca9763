#pragma once

/// The vehicle as a whole: dynamics, autopilot and guidance stepping at the dynamics rate over the
/// true terrain, steering on what the vehicle believes (the last NavSolution's error carried
/// forward on the true motion; dead reckoning between fixes) or on truth.
///
/// Inputs: NavSample (what ins_bridge published, stamped <= time()). Outputs: TruthSample at
/// time(), one per step(). Call order: construct (validates the start against the terrain), then
/// add_nav() for the samples released to this macro step and step() until the step's end time.
/// Deterministic: random draws (altimeter noise) come from RandomStream(seed, "vehicle_sim/altimeter").

#include <deque>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "common/core/random_stream.h"
#include "common/core/rotations.h"
#include "common/core/sim_time.h"
#include "common/core/truth_sample.h"
#include "common/terrain/grid.h"
#include "vehicle_sim/autopilot.h"
#include "vehicle_sim/cross_track.h"
#include "vehicle_sim/dynamics.h"
#include "vehicle_sim/los_guidance.h"
#include "vehicle_sim/seabed_surface.h"
#include "vehicle_sim/vehicle_config.h"
#include "vehicle_sim/vehicle_params.h"

namespace terrlab::vehicle {

/// What the vehicle believes (a NavSolution).
struct NavSample {
  SimTime stamp{0};
  double lat_rad = 0, lon_rad = 0, depth_m = 0;
  Euler attitude;
  Eigen::Vector3d v_N_mps = Eigen::Vector3d::Zero();
};

class VehicleSimulator {
 public:
  /// Throws config::Error (at config.start.where) for a start outside the terrain or below the
  /// seabed, std::invalid_argument for a terrain the heightfield cannot take.
  VehicleSimulator(const VehicleConfig& config, const VehicleParams& params, std::shared_ptr<const terrain::Grid> truth,
                   std::uint64_t seed);
  VehicleSimulator(const VehicleSimulator&) = delete;
  VehicleSimulator& operator=(const VehicleSimulator&) = delete;

  SimTime time() const { return time_; }
  SimTime period() const { return period_; }
  /// The truth of the reference point CO at time() (TruthSample: what VehicleTruth carries).
  const TruthSample& truth() const { return truth_; }
  /// CO at time() in the terrain frame: north, east, depth (what truth().lat/lon/depth are made from).
  const Eigen::Vector3d& p_N_m() const { return p_N_m_; }

  /// A NavSolution for steering (ignored when steering on truth).
  void add_nav(const NavSample& nav);
  /// One dynamics step; returns the truth at the new time().
  const TruthSample& step();

  bool steers_on_nav() const { return config_.guidance.steer_on == SteerOn::kNav; }
  bool has_nav() const { return have_nav_; }
  /// Times the hull came into contact with the seabed so far.
  int contact_onsets() const { return contact_onsets_; }
  const Actuators& actuators() const { return act_; }
  /// The planned path in the terrain frame (waypoints or lawnmower), empty without one.
  const std::vector<Waypoint>& path() const { return path_; }
  /// Whether guidance reached the end of the path.
  bool path_finished() const { return pattern_done_; }
  /// Cross-track statistics of the true track against the path, from the first waypoint to the last.
  std::optional<CrossTrackSummary> cross_track() const;
  /// The terrain centre in its frame (what north_m/east_m of the config are relative to).
  Waypoint terrain_centre() const { return centre_; }

 private:
  /// What add_nav() compares a NavSolution with: the truth of a past step.
  struct PastStep {
    SimTime stamp{0};
    Eigen::Vector3d p_N_m;
    Eigen::Vector3d v_N_mps;
    Euler attitude;
  };
  struct Belief {
    Eigen::Vector3d p_N_m;
    double heading = 0, pitch = 0;
    Eigen::Vector3d v_N_mps;
  };
  Belief belief() const;
  void update_truth(bool initial);

  VehicleConfig config_;
  VehicleParams params_;
  std::shared_ptr<const terrain::Grid> grid_;
  SeabedSurface seabed_;
  Waypoint centre_;
  SimTime period_;
  double dt_s_;
  VehicleDynamics dyn_;
  Autopilot autopilot_;
  std::optional<LosGuidance> guidance_;
  std::vector<Waypoint> path_;
  std::optional<CrossTrackStats> stats_;
  RandomStream altimeter_noise_;
  SimTime time_{0};
  TruthSample truth_;
  Eigen::Vector3d p_N_m_ = Eigen::Vector3d::Zero();
  Actuators act_;
  std::deque<PastStep> history_;
  bool have_nav_ = false;
  Eigen::Vector3d nav_dp_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d nav_dv_ = Eigen::Vector3d::Zero();
  double nav_dheading_ = 0, nav_dpitch_ = 0;
  double depth_cmd_ = 0;
  std::optional<double> seabed_estimate_;
  int contact_onsets_ = 0;
  bool pattern_reached_ = false;
  bool pattern_done_ = false;
};

}  // namespace terrlab::vehicle

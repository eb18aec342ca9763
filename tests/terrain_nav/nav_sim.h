#pragma once
/// Test-only measurement simulation for terrain_nav: a truth Grid and a DTM made from it, a
/// straight run with a constant navigation error, and pings ray-traced against the TRUTH with
/// noise from terrlab::RandomStream (independent of sensor_sim). The filters only see the DTM.
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "common/core/random_stream.h"
#include "common/terrain/grid.h"
#include "common/terrain/map.h"
#include "terrain_nav/meas.h"

namespace terrlab::nav::test {

enum class Seabed { kRough, kFlat };

struct World {
  std::shared_ptr<const terrain::Grid> truth, dtm;
  std::shared_ptr<const terrain::Map> truth_map, dtm_map;
};

/// 3 km x 3 km: rough fractal relief (+-20 m) or a flat plain at 100 m; DTM at dtm_spacing_m with
/// node noise node_std_m (correlation node_correlation), bilinear Map with the matching error model.
World make_world(Seabed seabed, std::uint64_t dtm_seed, double dtm_spacing_m = 10.0, double node_std_m = 0.3,
                 double node_correlation = 0.0);

/// A sensor: geometry, mount/error model, and its nominal beams (azimuth, zenith in B).
struct SensorSim {
  SensorModel model;
  BeamGeometry geometry = BeamGeometry::kRangeB;
  std::vector<Eigen::Vector2d> az_ze_rad;
  double max_range_m = 200.0;
};
SensorSim dvl();                        ///< 4 beams, 30 deg from vertical, Janus X
SensorSim multibeam(int beams = 64);    ///< across-track fan +-60 deg

struct RunSpec {
  Eigen::Vector2d start_NE_m{-300.0, -300.0};
  double heading_rad = 0.785398;
  double speed_mps = 2.0;
  double depth_m = 55.0;          ///< true vehicle depth (seabed ~100 m)
  double rate_hz = 1.0;
  int pings = 100;
  Eigen::Vector2d nav_error_NE_m{60.0, -70.0};  ///< delta = p_true - p_nav (constant)
  double nav_depth_error_m = 0.0;  ///< navigated minus true depth (= the depth bias seen by TRN)
  double depth_std_m = 0.1;        ///< reported Nav depth std
};

/// One seed of the terrain-nav Monte Carlo campaigns (NEES and PCRB tests): 60 pings at 2 m/s from a
/// start drawn in the area, with a constant navigation error drawn from the prior.
RunSpec monte_carlo_run(int seed, double prior_std_m);

struct Sample {
  Nav nav;
  Bat bat;
  Eigen::Vector2d true_delta_NE_m;
};

/// The pings of a run; noise from RandomStream(seed, "test/nav_sim/...").
std::vector<Sample> simulate_run(const World& world, const SensorSim& sensor, const RunSpec& run, std::uint64_t seed);

/// Normalised estimation error squared of a 2D estimate.
double nees(const Eigen::Vector2d& est, const Eigen::Matrix2d& P, const Eigen::Vector2d& truth);

}  // namespace terrlab::nav::test

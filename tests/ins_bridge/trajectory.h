#pragma once
/// Truth trajectories for the ins_bridge tests, from a simple kinematic model (no vehicle_sim): the
/// vehicle moves along its body x axis at speed u(t) with attitude (roll, pitch, heading)(t), so
/// v_N = R_N_B [u, 0, 0]; lat/lon/depth are the ellipsoidal integral of v_N (RK4 on
/// lat' = v_N/(M + h), lon' = v_E/((N + h) cos lat), h' = −v_D with fine sub-steps), so the truth is
/// consistent to well below a millimetre per hour.
#include <functional>
#include <vector>

#include "ins_bridge/nav_types.h"

namespace terrlab::ins::testing {

struct Motion {
  double speed_mps = 0;
  double roll_rad = 0, pitch_rad = 0, heading_rad = 0;
};

/// Samples every 1/rate_hz from 0 to duration_s (inclusive), `substeps` RK4 steps between samples.
std::vector<TruthSample> make_trajectory(const std::function<Motion(double t)>& motion, double lat0_rad,
                                         double lon0_rad, double depth0_m, double duration_s, double rate_hz,
                                         int substeps = 4, double altitude_m = 30.0);

/// A gentle S-turn at 1.5 m/s: heading 0.5 ± 0.7 rad (period 40 s), pitch ±3° (period 30 s).
Motion s_turn(double t);
/// Turns and dives: heading swings and full turns, pitch ±15°, roll in the turns, speed 1.5-2.5 m/s.
Motion turns_and_dives(double t);
/// A lawnmower at 1.5 m/s: east and west legs of leg_s seconds, joined by 180° turns at 3°/s that
/// alternate left and right, level at constant depth.
Motion lawnmower(double t, double leg_s);

}  // namespace terrlab::ins::testing

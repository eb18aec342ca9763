/// Closed-loop behaviour of the vehicle with its autopilot on truth: surge equilibrium at a fixed propeller
/// command, turning circle at full rudder, heading and depth step responses, saturation and anti-windup.
#include "vehicle_sim/autopilot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <vector>

#include "vehicle_sim/dynamics.h"
#include "tests/vehicle_sim/test_vehicle.h"

namespace terrlab::vehicle {
namespace {

using testing::remus;

constexpr double kDt = 0.01;

AutopilotMeasurement measure(const VehicleState& s) {
  const Euler e = s.euler();
  return {e.heading, e.pitch, s.p_N_m.z(), s.v_B_mps().x(), s.w_B_rps.z(), s.w_B_rps.y()};
}

VehicleParams neutral() {
  VehicleParams p = remus();
  p.buoyancy_N = p.weight_N();
  return p;
}

struct ClosedLoop {
  VehicleParams params;
  VehicleDynamics dyn{params, nullptr, OceanCurrent(), kDt};
  Autopilot ap{params};
  explicit ClosedLoop(double depth = 20, double heading = 0, double u = 1.5, VehicleParams p = remus())
      : params(std::move(p)) {
    Vector6d nu = Vector6d::Zero();
    nu[0] = u;
    dyn.reset({0, 0, depth}, Euler{0, 0, heading}, nu);
  }
  Actuators step(const AutopilotCommand& cmd) {
    const Actuators act = ap.update(cmd, measure(dyn.state()), kDt);
    dyn.step(act);
    return act;
  }
};

TEST(Autopilot, SurgeSpeedAtAFixedPropellerCommandMatchesTheAnalyticEquilibrium) {
  // Neutrally buoyant (the analytic balance is thrust against drag alone), heading and depth held by the
  // fins, the propeller at a fixed command (speed loop bypassed).
  for (const double rpm : {800.0, 1500.0, 2000.0}) {
    ClosedLoop run(20, 0, 1.0, neutral());
    for (int i = 0; i < 15000; ++i) {
      Actuators act = run.ap.update({0, 20, 1.5}, measure(run.dyn.state()), kDt);
      act.rpm = rpm;
      run.dyn.step(act);
    }
    const double u = run.dyn.state().v_B_mps().x();
    const double expected = analytic_surge_speed_mps(run.params, rpm);
    std::cout << "surge at " << rpm << " rpm: " << u << " m/s, analytic " << expected << " m/s, error "
              << 100 * (u - expected) / expected << " %\n";
    EXPECT_NEAR(u, expected, 0.05 * expected);
  }
}

double turning_diameter_m(VehicleParams params) {
  ClosedLoop run(20, 0, 1.5, std::move(params));
  for (int i = 0; i < 2000; ++i) run.step({0, 20, 1.5});  // settle on a straight course
  double n_min = 1e9, n_max = -1e9, e_min = 1e9, e_max = -1e9;
  double heading_turned = 0, last = run.dyn.state().euler().heading;
  int steps = 0;
  while (heading_turned < 4 * M_PI && steps < 20000) {
    Actuators act = run.ap.update({0, 20, 1.5}, measure(run.dyn.state()), kDt);
    act.rudder_rad = -run.params.fins.max_angle_rad;  // full rudder to starboard (N_uudr < 0)
    act.rpm = 1500;
    run.dyn.step(act);
    ++steps;
    const double h = run.dyn.state().euler().heading;
    heading_turned += std::abs(wrap_pi(h - last));
    last = h;
    if (heading_turned > 2 * M_PI) {  // the second full turn: steady
      const auto& p = run.dyn.state().p_N_m;
      n_min = std::min(n_min, p.x());
      n_max = std::max(n_max, p.x());
      e_min = std::min(e_min, p.y());
      e_max = std::max(e_max, p.y());
    }
  }
  const double diameter = 0.5 * ((n_max - n_min) + (e_max - e_min));
  std::cout << "turning circle at full rudder (13.6 deg), 1500 rpm: diameter " << diameter << " m, "
            << (n_max - n_min) << " x " << (e_max - e_min) << " m, speed in the turn "
            << run.dyn.state().v_B_mps().x() << " m/s\n";
  EXPECT_LT(std::abs((n_max - n_min) - (e_max - e_min)), 0.1 * diameter) << "not a circle";
  return diameter;
}

TEST(Autopilot, TurningCircleAtFullRudderIsThatOfARemus100) {
  // REMUS 100 class vehicles turn in circles of the order of 10-20 m (see vehicle_sim/README.md).
  const double d = turning_diameter_m(remus());
  EXPECT_GT(d, 10.0);
  EXPECT_LT(d, 20.0);
  // Sensitivity to the disputed sway drag (the axisymmetric Y_vv = Z_ww = -131 kg/m instead of the printed -1310).
  VehicleParams symmetric = remus();
  symmetric.hydro.Y_vv = -131;
  std::cout << "  with Y_vv = -131 kg/m: ";
  turning_diameter_m(symmetric);
}

TEST(Autopilot, HeadingStepSettlesWithoutSustainedOscillation) {
  ClosedLoop run;
  const double target = deg_to_rad(90);
  std::vector<double> err;
  double overshoot = 0;
  for (int i = 0; i < 6000; ++i) {
    run.step({target, 20, 1.5});
    const double e = wrap_pi(run.dyn.state().euler().heading - target);
    err.push_back(e);
    overshoot = std::max(overshoot, e);
  }
  int settle = 0;
  for (int i = static_cast<int>(err.size()) - 1; i >= 0; --i) {
    if (std::abs(err[i]) > deg_to_rad(2)) {
      settle = i + 1;
      break;
    }
  }
  double late = 0;
  for (std::size_t i = 4000; i < err.size(); ++i) late = std::max(late, std::abs(err[i]));
  std::cout << "heading step 90 deg: overshoot " << rad_to_deg(overshoot) << " deg, settles (2 deg) in "
            << settle * kDt << " s, max error over the last 20 s " << rad_to_deg(late) << " deg\n";
  EXPECT_LT(settle * kDt, 30.0);
  EXPECT_LT(rad_to_deg(overshoot), 15.0);
  EXPECT_LT(rad_to_deg(late), 1.0);
}

TEST(Autopilot, DepthStepSettlesWithoutSustainedOscillation) {
  ClosedLoop run(20.0);
  for (int i = 0; i < 3000; ++i) run.step({0, 20, 1.5});
  std::vector<double> err;
  double overshoot = 0;
  for (int i = 0; i < 9000; ++i) {
    run.step({0, 30, 1.5});
    const double e = run.dyn.state().p_N_m.z() - 30.0;
    err.push_back(e);
    overshoot = std::max(overshoot, e);
  }
  int settle = 0;
  for (int i = static_cast<int>(err.size()) - 1; i >= 0; --i) {
    if (std::abs(err[i]) > 0.3) {
      settle = i + 1;
      break;
    }
  }
  double late = 0;
  for (std::size_t i = 6000; i < err.size(); ++i) late = std::max(late, std::abs(err[i]));
  std::cout << "depth step 20 -> 30 m: overshoot " << overshoot << " m, settles (0.3 m) in " << settle * kDt
            << " s, max error over the last 30 s " << late << " m, pitch " << rad_to_deg(run.dyn.state().euler().pitch)
            << " deg\n";
  EXPECT_LT(settle * kDt, 60.0);
  EXPECT_LT(overshoot, 1.0);
  EXPECT_LT(late, 0.2);
}

TEST(Autopilot, SaturatesActuatorsAndDoesNotWindUp) {
  const VehicleParams p = remus();
  Autopilot ap(p);
  AutopilotMeasurement m;
  m.speed_mps = 1.5;
  Actuators act;
  for (int i = 0; i < 10000; ++i) act = ap.update({M_PI / 2, 100, 5.0}, m, kDt);  // 100 s far from target
  EXPECT_DOUBLE_EQ(std::abs(act.rudder_rad), p.fins.max_angle_rad);
  EXPECT_DOUBLE_EQ(act.rpm, p.propeller.max_rpm);
  EXPECT_NEAR(std::abs(ap.pitch_command_rad()), p.autopilot.max_pitch_rad, 1e-12);
  // At the target the outputs leave saturation at once (no integrator to unwind).
  m.heading_rad = M_PI / 2;
  m.depth_m = 100;
  m.pitch_rad = ap.pitch_command_rad();
  act = ap.update({M_PI / 2, 100, 1.5}, m, kDt);
  EXPECT_LT(std::abs(act.rudder_rad), 0.2 * p.fins.max_angle_rad);
  EXPECT_LT(std::abs(ap.pitch_command_rad()), 0.2 * p.autopilot.max_pitch_rad);
}

}  // namespace
}  // namespace terrlab::vehicle

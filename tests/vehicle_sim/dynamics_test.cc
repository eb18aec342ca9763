/// Open-loop physics of the vehicle: buoyancy balance, free ascent, energy with zero
/// input, seabed contact, and the model-aided added mass (consistency of predicted and integrated ν̇).
#include "vehicle_sim/dynamics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "tests/vehicle_sim/test_vehicle.h"

namespace terrlab::vehicle {
namespace {

using testing::flat_seabed;
using testing::remus;

VehicleParams neutral() {
  VehicleParams p = remus();
  p.buoyancy_N = p.weight_N();
  return p;
}

Vector6d surge(double u) {
  Vector6d nu = Vector6d::Zero();
  nu[0] = u;
  return nu;
}

TEST(Dynamics, NeutralTrimHoldsDepthWithZeroThrust) {
  VehicleDynamics dyn(neutral(), nullptr, OceanCurrent(), 0.01);
  dyn.reset({0, 0, 20}, Euler{deg_to_rad(10), deg_to_rad(5), 0}, Vector6d::Zero());
  double max_dz = 0, max_roll = 0, max_pitch = 0;
  for (int i = 0; i < 6000; ++i) {
    dyn.step({});
    max_dz = std::max(max_dz, std::abs(dyn.state().p_N_m.z() - 20.0));
    const Euler e = dyn.state().euler();
    max_roll = std::max(max_roll, std::abs(e.roll));
    max_pitch = std::max(max_pitch, std::abs(e.pitch));
  }
  std::cout << "neutral trim, 60 s: max depth change " << max_dz << " m, max roll " << rad_to_deg(max_roll)
            << " deg, max pitch " << rad_to_deg(max_pitch) << " deg\n";
  EXPECT_LT(max_dz, 0.05);
  // CG below CB: roll and pitch stay bounded by their initial values (restoring, no energy input).
  EXPECT_LT(max_roll, deg_to_rad(10.01));
  EXPECT_LT(max_pitch, deg_to_rad(5.01));
  EXPECT_LT(dyn.state().p_N_m.head<2>().norm(), 0.05);
}

TEST(Dynamics, PositivelyBuoyantVehicleRisesAtTheDragLimitedRate) {
  const VehicleParams p = remus();
  VehicleDynamics dyn(p, nullptr, OceanCurrent(), 0.01);
  dyn.reset({0, 0, 50}, Euler{}, Vector6d::Zero());
  for (int i = 0; i < 3000; ++i) dyn.step({});
  // Terminal heave speed: (B - W) + Z_ww w|w| = 0 (Prestero 2001 heave equation, u = 0).
  const double expected = -std::sqrt((p.buoyancy_N - p.weight_N()) / -p.hydro.Z_ww);
  const double w = dyn.state().v_N_mps.z();
  std::cout << "free ascent: " << w << " m/s, analytic " << expected << " m/s\n";
  EXPECT_NEAR(w, expected, 0.02 * std::abs(expected));
}

TEST(Dynamics, EnergyDoesNotGrowWithZeroInput) {
  VehicleDynamics dyn(neutral(), nullptr, OceanCurrent(), 0.01);
  Vector6d nu;
  nu << 1.5, 0.2, 0.1, 0.5, 0.1, 0.2;
  dyn.reset({0, 0, 30}, Euler{deg_to_rad(5), deg_to_rad(-3), 1.0}, nu);
  const HydroModel& m = dyn.model();
  auto energy = [&] { return m.energy_J(dyn.state().nu(), dyn.state().R_N_B, dyn.state().p_N_m.z()); };
  const double e0 = energy();
  double prev = e0, max_rise = 0;
  for (int i = 0; i < 6000; ++i) {
    dyn.step({});
    const double e = energy();
    max_rise = std::max(max_rise, e - prev);
    prev = e;
  }
  std::cout << "energy " << e0 << " J -> " << prev << " J in 60 s, largest rise in a step " << max_rise << " J\n";
  EXPECT_LT(prev, e0);
  EXPECT_LT(max_rise, 1e-3 * e0);
}

TEST(Dynamics, PredictedAccelerationIsWhatBulletIntegrates) {
  VehicleDynamics dyn(neutral(), nullptr, OceanCurrent(0.3, -0.2), 0.01);
  dyn.reset({0, 0, 30}, Euler{0.1, -0.05, 0.4}, surge(1.2));
  for (int i = 0; i < 200; ++i) dyn.step({deg_to_rad(5), deg_to_rad(-3), 1200});
  const Vector6d nu0 = dyn.state().nu();
  dyn.step({deg_to_rad(5), deg_to_rad(-3), 1200});
  const Vector6d nu_dot_integrated = (dyn.state().nu() - nu0) / dyn.dt_s();
  const Vector6d pred = dyn.predicted_acceleration();
  EXPECT_LT((nu_dot_integrated - pred).norm(), 0.02 * pred.norm() + 1e-3)
      << "integrated " << nu_dot_integrated.transpose() << "\npredicted  " << pred.transpose();
}

TEST(Dynamics, SeabedContactStopsASinkingVehicleAtTheTerrain) {
  VehicleParams p = remus();
  p.buoyancy_N = p.weight_N() - 20.0;  // heavy
  VehicleDynamics dyn(p, flat_seabed(100.0), OceanCurrent(), 0.01);
  dyn.reset({0, 0, 95}, Euler{}, surge(1.0));
  bool touched = false;
  for (int i = 0; i < 6000; ++i) {
    dyn.step({});
    touched = touched || dyn.state().seabed_contact;
    ASSERT_LT(dyn.state().p_N_m.z(), 100.0 - 0.5 * p.hull.diameter_m + 0.02) << "through the seabed at step " << i;
  }
  std::cout << "resting depth " << dyn.state().p_N_m.z() << " m, speed " << dyn.state().v_N_mps.norm() << " m/s\n";
  EXPECT_TRUE(touched);
  EXPECT_TRUE(dyn.state().seabed_contact);
  EXPECT_NEAR(dyn.state().p_N_m.z(), 100.0 - 0.5 * p.hull.diameter_m, 0.005);
  EXPECT_LT(dyn.state().v_N_mps.norm(), 0.01);
}

}  // namespace
}  // namespace terrlab::vehicle

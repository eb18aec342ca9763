/// Vehicle files: the REMUS 100 file reads; missing and non-physical parameters are refused with the key
/// and file:line.
#include "vehicle_sim/vehicle_params.h"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include "tests/vehicle_sim/test_vehicle.h"
#include "vehicle_sim/hydrodynamics.h"

namespace terrlab::vehicle {
namespace {

TEST(VehicleParams, Remus100FileMatchesPrestero) {
  const VehicleParams p = testing::remus();
  EXPECT_EQ(p.name, "remus100");
  EXPECT_DOUBLE_EQ(p.mass_kg, 30.48);
  EXPECT_NEAR(p.weight_N(), 299.0, 0.1);
  EXPECT_DOUBLE_EQ(p.buoyancy_N, 306.0);
  EXPECT_DOUBLE_EQ(p.inertia_G_kgm2.x(), 0.177);
  EXPECT_DOUBLE_EQ(p.inertia_G_kgm2.y(), 3.45);
  EXPECT_DOUBLE_EQ(p.r_B_G_m.z(), 0.0196);
  EXPECT_DOUBLE_EQ(p.added_mass.X_udot, -0.93);
  EXPECT_DOUBLE_EQ(p.added_mass.Z_wdot, -35.5);
  EXPECT_DOUBLE_EQ(p.added_mass.N_rdot, -4.88);
  EXPECT_NEAR(propeller_thrust_N(p.propeller, 1500, 1.5), 3.86, 1e-3);
  EXPECT_NEAR(propeller_torque_Nm(p.propeller, 1500), -0.543, 1e-3);
  EXPECT_NEAR(p.fins.max_angle_rad, 13.6 * M_PI / 180, 1e-12);
  EXPECT_NE(p.source.find("Prestero"), std::string::npos);
}

/// The REMUS file with one line replaced (or removed when `replacement` is empty).
std::string edited(const std::string& line_start, const std::string& replacement) {
  std::ifstream in(testing::remus_file());
  std::string out, line;
  bool found = false;
  while (std::getline(in, line)) {
    if (!found && line.rfind(line_start, 0) == 0) {
      found = true;
      if (!replacement.empty()) out += replacement + "\n";
      continue;
    }
    out += line + "\n";
  }
  EXPECT_TRUE(found) << line_start;
  return out;
}

struct BadFile {
  std::string line_start, replacement, expected;
};

class BadVehicleFile : public ::testing::TestWithParam<BadFile> {};

TEST_P(BadVehicleFile, IsRefusedNamingKeyAndLine) {
  const auto doc = config::Document::from_string(edited(GetParam().line_start, GetParam().replacement), "bad.yaml");
  try {
    read_vehicle_params(config::Document(doc).root());
    FAIL() << "accepted";
  } catch (const config::Error& e) {
    EXPECT_TRUE(std::regex_search(e.what(), std::regex(GetParam().expected))) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadVehicleFile,
    ::testing::Values(
        BadFile{"mass_kg:", "mass_kg: -30.48", "bad.yaml:[0-9]+: key 'mass_kg': must be > 0, got -30.48"},
        BadFile{"mass_kg:", "", "key 'mass_kg': missing required key"},
        BadFile{"inertia_kgm2:", "inertia_kgm2: [0.177, 0.0, 3.45]", "bad.yaml:[0-9]+: key 'inertia_kgm2.1': must be > 0, got 0"},
        BadFile{"inertia_kgm2:", "inertia_kgm2: [0.177, 3.45]", "key 'inertia_kgm2': must be a list of 3 numbers"},
        BadFile{"inertia_kgm2:", "inertia_kgm2: [9.0, 3.45, 3.45]", "triangle inequality"},
        BadFile{"buoyancy_N:", "buoyancy_N: 0", "key 'buoyancy_N': must be > 0"},
        BadFile{"  X_uu:", "  X_uu: 1.62", "key 'hydrodynamics.X_uu': must be < 0"},
        BadFile{"  Z_wdot:", "  Z_wdot: 35.5", "key 'added_mass.Z_wdot': must be <= 0"},
        BadFile{"  N_vdot:", "  N_vdot: 5.0", "M_A must be symmetric"},
        BadFile{"  Y_rr:", "", "key 'hydrodynamics.Y_rr': missing required key"},
        BadFile{"  max_rpm:", "  max_rpm: ten", "key 'propeller.max_rpm': expected a number"},
        BadFile{"  length_m:", "  length_m: 0.1", "key 'hull.diameter_m': must be smaller than length_m"},
        BadFile{"gravity_mps2:", "gravity_mps: 9.81", "key 'gravity_mps': unknown key"}));

TEST(VehicleParams, MissingFileIsAnError) {
  EXPECT_THROW(load_vehicle_params("/nonexistent/auv.yaml"), config::Error);
}

}  // namespace
}  // namespace terrlab::vehicle

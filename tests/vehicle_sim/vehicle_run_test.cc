/// vehicle_sim through the real `terrlab run`: the lawnmower scenario's recorded truth track follows the
/// pattern (cross-track statistics recomputed here from record.mcap), VehicleTruth at the dynamics rate with
/// exact stamps, steering on NavSolution from another participant, byte-identical reruns, bad input refused.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "common/dds/endpoints.h"
#include "common/terrain/local_frame.h"
#include "terrlab_msgs/vehicle_truth.h"
#include "tests/integration/command.h"
#include "tests/integration/mcap_check.h"
#include "vehicle_sim/cross_track.h"
#include "vehicle_sim/lawnmower.h"

namespace terrlab::testing {
namespace {

namespace fs = std::filesystem;

std::string lawnmower_scenario() { return std::string(TERRLAB_SOURCE_DIR) + "/scenarios/vehicle_lawnmower.yaml"; }
std::string nav_scenario() { return std::string(TERRLAB_SOURCE_DIR) + "/tests/vehicle_sim/scenarios/vehicle_with_nav.yaml"; }

std::vector<msg::VehicleTruth> truths(const McapContent& c) {
  std::vector<msg::VehicleTruth> out;
  const auto& topic = dds::topic_info("VehicleTruth");
  for (const auto& p : c.payloads("VehicleTruth")) {
    auto s = dds::deserialize(topic, reinterpret_cast<const std::byte*>(p.data()), p.size());
    out.push_back(*std::static_pointer_cast<msg::VehicleTruth>(s));
  }
  return out;
}

TEST(VehicleRun, LawnmowerTruthTrackFollowsThePattern) {
  const auto out = fresh_dir();
  const auto r = run({bin("terrlab"), "run", lawnmower_scenario(), "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto c = parse_mcap(read_file(out / "record.mcap"));
  const auto t = truths(c);
  // 100 Hz over 960 s plus the initial state, stamps exact multiples of 10 ms.
  ASSERT_EQ(t.size(), 96001u);
  for (std::size_t i = 0; i < t.size(); ++i) ASSERT_EQ(t[i].header().stamp_ns(), static_cast<long long>(i) * 10'000'000) << i;
  // The pattern in the terrain frame (synthetic truth centred on its origin) and the track's distance to it.
  const terrain::LocalFrame frame({59.5 * M_PI / 180, 10.5 * M_PI / 180});
  const auto path = vehicle::lawnmower_waypoints({{-300, -300}, 0.0, 300, 60, 4, true});
  vehicle::CrossTrackStats stats(path);
  bool contact = false;
  double min_alt = 1e9;
  for (const auto& s : t) {
    const auto ne = frame.to_local({s.lat_rad(), s.lon_rad()});
    if (std::hypot(ne.north_m - path.back().north_m, ne.east_m - path.back().east_m) < 10.0) break;  // pattern done
    stats.add(ne.north_m, ne.east_m);
    contact = contact || s.seabed_contact();
    if (s.header().stamp_ns() > 60'000'000'000LL) min_alt = std::min(min_alt, s.altitude_m());
  }
  const auto ct = stats.summary();
  std::cout << "vehicle_lawnmower through terrlab run: cross-track rms " << ct.rms_m << " m, mean " << ct.mean_m
            << " m, p95 " << ct.p95_m << " m, max " << ct.max_m << " m over " << ct.samples << " samples ("
            << ct.samples / 100.0 << " s); min altitude after 60 s " << min_alt << " m; wall " << r.wall_s << " s\n";
  EXPECT_GT(ct.samples, 85000u);  // the pattern was flown to its end within the run
  EXPECT_LT(ct.rms_m, 2.0);
  EXPECT_LT(ct.p95_m, 4.0);
  EXPECT_LT(ct.max_m, 10.0);
  EXPECT_FALSE(contact);
  EXPECT_GT(min_alt, 15.0);
  // The node's own statistics: in its log and beside its config.
  const std::string log = read_file(out / "logs" / "vehicle_sim.log");
  EXPECT_NE(log.find("cross-track error of the true track: rms"), std::string::npos) << log;
  EXPECT_NE(log.find("path finished"), std::string::npos) << log;
  const auto metrics = nlohmann::json::parse(read_file(out / "config" / "vehicle_sim.metrics.json"));
  EXPECT_GT(metrics["vehicle"]["cross_track"]["samples"].get<std::size_t>(), 0u) << metrics.dump(2);
  EXPECT_EQ(metrics["vehicle"]["path_finished"], true) << metrics.dump(2);
}

TEST(VehicleRun, SteersOnNavSolutionFromAParticipantAndRerunsAreByteIdentical) {
  const auto a = fresh_dir("a");
  const auto b = fresh_dir("b");
  const auto ra = run({bin("terrlab"), "run", nav_scenario(), "--out", a.string()});
  ASSERT_EQ(ra.exit_code, 0) << ra.output;
  ASSERT_EQ(run({bin("terrlab"), "run", nav_scenario(), "--out", b.string()}).exit_code, 0);
  const auto ca = parse_mcap(read_file(a / "record.mcap"));
  const auto cb = parse_mcap(read_file(b / "record.mcap"));
  EXPECT_EQ(ca.payloads("VehicleTruth").size(), 2001u);
  EXPECT_EQ(ca.payloads("NavSolution").size(), 201u);
  EXPECT_TRUE(ca.payloads("VehicleTruth") == cb.payloads("VehicleTruth")) << "VehicleTruth differs between reruns";
  const std::string log = read_file(a / "logs" / "vehicle.log");
  EXPECT_NE(log.find("steering on nav"), std::string::npos) << log;
  EXPECT_EQ(log.find("no NavSolution"), std::string::npos) << log;
  // Specific force at the start: -g along body z (level, unaccelerated).
  const auto t = truths(ca);
  EXPECT_NEAR(t.front().f_B_mps2().z(), -9.81, 1e-9);
  EXPECT_TRUE(t.front().altitude_valid());
  EXPECT_NEAR(t.front().depth_m(), 30.0, 1e-12);
}

TEST(VehicleRun, SeabedContactIsFlaggedInTruthAndWarnedInTheLog) {
  const auto out = fresh_dir();
  const auto r = run({bin("terrlab"), "run", nav_scenario(), "--out", out.string(), "--set", "duration_s=40", "--set",
                      "participants.0.config.vehicle.start.depth_m=68", "--set",
                      "participants.0.config.vehicle.guidance.depth_m=200", "--set",
                      "participants.0.config.vehicle.guidance.steer_on=truth"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto t = truths(parse_mcap(read_file(out / "record.mcap")));
  std::size_t contacts = 0;
  for (const auto& s : t) contacts += s.seabed_contact() ? 1 : 0;
  std::cout << "commanded into the seabed: " << contacts << " of " << t.size() << " truth samples in contact, final altitude "
            << t.back().altitude_m() << " m\n";
  EXPECT_GT(contacts, 100u);
  EXPECT_TRUE(t.back().seabed_contact());
  // Resting nose down on the seabed: CO between the hull radius and half a hull length above it.
  EXPECT_LT(t.back().altitude_m(), 0.6);
  EXPECT_GT(t.back().altitude_m(), 0.09);
  const std::string log = read_file(out / "logs" / "vehicle.log");
  EXPECT_NE(log.find("[warning] vehicle: seabed contact at t = "), std::string::npos) << log;
}

TEST(VehicleRun, StartBelowTheSeabedIsRefusedNamingTheKey) {
  const auto out = fresh_dir();
  const auto r = run({bin("terrlab"), "run", nav_scenario(), "--out", out.string(), "--set",
                      "participants.0.config.vehicle.start.depth_m=500"});
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("participant 'vehicle'"), std::string::npos) << r.output;
  const std::string log = read_file(out / "logs" / "vehicle.log");
  EXPECT_NE(log.find("key 'vehicle.start': start depth 500.0 m is at or below the seabed"), std::string::npos) << log;
}

TEST(VehicleRun, BadVehicleSectionIsRefusedByTheRunnerWithItsLine) {
  const auto out = fresh_dir();
  const auto r = run({bin("terrlab"), "run", lawnmower_scenario(), "--out", out.string(), "--set",
                      "vehicle.dynamics.rate_hz=300"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("key 'vehicle.dynamics.rate_hz': must give a whole number of nanoseconds"), std::string::npos)
      << r.output;
}

TEST(VehicleRun, BadVehicleKeyIsRefusedWithItsLine) {
  const auto out = fresh_dir();
  const auto r = run({bin("terrlab"), "run", nav_scenario(), "--out", out.string(), "--set",
                      "participants.0.config.vehicle.guidance.steer_on=dvl"});
  EXPECT_NE(r.exit_code, 0) << r.output;
  const std::string log = read_file(out / "logs" / "vehicle.log");
  EXPECT_NE(log.find("key 'vehicle.guidance.steer_on': must be one of"), std::string::npos) << log;
}

}  // namespace
}  // namespace terrlab::testing

/// sensor_sim's node adapter without DDS (sensor_sim/node/sensor_adapter.h): SensorInfo of the simulated
/// sensors at step 0, then the pings of every simulated sensor up to the latest truth released, at their
/// exact stamps and in (stamp, sensor) order; no metrics file.
#include <gtest/gtest.h>

#include "common/dds/step_context.h"
#include "sensor_sim/node/sensor_adapter.h"
#include "tests/sensor_sim/test_terrains.h"

namespace terrlab::sensor {
namespace {

SensorConfig simulated(const std::string& name, SensorType type, double rate_hz) {
  SensorConfig c;
  c.name = name;
  c.type = type;
  c.rate_hz = rate_hz;
  c.beam_width_rad = default_beam_width_rad(type);
  c.beam_count = type == SensorType::kMultibeam ? 16 : type == SensorType::kDvl ? 4 : 1;
  return c;
}

dds::StepContext step_of(std::uint64_t k) { return dds::uniform_step(k, std::chrono::milliseconds(100)); }

/// The vehicle 20 m above a flat seabed at the frame origin, heading north, at 100 Hz.
msg::VehicleTruth truth_at(std::int64_t stamp_ns, const terrain::Grid& grid) {
  const auto g = grid.frame().to_geodetic({0.0, 0.0});
  msg::VehicleTruth t;
  t.header().stamp_ns(stamp_ns);
  t.lat_rad(g.lat_rad);
  t.lon_rad(g.lon_rad);
  t.depth_m(40.0);
  return t;
}

TEST(SensorAdapter, InfoAtStepZeroThenEverySimulatedSensorsPingsInStampOrder) {
  SensorAdapter::Config config;
  config.truth = testing::flat_terrain(60.0);
  config.sensors = {simulated("dvl", SensorType::kDvl, 5.0), simulated("mbes", SensorType::kMultibeam, 2.0),
                    simulated("logged", SensorType::kDvl, 1.0)};
  config.sensors[2].source = SensorSource::kReplay;  // not simulated here
  SensorAdapter adapter(config, "sensor_sim");

  SensorAdapter::Outputs out;
  std::vector<msg::BathyPing> pings;
  std::int64_t next_truth_ns = 0;
  for (std::uint64_t k = 0; k <= 11; ++k) {
    // Released at step k: the truth produced at steps < k (stamped <= t_{k-1}).
    std::vector<msg::VehicleTruth> truth;
    for (; k > 0 && next_truth_ns <= step_of(k).t_prev.count(); next_truth_ns += 10'000'000) {
      truth.push_back(truth_at(next_truth_ns, *config.truth));
    }
    adapter.step(step_of(k), SensorAdapter::Inputs(truth), out);
    if (k == 0) {
      ASSERT_EQ(out.get<msg::SensorInfo>().size(), 2U);
      EXPECT_EQ(out.get<msg::SensorInfo>()[0].sensor(), "dvl");
      EXPECT_EQ(out.get<msg::SensorInfo>()[1].sensor(), "mbes");
      EXPECT_TRUE(out.get<msg::BathyPing>().empty());
    } else {
      EXPECT_TRUE(out.get<msg::SensorInfo>().empty()) << k;
    }
    for (const auto& p : out.get<msg::BathyPing>()) {
      EXPECT_LE(p.header().stamp_ns(), step_of(k).t_prev.count()) << "a ping lies within the truth released";
      pings.push_back(p);
    }
    out.clear();
  }
  // Truth up to 1.0 s: dvl at 0, 0.2, ..., 1.0 and mbes at 0, 0.5, 1.0; equal stamps in sensor order.
  std::vector<std::pair<std::int64_t, std::string>> got;
  for (const auto& p : pings) got.emplace_back(p.header().stamp_ns(), p.sensor());
  const std::vector<std::pair<std::int64_t, std::string>> expected = {
      {0, "dvl"}, {0, "mbes"}, {200'000'000, "dvl"}, {400'000'000, "dvl"}, {500'000'000, "mbes"},
      {600'000'000, "dvl"}, {800'000'000, "dvl"}, {1'000'000'000, "dvl"}, {1'000'000'000, "mbes"}};
  EXPECT_EQ(got, expected);
  EXPECT_EQ(adapter.pings(), expected.size());
  for (const auto& p : pings) {
    ASSERT_FALSE(p.beams().empty());
    EXPECT_TRUE(p.beams()[0].valid()) << p.sensor();
  }
  EXPECT_TRUE(adapter.finish().is_null());
}

}  // namespace
}  // namespace terrlab::sensor

/// sensor_sim through the real `terrlab run`: a test truth publisher and the sensor_sim node as lockstep
/// participants; the recording holds every ping at each sensor's rate with exact stamps, flat-seabed ranges,
/// SensorInfo once per sensor, and identical bytes on a rerun.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <map>

#include "common/dds/endpoints.h"
#include "common/dds/topics.h"
#include "terrlab_msgs/bathy_ping.h"
#include "terrlab_msgs/sensor_info.h"
#include "tests/integration/command.h"
#include "tests/integration/mcap_check.h"

namespace terrlab::testing {
namespace {

namespace fs = std::filesystem;

std::string scenario_file() { return std::string(TERRLAB_SENSOR_SCENARIOS) + "/straight_line.yaml"; }

template <class T>
std::vector<T> decode(const McapContent& c, const std::string& topic) {
  std::vector<T> out;
  const auto& info = dds::topic_info(topic);
  for (const std::string& p : c.payloads(topic)) {
    auto sample = dds::deserialize(info, reinterpret_cast<const std::byte*>(p.data()), p.size());
    out.push_back(*static_cast<T*>(sample.get()));
  }
  return out;
}

TEST(SensorSimRun, PingsAtEachRateWithExactStampsAndFlatSeabedRanges) {
  const auto out = fresh_dir();
  const auto r = run({bin("terrlab"), "run", scenario_file(), "--out", out.string()}, std::chrono::seconds(120));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto content = parse_mcap(read_file(out / "record.mcap"));
  const auto infos = decode<msg::SensorInfo>(content, "SensorInfo");
  ASSERT_EQ(infos.size(), 4U);
  EXPECT_EQ(infos[0].sensor(), "alt");
  EXPECT_EQ(infos[2].beam_count(), 32U);
  EXPECT_EQ(infos[3].error_model(), "hare1995");

  // Truth reaches sensor_sim one step late: the last step (t = 3.0 s) sees truth up to 2.9 s.
  const std::map<std::string, std::pair<double, std::size_t>> rate_and_count = {
      {"alt", {5.0, 15}}, {"dvl", {4.0, 12}}, {"mbes", {2.0, 6}}, {"noisy", {3.0, 9}}};
  std::map<std::string, std::vector<msg::BathyPing>> by_sensor;
  for (auto& p : decode<msg::BathyPing>(content, "BathyPing")) by_sensor[p.sensor()].push_back(p);
  ASSERT_EQ(by_sensor.size(), 4U);
  for (const auto& [name, rc] : rate_and_count) {
    const auto& pings = by_sensor[name];
    ASSERT_EQ(pings.size(), rc.second) << name;
    for (std::size_t j = 0; j < pings.size(); ++j) {
      EXPECT_EQ(pings[j].header().stamp_ns(), std::llround(static_cast<double>(j) * 1e9 / rc.first)) << name << " " << j;
      EXPECT_EQ(pings[j].header().source(), "sensors");
    }
  }
  for (const auto& p : by_sensor["alt"]) {
    ASSERT_EQ(p.beams().size(), 1U);
    ASSERT_TRUE(p.beams()[0].valid());
    EXPECT_NEAR(p.beams()[0].triple()[0], 60.0, 1e-6);
  }
  for (const auto& p : by_sensor["dvl"]) {
    ASSERT_EQ(p.beams().size(), 4U);
    for (const auto& b : p.beams()) EXPECT_NEAR(b.triple()[0], 60.0 / std::cos(30.0 * M_PI / 180.0), 1e-5);
  }
  for (const auto& p : by_sensor["mbes"]) {
    ASSERT_EQ(p.beams().size(), 32U);
    for (const auto& b : p.beams()) {
      ASSERT_TRUE(b.valid());
      EXPECT_NEAR(b.triple()[0], 60.0 / std::cos(b.triple()[2]), 1e-5);
      EXPECT_TRUE(b.has_cov());
    }
  }
  std::size_t invalid = 0;
  std::size_t total = 0;
  for (const auto& p : by_sensor["noisy"]) {
    EXPECT_EQ(p.geometry(), msg::BeamGeometry::VECTOR_BM);
    for (const auto& b : p.beams()) {
      ++total;
      if (!b.valid()) {
        ++invalid;
        continue;
      }
      EXPECT_NEAR(b.triple()[2], 60.0, 3.0);  // hare1995 noise: ~0.5 m depth std at the swath edge
    }
  }
  EXPECT_EQ(total, 9U * 16U);
  EXPECT_GT(invalid, 0U);
  EXPECT_LT(invalid, total / 3);

  // The sensor evaluation tool on the same run: the noise-free sensors sit on the (noise-free, flat) DTM.
  const auto res = run({bin("sensor_residuals_cli"), "sensor", "residuals", out.string(), "--config",
                        (out / "config" / "sensors.yaml").string()});
  ASSERT_EQ(res.exit_code, 0) << res.output;
  const auto js = nlohmann::json::parse(read_file(out / "sensor_residuals.json"));
  for (const char* name : {"alt", "dvl", "mbes"}) {
    const auto& all = js["sensors"][name]["all"];
    EXPECT_EQ(all["count"].get<std::size_t>(), rate_and_count.at(name).second * by_sensor[name][0].beams().size()) << name;
    EXPECT_NEAR(all["mean_m"].get<double>(), 0.0, 1e-6) << name;
    EXPECT_NEAR(all["std_m"].get<double>(), 0.0, 1e-6) << name;
  }
  const auto& noisy = js["sensors"]["noisy"];
  EXPECT_EQ(noisy["invalid_beams"].get<std::size_t>(), invalid);
  EXPECT_EQ(noisy["beams"].size(), 16U);
  EXPECT_GT(noisy["all"]["std_m"].get<double>(), 0.01);
  EXPECT_LT(std::abs(noisy["all"]["mean_m"].get<double>()), 0.5);
  EXPECT_TRUE(fs::exists(out / "sensor_residuals.csv"));
}

TEST(SensorSimRun, SameSeedSamePings) {
  const auto a = fresh_dir("a");
  const auto b = fresh_dir("b");
  ASSERT_EQ(run({bin("terrlab"), "run", scenario_file(), "--out", a.string()}, std::chrono::seconds(120)).exit_code, 0);
  ASSERT_EQ(run({bin("terrlab"), "run", scenario_file(), "--out", b.string()}, std::chrono::seconds(120)).exit_code, 0);
  const auto ca = parse_mcap(read_file(a / "record.mcap"));
  const auto cb = parse_mcap(read_file(b / "record.mcap"));
  EXPECT_EQ(ca.payloads("BathyPing"), cb.payloads("BathyPing"));
  const auto c = fresh_dir("c");
  ASSERT_EQ(run({bin("terrlab"), "run", scenario_file(), "--out", c.string(), "--seed", "8"}, std::chrono::seconds(120)).exit_code, 0);
  EXPECT_NE(parse_mcap(read_file(c / "record.mcap")).payloads("BathyPing"), ca.payloads("BathyPing"));
}

}  // namespace
}  // namespace terrlab::testing

namespace terrlab::testing {
namespace {

TEST(SensorSimRun, MontereyFromTheScenarioSectionsWithResidualsAgainstTheDtm) {
  if (!std::filesystem::exists(std::filesystem::path(TERRLAB_SOURCE_DIR) / "../shared/data/monterey")) {
    GTEST_SKIP() << "no ../shared/data/monterey";
  }
  const auto out = fresh_dir();
  const auto r = run({bin("terrlab"), "run", std::string(TERRLAB_SENSOR_SCENARIOS) + "/monterey_native.yaml", "--out",
                      out.string()},
                     std::chrono::seconds(120));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto content = parse_mcap(read_file(out / "record.mcap"));
  std::map<std::string, std::size_t> count;
  std::size_t valid = 0;
  std::size_t beams = 0;
  for (auto& p : decode<msg::BathyPing>(content, "BathyPing")) {
    ++count[p.sensor()];
    for (const auto& b : p.beams()) valid += b.valid();
    beams += p.beams().size();
  }
  EXPECT_EQ(count["alt"], 10U);  // 0 .. 1.8 s at 5 Hz
  EXPECT_EQ(count["mbes"], 4U);  // 0 .. 1.5 s at 2 Hz
  EXPECT_GT(valid, beams * 9 / 10);
  // The runner wrote config/sensor_sim.yaml with absolute terrain paths: the tool's default.
  const auto res = run({bin("sensor_residuals_cli"), "sensor", "residuals", out.string(), "--no-plot"});
  ASSERT_EQ(res.exit_code, 0) << res.output;
  const auto js = nlohmann::json::parse(read_file(out / "sensor_residuals.json"));
  // The noise-free altimeter against a 4 m bilinear DTM resampled from the same truth (8 x 10 m cells):
  // representation error only, up to ~0.4 m where the track crosses a kink of the canyon head.
  EXPECT_LT(std::abs(js["sensors"]["alt"]["all"]["mean_m"].get<double>()), 0.6);
  EXPECT_LT(js["sensors"]["alt"]["all"]["std_m"].get<double>(), 0.3);
  EXPECT_LT(std::abs(js["sensors"]["mbes"]["all"]["p50_m"].get<double>()), 0.5);
}

}  // namespace
}  // namespace terrlab::testing

/// The one walk over a recording: TerrLab samples in log-time order with their topic, foreign channels
/// skipped (and reported), a TerrLab topic in another encoding refused.
#include "common/dds/recording_walk.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "common/dds/endpoints.h"
#include "common/mcap/writer.h"
#include "terrlab_msgs/vehicle_truth.h"

namespace terrlab::dds {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  return fs::temp_directory_path() / ("terrlab_recording_walk_" + std::to_string(getpid()) + "_" + name);
}

void write_truth(mcap::Writer& w, uint16_t channel, int64_t t_ns, double lat_rad) {
  msg::VehicleTruth m;
  m.header().stamp_ns(t_ns);
  m.lat_rad(lat_rad);
  const auto bytes = serialize(topic_info("VehicleTruth"), &m);
  w.write(channel, 0, static_cast<uint64_t>(t_ns), static_cast<uint64_t>(t_ns), bytes.data(), bytes.size());
}

TEST(RecordingWalk, PassesTerrLabSamplesInLogTimeOrderAndSkipsForeignChannels) {
  const fs::path file = scratch("mixed.mcap");
  {
    mcap::Writer w(file);
    const TopicInfo& truth = topic_info("VehicleTruth");
    const uint16_t schema = w.add_schema(truth.type_name, "omgidl", schema_text(truth));
    const uint16_t terrlab = w.add_channel(schema, truth.name, "cdr");
    const uint16_t foreign = w.add_channel(0, "/camera/raw", "x-bytes");
    const std::byte junk[3] = {std::byte{1}, std::byte{2}, std::byte{3}};
    write_truth(w, terrlab, 200, 0.2);
    w.write(foreign, 0, 150, 150, junk, sizeof junk);
    write_truth(w, terrlab, 100, 0.1);
    w.close();
  }
  std::vector<std::pair<int64_t, double>> seen;
  std::vector<std::string> skipped;
  for_each_recorded_sample(
      file,
      [&](const TopicInfo& topic, const mcap::Message& m) {
        EXPECT_EQ(topic.name, "VehicleTruth");
        const auto s = std::static_pointer_cast<msg::VehicleTruth>(deserialize(topic, m.data.data(), m.data.size()));
        seen.emplace_back(s->header().stamp_ns(), s->lat_rad());
      },
      [&](const mcap::Channel& c) { skipped.push_back(c.topic); });
  fs::remove(file);
  EXPECT_EQ(seen, (std::vector<std::pair<int64_t, double>>{{100, 0.1}, {200, 0.2}}));
  EXPECT_EQ(skipped, std::vector<std::string>{"/camera/raw"});
}

TEST(RecordingWalk, RefusesATerrLabTopicThatIsNotCdr) {
  const fs::path file = scratch("json.mcap");
  {
    mcap::Writer w(file);
    (void)w.add_channel(0, "VehicleTruth", "json");
    w.close();
  }
  try {
    for_each_recorded_sample(file, [](const TopicInfo&, const mcap::Message&) { FAIL() << "no sample expected"; });
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "channel VehicleTruth is not CDR (json)");
  }
  fs::remove(file);
}

TEST(RecordingWalk, AMissingFileIsAnErrorNamingIt) {
  try {
    for_each_recorded_sample(scratch("missing.mcap"), [](const TopicInfo&, const mcap::Message&) {});
    FAIL() << "expected an error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("missing.mcap"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace terrlab::dds

/// The contract's topic table: names, schemas for the recorder, and CDR round trips.
#include "common/dds/topics.h"

#include <gtest/gtest.h>

#include <set>

#include "common/dds/endpoints.h"

namespace terrlab::dds {
namespace {

TEST(Topics, EveryTopicOfTheDesignIsThereOnce) {
  std::set<std::string> names;
  for (const auto& t : all_topics()) names.insert(t.name);
  EXPECT_EQ(names, (std::set<std::string>{"VehicleTruth", "NavSolution", "BathyPing", "SensorInfo", "PositionFix",
                                          "FilterSnapshot", "ClockStep", "ClockAck", "ParticipantStatus",
                                          "ScenarioConfig"}));
  EXPECT_EQ(names.size(), all_topics().size());
  EXPECT_THROW(topic_info("Nope"), std::out_of_range);
}

TEST(Topics, SchemaTextIsSelfContainedIdl) {
  for (const auto& t : all_topics()) {
    const std::string s = schema_text(t);
    EXPECT_EQ(t.type_name, "terrlab::msg::" + t.name);
    EXPECT_NE(s.find("struct Header"), std::string::npos) << t.name;
    EXPECT_NE(s.find("struct " + t.name), std::string::npos) << t.name;
    EXPECT_EQ(s.find("#include"), std::string::npos) << t.name;
    EXPECT_EQ(s.find("#ifndef"), std::string::npos) << t.name;
  }
}

TEST(Topics, CdrRoundTripKeepsEveryField) {
  msg::BathyPing p;
  p.header().stamp_ns(123456789);
  p.header().source("sensor_sim");
  p.header().seq(42);
  p.sensor("mbes");
  p.geometry(msg::BeamGeometry::VECTOR_BM);
  p.beams().resize(2);
  p.beams()[1].triple({1.5, -2.5, 30.25});
  p.beams()[1].valid(true);
  p.beams()[1].has_cov(true);
  p.beams()[1].cov_m2({1, 2, 3, 4, 5, 6, 7, 8, 9});
  const auto& info = topic_info("BathyPing");
  const auto bytes = serialize(info, &p);
  ASSERT_GE(bytes.size(), 4u);
  EXPECT_EQ(bytes[0], std::byte{0});
  EXPECT_EQ(bytes[1], std::byte{1});  // CDR little endian
  auto back = deserialize(info, bytes.data(), bytes.size());
  EXPECT_TRUE(*static_cast<const msg::BathyPing*>(back.get()) == p);
  EXPECT_EQ(info.header(back.get()).seq(), 42u);
  // Truncated bytes are an error naming the topic, not a crash.
  EXPECT_THROW(
      {
        try {
          deserialize(info, bytes.data(), bytes.size() / 2);
        } catch (const DdsError& e) {
          EXPECT_NE(std::string(e.what()).find("BathyPing"), std::string::npos);
          throw;
        }
      },
      DdsError);
}

}  // namespace
}  // namespace terrlab::dds

/// Undecodable bytes from the wire give DdsError from deserialize() (and `false` from the registered type, so
/// Fast DDS drops the sample), never another exception. Regression inputs from tests/fuzz/wire_sample_fuzzer.
#include <gtest/gtest.h>

#include <cstddef>
#include <vector>

#include "common/dds/endpoints.h"
#include "common/dds/topics.h"

namespace terrlab::dds {
namespace {

std::vector<std::byte> bytes(std::initializer_list<int> v) {
  std::vector<std::byte> out;
  for (int b : v) out.push_back(static_cast<std::byte>(b));
  return out;
}

// Found by the fuzzer: encapsulation kind 0x27 made fastcdr throw BadParamException, which the generated
// ClockAckPubSubType::deserialize does not catch; it escaped to the caller (std::terminate in a reader).
TEST(WireBytes, BadEncapsulationIsADdsError) {
  const auto b = bytes({0x00, 0x27, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0xe1, 0xf5, 0x05,
                        0x00, 0x00, 0x00, 0x00, 0x05, 0x80, 0x00, 0x00, 0x73, 0x65, 0x65, 0x00, 0xe1, 0xf5, 0x05, 0x00,
                        0x00, 0x00, 0x00, 0x05, 0x80, 0x00, 0x00, 0x73, 0x65, 0x65, 0x64, 0x00, 0x00, 0x00, 0x00, 0x03,
                        0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xff, 0xff, 0xfb, 0x00});
  for (const auto& topic : all_topics()) {
    EXPECT_THROW((void)deserialize(topic, b.data(), b.size()), DdsError) << topic.name;
  }
}

TEST(WireBytes, TruncatedAndEmptyPayloadsAreDdsErrors) {
  for (const auto& topic : all_topics()) {
    auto sample = topic.make_sample();
    const auto full = serialize(topic, sample.get());
    EXPECT_THROW((void)deserialize(topic, full.data(), 0), DdsError) << topic.name;
    EXPECT_THROW((void)deserialize(topic, full.data(), 3), DdsError) << topic.name;
    EXPECT_THROW((void)deserialize(topic, full.data(), full.size() / 2), DdsError) << topic.name;
    EXPECT_NO_THROW((void)deserialize(topic, full.data(), full.size())) << topic.name;
  }
}

// A sequence length of 2^32 - 1 in a short payload: refused, not a 400 GB allocation.
TEST(WireBytes, HugeSequenceLengthIsADdsError) {
  const auto& topic = topic_info("BathyPing");
  msg::BathyPing ping;
  ping.sensor("dvl");
  auto b = serialize(topic, &ping);
  ASSERT_GE(b.size(), 4u);
  for (std::size_t i = b.size() - 4; i < b.size(); ++i) b[i] = std::byte{0xff};  // beams: the last field
  EXPECT_THROW((void)deserialize(topic, b.data(), b.size()), DdsError);
}

}  // namespace
}  // namespace terrlab::dds

/// libFuzzer target: samples from the wire. The first byte picks a topic of topics.h (all_topics() order),
/// the rest is its CDR payload (with the 4-byte encapsulation header) as a DataReader or the MCAP reader
/// gets it; it goes through deserialize() and then validate(). DdsError is deserialize()'s documented
/// error; validate() returns a reason and never throws.
#include <cstddef>
#include <cstdint>

#include "common/dds/endpoints.h"
#include "common/dds/topics.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const auto& topics = terrlab::dds::all_topics();
  const auto& topic = topics[data[0] % topics.size()];
  std::shared_ptr<void> sample;
  try {
    sample = terrlab::dds::deserialize(topic, reinterpret_cast<const std::byte*>(data + 1), size - 1);
  } catch (const terrlab::dds::DdsError&) {
    return 0;
  }
  (void)topic.validate(sample.get());
  (void)topic.header(sample.get()).source();
  return 0;
}

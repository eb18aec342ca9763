#include "common/dds/recording_walk.h"

#include <cstdint>
#include <map>
#include <stdexcept>

namespace terrlab::dds {

void for_each_recorded_sample(const mcap::Reader& reader, const RecordedSampleFn& fn,
                              const SkippedChannelFn& on_skipped) {
  std::map<uint16_t, const TopicInfo*> topic_of;
  for (const auto& [id, channel] : reader.channels()) {
    const TopicInfo* topic = nullptr;
    try {
      topic = &topic_info(channel.topic);
    } catch (const std::out_of_range&) {
      if (on_skipped) on_skipped(channel);
      continue;
    }
    if (channel.message_encoding != "cdr") {
      throw std::runtime_error("channel " + channel.topic + " is not CDR (" + channel.message_encoding + ")");
    }
    topic_of[id] = topic;
  }
  reader.for_each_message([&](const mcap::Message& m) {
    const auto it = topic_of.find(m.channel_id);
    if (it != topic_of.end()) fn(*it->second, m);
  });
}

void for_each_recorded_sample(const std::filesystem::path& record, const RecordedSampleFn& fn,
                              const SkippedChannelFn& on_skipped) {
  const mcap::Reader reader(record);
  for_each_recorded_sample(reader, fn, on_skipped);
}

}  // namespace terrlab::dds

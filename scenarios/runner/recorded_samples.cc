#include "scenarios/runner/recorded_samples.h"

#include <map>

namespace terrlab::runner {

void for_each_recorded_sample(const std::filesystem::path& record,
                              const std::function<void(const dds::TopicInfo&, const mcap::Message&)>& fn) {
  mcap::Reader reader(record);
  std::map<uint16_t, const dds::TopicInfo*> topic_of;
  for (const auto& [id, ch] : reader.channels()) {
    try {
      topic_of[id] = &dds::topic_info(ch.topic);
    } catch (const std::out_of_range&) {
    }
  }
  reader.for_each_message([&](const mcap::Message& m) {
    auto it = topic_of.find(m.channel_id);
    if (it != topic_of.end()) fn(*it->second, m);
  });
}

}  // namespace terrlab::runner

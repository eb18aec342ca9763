#include "common/dds/endpoints.h"

#include <spdlog/spdlog.h>

#include <cstdint>
#include <cstring>
#include <map>
#include <mutex>

#include <fastdds/rtps/common/SerializedPayload.h>

namespace terrlab::dds {

namespace fdds = eprosima::fastdds::dds;

namespace {

eprosima::fastrtps::Duration_t to_duration(std::chrono::nanoseconds t) {
  const auto s = std::chrono::duration_cast<std::chrono::seconds>(t);
  return eprosima::fastrtps::Duration_t(static_cast<int32_t>(s.count()), static_cast<uint32_t>((t - s).count()));
}

/// One TopicDataType per topic for (de)serialisation outside endpoints.
fdds::TopicDataType& type_of(const TopicInfo& topic) {
  static std::mutex mutex;
  static std::map<std::string, std::unique_ptr<fdds::TopicDataType>> types;
  std::lock_guard<std::mutex> lock(mutex);
  auto& t = types[topic.name];
  if (!t) t.reset(topic.make_type());
  return *t;
}

}  // namespace

UntypedWriter::UntypedWriter(Participant& participant, const TopicInfo& topic)
    : participant_(participant), topic_(topic) {
  writer_ = participant.publisher().create_datawriter_with_profile(&participant.topic(topic),
                                                                    writer_profile(topic.qos));
  if (!writer_) {
    throw DdsError("cannot create writer of " + topic.name + " in participant '" + participant.name() + "'");
  }
}

UntypedWriter::~UntypedWriter() { participant_.publisher().delete_datawriter(writer_); }

void UntypedWriter::write_raw(const void* sample) {
  PhaseTimer::Scope timed(write_time_);
  if (!writer_->write(const_cast<void*>(sample))) {
    throw DdsError("write of " + topic_.name + " by '" + participant_.name() + "' failed (history full or timeout)");
  }
  const auto& h = topic_.header(sample);
  auto& n = written_[h.source()];
  n = std::max(n, h.seq() + 1);
}

bool UntypedWriter::wait_for_acks(std::chrono::nanoseconds timeout) {
  return writer_->wait_for_acknowledgments(to_duration(timeout)) == ReturnCode_t::RETCODE_OK;
}

int UntypedWriter::matched_readers() const {
  fdds::PublicationMatchedStatus status;
  writer_->get_publication_matched_status(status);
  return status.current_count;
}

UntypedReader::UntypedReader(Participant& participant, const TopicInfo& topic, fdds::DataReaderListener* listener)
    : participant_(participant), topic_(topic) {
  reader_ = participant.subscriber().create_datareader_with_profile(&participant.topic(topic),
                                                                     reader_profile(topic.qos), listener);
  if (!reader_) {
    throw DdsError("cannot create reader of " + topic.name + " in participant '" + participant.name() + "'");
  }
}

UntypedReader::~UntypedReader() {
  reader_->set_listener(nullptr);
  participant_.subscriber().delete_datareader(reader_);
}

std::vector<std::shared_ptr<void>> UntypedReader::take_all() {
  std::vector<std::shared_ptr<void>> out;
  fdds::SampleInfo info;
  for (;;) {
    auto sample = topic_.make_sample();
    if (reader_->take_next_sample(sample.get(), &info) != ReturnCode_t::RETCODE_OK) break;
    if (!info.valid_data) continue;
    note_received(topic_.header(sample.get()));
    if (auto problem = topic_.validate(sample.get())) {
      reject(sample.get(), *problem);
      continue;
    }
    out.push_back(std::move(sample));
  }
  return out;
}

bool UntypedReader::wait_for_data(std::chrono::nanoseconds timeout) {
  return reader_->wait_for_unread_message(to_duration(timeout));
}

int UntypedReader::matched_writers() const {
  fdds::SubscriptionMatchedStatus status;
  reader_->get_subscription_matched_status(status);
  return status.current_count;
}

uint32_t UntypedReader::received(const std::string& source) const {
  auto it = received_.find(source);
  return it == received_.end() ? 0 : std::min(it->second.next_seq, it->second.count);
}

bool UntypedReader::has_all(const std::vector<msg::WriterCount>& counts, std::string* missing) const {
  for (const auto& c : counts) {
    if (c.topic() != topic_.name) continue;
    const uint32_t have = received(c.source());
    if (have < c.count()) {
      if (missing) {
        *missing = std::to_string(have) + " of the " + std::to_string(c.count()) + " " + topic_.name + " samples of '" +
                   c.source() + "' arrived";
      }
      return false;
    }
  }
  return true;
}

void UntypedReader::reject(const void* sample, const std::string& why) {
  const uint64_t n = ++rejected_;
  if (n <= 5 || n % 1000 == 0) {
    spdlog::warn("{}: rejected {} sample #{} from '{}': {}", participant_.name(), topic_.name, n,
                 topic_.header(sample).source(), why);
  }
}

std::vector<std::byte> serialize(const TopicInfo& topic, const void* sample) {
  auto& type = type_of(topic);
  const uint32_t size = type.getSerializedSizeProvider(const_cast<void*>(sample))();
  eprosima::fastrtps::rtps::SerializedPayload_t payload(size);
  if (!type.serialize(const_cast<void*>(sample), &payload)) {
    throw DdsError("cannot serialise a " + topic.name + " sample");
  }
  const auto* begin = reinterpret_cast<const std::byte*>(payload.data);
  return std::vector<std::byte>(begin, begin + payload.length);
}

std::shared_ptr<void> deserialize(const TopicInfo& topic, const std::byte* data, std::size_t size) {
  auto& type = type_of(topic);
  if (size > UINT32_MAX) throw DdsError("cannot decode a " + topic.name + " sample of " + std::to_string(size) + " bytes");
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<uint32_t>(size));
  if (size > 0) std::memcpy(payload.data, data, size);
  payload.length = static_cast<uint32_t>(size);
  auto sample = topic.make_sample();
  if (!type.deserialize(&payload, sample.get())) {
    throw DdsError("cannot decode a " + topic.name + " sample of " + std::to_string(size) + " bytes");
  }
  return sample;
}

}  // namespace terrlab::dds

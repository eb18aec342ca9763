#pragma once
/// Typed and type-erased DataWriter / DataReader wrappers (RAII, QoS from the profile of the topic's class).
/// Readers validate every sample from the wire (validate.h) and count what they refuse.
#include <atomic>
#include <algorithm>
#include <chrono>
#include <map>
#include <string>
#include <cstdint>
#include <memory>
#include <vector>

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>

#include "common/dds/lockstep_profile.h"
#include "common/dds/participant.h"
#include "common/dds/topics.h"
#include "terrlab_msgs/clock.h"

namespace terrlab::dds {

class UntypedWriter {
 public:
  UntypedWriter(Participant& participant, const TopicInfo& topic);
  ~UntypedWriter();
  UntypedWriter(const UntypedWriter&) = delete;
  UntypedWriter& operator=(const UntypedWriter&) = delete;

  /// Writes the sample as it is (header included); throws DdsError when the write fails.
  void write_raw(const void* sample);
  /// True when every matched reliable reader acknowledged everything written so far.
  bool wait_for_acks(std::chrono::nanoseconds timeout);
  int matched_readers() const;
  const TopicInfo& topic() const { return topic_; }
  eprosima::fastdds::dds::DataWriter& dds() { return *writer_; }
  /// Samples written so far per header.source (max seq + 1): what the lockstep counts announce.
  const std::map<std::string, uint32_t>& written() const { return written_; }
  /// Wall time spent in write_raw (serialisation and delivery to every matched reader).
  const PhaseTimer& write_time() const { return write_time_; }

 protected:
  Participant& participant_;
  const TopicInfo& topic_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  std::map<std::string, uint32_t> written_;
  PhaseTimer write_time_;
};

template <class T>
class Writer : public UntypedWriter {
 public:
  explicit Writer(Participant& participant) : UntypedWriter(participant, topic_info(TopicTraits<T>::name)) {}
  /// Stamps header.source (this participant) and header.seq (per writer, from 0), then writes.
  void write(T& sample) {
    sample.header().source(participant_.name());
    sample.header().seq(next_seq_++);
    write_raw(&sample);
  }

 private:
  uint32_t next_seq_ = 0;
};

class UntypedReader {
 public:
  /// listener (optional) is told of new data; it must outlive the reader.
  UntypedReader(Participant& participant, const TopicInfo& topic,
                eprosima::fastdds::dds::DataReaderListener* listener = nullptr);
  ~UntypedReader();
  UntypedReader(const UntypedReader&) = delete;
  UntypedReader& operator=(const UntypedReader&) = delete;

  /// Takes every available valid sample (objects made by topic().make_sample); invalid ones are counted and logged.
  std::vector<std::shared_ptr<void>> take_all();
  /// Blocks until unread data is available or the timeout passes.
  bool wait_for_data(std::chrono::nanoseconds timeout);
  uint64_t rejected() const { return rejected_; }
  int matched_writers() const;
  /// Samples received so far from a source: max seq + 1, unless fewer samples than that arrived (a writer
  /// whose KEEP_LAST history replaced a sample before this reader had it): then the number that arrived, so
  /// that has_all keeps waiting and the loss is named instead of hidden.
  uint32_t received(const std::string& source) const;
  /// True when, for every count of this reader's topic, that many samples of the source have arrived;
  /// otherwise `missing` says which.
  bool has_all(const std::vector<msg::WriterCount>& counts, std::string* missing = nullptr) const;
  const TopicInfo& topic() const { return topic_; }
  eprosima::fastdds::dds::DataReader& dds() { return *reader_; }

 protected:
  /// Counts and logs a refused sample (the first few of each reader in full, then every 1000th).
  void reject(const void* sample, const std::string& why);
  void note_received(const msg::Header& h) {
    auto& n = received_[h.source()];
    n.next_seq = std::max(n.next_seq, h.seq() + 1);
    ++n.count;
  }
  struct Received {
    uint32_t next_seq = 0;  ///< max seq + 1
    uint32_t count = 0;     ///< samples that arrived
  };
  std::map<std::string, Received> received_;

  Participant& participant_;
  const TopicInfo& topic_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  std::atomic<uint64_t> rejected_{0};
};

template <class T>
class Reader : public UntypedReader {
 public:
  explicit Reader(Participant& participant, eprosima::fastdds::dds::DataReaderListener* listener = nullptr)
      : UntypedReader(participant, topic_info(TopicTraits<T>::name), listener) {}

  /// Takes every available valid sample, in arrival order.
  std::vector<T> take() {
    std::vector<T> out;
    eprosima::fastdds::dds::SampleInfo info;
    T sample;
    while (reader_->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      note_received(sample.header());
      if (auto problem = topic_.validate(&sample)) {
        reject(&sample, *problem);
        continue;
      }
      out.push_back(std::move(sample));
      sample = T();
    }
    return out;
  }
};

/// Serialised CDR payload (with its 4-byte encapsulation header) of a sample, as recorded in MCAP.
std::vector<std::byte> serialize(const TopicInfo& topic, const void* sample);
/// The inverse; throws DdsError naming the topic when the bytes do not decode.
std::shared_ptr<void> deserialize(const TopicInfo& topic, const std::byte* data, std::size_t size);

}  // namespace terrlab::dds

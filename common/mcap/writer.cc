#include "common/mcap/writer.h"

#include <cerrno>
#include <cstring>
#include <limits>
#include <type_traits>

#include "common/mcap/records.h"

namespace terrlab::mcap {

namespace {

std::string errno_text() { return std::strerror(errno); }

/// A Schema record, the same in a chunk and in the summary.
void put_schema(ByteSink& sink, const Schema& s) {
  const std::size_t rec = sink.begin_record(Op::kSchema);
  sink.u16(s.id);
  sink.str(s.name);
  sink.str(s.encoding);
  sink.str(s.data);
  sink.end_record(rec);
}

/// A Channel record, the same in a chunk and in the summary.
void put_channel(ByteSink& sink, const Channel& c) {
  const std::size_t rec = sink.begin_record(Op::kChannel);
  sink.u16(c.id);
  sink.u16(c.schema_id);
  sink.str(c.topic);
  sink.str(c.message_encoding);
  sink.string_map(c.metadata);
  sink.end_record(rec);
}

/// A u32 byte length, then each (key, value) of `pairs`: the MessageIndex array of (log time, offset)
/// and the Map<uint16, uint64> of the Statistics and ChunkIndex records. The key is written as wide
/// as its type (u16 channel id or u64 time).
template <class Pairs>
void put_pairs(ByteSink& sink, const Pairs& pairs) {
  using Key = std::remove_cvref_t<decltype(pairs.begin()->first)>;
  static_assert(std::is_same_v<Key, uint16_t> || std::is_same_v<Key, uint64_t>);
  const std::size_t length = sink.begin_u32_length();
  for (const auto& [key, value] : pairs) {
    if constexpr (std::is_same_v<Key, uint16_t>) {
      sink.u16(key);
    } else {
      sink.u64(key);
    }
    sink.u64(value);
  }
  sink.end_u32_length(length);
}

}  // namespace

Writer::Writer(const std::filesystem::path& file, WriterOptions options)
    : path_(file.string()), options_(std::move(options)) {
  file_ = std::fopen(path_.c_str(), "wb");
  if (file_ == nullptr) throw Error(path_ + ": cannot create MCAP file: " + errno_text());
  try {
    std::vector<std::byte> head;
    ByteSink sink(head);
    sink.bytes(kMagic, kMagicSize);
    const std::size_t rec = sink.begin_record(Op::kHeader);
    sink.str(options_.profile);
    sink.str(options_.library);
    sink.end_record(rec);
    emit(head.data(), head.size());
    if (std::fflush(file_) != 0) throw Error(path_ + ": fflush failed: " + errno_text());
  } catch (...) {
    std::fclose(file_);
    file_ = nullptr;
    throw;
  }
}

Writer::~Writer() {
  try {
    close();
  } catch (...) {  // destructor never throws; the file stays recoverable up to the last flushed chunk
  }
  if (file_ != nullptr) {
    std::fclose(file_);
    file_ = nullptr;
  }
}

void Writer::check_open(const char* what) const {
  if (closed_) throw Error(path_ + ": " + what + " after close()");
  if (failed_) throw Error(path_ + ": " + what + " after an earlier write error");
}

void Writer::emit(const void* data, std::size_t size) {
  if (size == 0) return;
  if (std::fwrite(data, 1, size, file_) != size) {
    failed_ = true;
    throw Error(path_ + ": write of " + std::to_string(size) + " bytes at offset " + std::to_string(offset_) +
                " failed: " + errno_text());
  }
  if (in_data_section_) data_crc_ = crc32_update(data_crc_, data, size);
  offset_ += size;
}

uint16_t Writer::add_schema(const std::string& name, const std::string& encoding, const std::string& data) {
  check_open("add_schema");
  if (schemas_.size() >= std::numeric_limits<uint16_t>::max()) throw Error(path_ + ": too many schemas");
  const auto id = static_cast<uint16_t>(schemas_.size() + 1);
  schemas_[id] = Schema{id, name, encoding, data};
  // Definitions live in the chunk stream so a linear reader meets them before the messages using them.
  ByteSink sink(chunk_);
  put_schema(sink, schemas_[id]);
  return id;
}

uint16_t Writer::add_channel(uint16_t schema_id, const std::string& topic, const std::string& message_encoding,
                             const std::map<std::string, std::string>& metadata) {
  check_open("add_channel");
  if (schema_id != 0 && schemas_.count(schema_id) == 0) {
    throw Error(path_ + ": add_channel('" + topic + "'): unknown schema id " + std::to_string(schema_id));
  }
  if (channels_.size() >= std::numeric_limits<uint16_t>::max()) throw Error(path_ + ": too many channels");
  const auto id = static_cast<uint16_t>(channels_.size() + 1);
  channels_[id] = Channel{id, schema_id, topic, message_encoding, metadata};
  channel_counts_[id] = 0;
  ByteSink sink(chunk_);
  put_channel(sink, channels_[id]);
  return id;
}

void Writer::write(uint16_t channel_id, uint32_t sequence, uint64_t log_time_ns, uint64_t publish_time_ns,
                   const void* data, std::size_t size) {
  check_open("write");
  if (channels_.count(channel_id) == 0) {
    throw Error(path_ + ": write: unknown channel id " + std::to_string(channel_id));
  }
  if (size > 0 && data == nullptr) throw Error(path_ + ": write: null data with non-zero size");
  ByteSink sink(chunk_);
  const std::size_t rec = sink.begin_record(Op::kMessage);
  sink.u16(channel_id);
  sink.u32(sequence);
  sink.u64(log_time_ns);
  sink.u64(publish_time_ns);
  sink.bytes(data, size);
  sink.end_record(rec);

  chunk_index_[channel_id].emplace_back(log_time_ns, rec);
  if (chunk_messages_ == 0 || log_time_ns < chunk_start_time_) chunk_start_time_ = log_time_ns;
  if (chunk_messages_ == 0 || log_time_ns > chunk_end_time_) chunk_end_time_ = log_time_ns;
  if (message_count_ == 0 || log_time_ns < start_time_) start_time_ = log_time_ns;
  if (message_count_ == 0 || log_time_ns > end_time_) end_time_ = log_time_ns;
  ++chunk_messages_;
  ++message_count_;
  ++channel_counts_[channel_id];

  if (chunk_.size() >= options_.chunk_size_bytes) close_chunk();
}

void Writer::close_chunk() {
  if (chunk_.empty()) return;
  ChunkIndexEntry entry;
  entry.start_time = chunk_messages_ ? chunk_start_time_ : 0;
  entry.end_time = chunk_messages_ ? chunk_end_time_ : 0;
  entry.chunk_offset = offset_;
  entry.records_size = chunk_.size();

  std::vector<std::byte> head;
  ByteSink sink(head);
  sink.u8(static_cast<uint8_t>(Op::kChunk));
  const uint64_t content = 8 + 8 + 8 + 4 + 4 + 8 + static_cast<uint64_t>(chunk_.size());
  sink.u64(content);
  sink.u64(entry.start_time);
  sink.u64(entry.end_time);
  sink.u64(chunk_.size());
  sink.u32(crc32_update(0, chunk_.data(), chunk_.size()));
  sink.str("");  // no compression
  sink.u64(chunk_.size());
  emit(head.data(), head.size());
  emit(chunk_.data(), chunk_.size());
  entry.chunk_length = kRecordPrefixSize + content;

  // One MessageIndex per channel present in the chunk, in channel-id order.
  std::vector<std::byte> index;
  ByteSink isink(index);
  for (const auto& [channel_id, entries] : chunk_index_) {
    entry.message_index_offsets[channel_id] = offset_ + index.size();
    const std::size_t rec = isink.begin_record(Op::kMessageIndex);
    isink.u16(channel_id);
    put_pairs(isink, entries);
    isink.end_record(rec);
  }
  emit(index.data(), index.size());
  entry.message_index_length = index.size();
  if (std::fflush(file_) != 0) {
    failed_ = true;
    throw Error(path_ + ": fflush failed: " + errno_text());
  }

  chunk_indexes_.push_back(std::move(entry));
  chunk_.clear();
  chunk_index_.clear();
  chunk_messages_ = 0;
  chunk_start_time_ = chunk_end_time_ = 0;
}

void Writer::flush() {
  check_open("flush");
  close_chunk();
  if (std::fflush(file_) != 0) {
    failed_ = true;
    throw Error(path_ + ": fflush failed: " + errno_text());
  }
}

uint64_t Writer::message_count() const { return message_count_; }

void Writer::close() {
  if (closed_) return;
  closed_ = true;
  if (failed_ || file_ == nullptr) {
    if (file_ != nullptr) std::fclose(file_);
    file_ = nullptr;
    return;
  }
  try {
    finish();
  } catch (...) {
    std::fclose(file_);
    file_ = nullptr;
    throw;
  }
  const int rc = std::fclose(file_);
  file_ = nullptr;
  if (rc != 0) throw Error(path_ + ": fclose failed: " + errno_text());
}

void Writer::finish() {
  close_chunk();

  {  // DataEnd: CRC of every byte from the leading magic up to here.
    std::vector<std::byte> rec;
    ByteSink sink(rec);
    const std::size_t r = sink.begin_record(Op::kDataEnd);
    sink.u32(data_crc_);
    sink.end_record(r);
    in_data_section_ = false;
    emit(rec.data(), rec.size());
  }

  const uint64_t summary_start = offset_;
  std::vector<std::byte> summary;
  ByteSink sink(summary);
  struct Group {
    Op op;
    uint64_t start, length;
  };
  std::vector<Group> groups;
  auto group_begin = [&]() { return summary.size(); };
  auto group_end = [&](Op op, std::size_t begin) {
    if (summary.size() > begin) groups.push_back({op, summary_start + begin, summary.size() - begin});
  };

  std::size_t g = group_begin();
  for (const auto& [id, s] : schemas_) put_schema(sink, s);
  group_end(Op::kSchema, g);

  g = group_begin();
  for (const auto& [id, c] : channels_) put_channel(sink, c);
  group_end(Op::kChannel, g);

  g = group_begin();
  {
    const std::size_t r = sink.begin_record(Op::kStatistics);
    sink.u64(message_count_);
    sink.u16(static_cast<uint16_t>(schemas_.size()));
    sink.u32(static_cast<uint32_t>(channels_.size()));
    sink.u32(0);  // attachments
    sink.u32(0);  // metadata
    sink.u32(static_cast<uint32_t>(chunk_indexes_.size()));
    sink.u64(message_count_ ? start_time_ : 0);
    sink.u64(message_count_ ? end_time_ : 0);
    put_pairs(sink, channel_counts_);
    sink.end_record(r);
  }
  group_end(Op::kStatistics, g);

  g = group_begin();
  for (const auto& ci : chunk_indexes_) {
    const std::size_t r = sink.begin_record(Op::kChunkIndex);
    sink.u64(ci.start_time);
    sink.u64(ci.end_time);
    sink.u64(ci.chunk_offset);
    sink.u64(ci.chunk_length);
    put_pairs(sink, ci.message_index_offsets);
    sink.u64(ci.message_index_length);
    sink.str("");
    sink.u64(ci.records_size);  // compressed_size == uncompressed_size: no compression
    sink.u64(ci.records_size);
    sink.end_record(r);
  }
  group_end(Op::kChunkIndex, g);

  const uint64_t summary_offset_start = summary_start + summary.size();
  for (const auto& grp : groups) {
    const std::size_t r = sink.begin_record(Op::kSummaryOffset);
    sink.u8(static_cast<uint8_t>(grp.op));
    sink.u64(grp.start);
    sink.u64(grp.length);
    sink.end_record(r);
  }

  // Footer; its CRC covers the summary and summary-offset sections plus the footer up to summary_crc.
  sink.u8(static_cast<uint8_t>(Op::kFooter));
  sink.u64(kFooterContentSize);
  sink.u64(summary_start);
  sink.u64(summary_offset_start);
  sink.u32(crc32_update(0, summary.data(), summary.size()));
  sink.bytes(kMagic, kMagicSize);
  emit(summary.data(), summary.size());
  if (std::fflush(file_) != 0) throw Error(path_ + ": fflush failed: " + errno_text());
}

}  // namespace terrlab::mcap

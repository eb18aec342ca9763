#pragma once
/// MCAP file writer (https://mcap.dev/spec): chunked, indexed, deterministic output.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "common/mcap/types.h"

namespace terrlab::mcap {

/// Writes an MCAP file: uncompressed chunks (compression ""), each followed by its MessageIndex records;
/// on close(): DataEnd (with data-section CRC), the summary section (Schema, Channel, Statistics, ChunkIndex records)
/// with SummaryOffset records, Footer with summary CRC, closing magic. Chunks are flushed to disk as they fill so a
/// crash of the writer loses at most the open chunk (a reader can recover the rest without a summary).
/// The same sequence of calls always gives byte-identical files.
class Writer {
 public:
  /// Throws Error if the file cannot be created.
  Writer(const std::filesystem::path& file, WriterOptions options = {});
  /// close()s, never throws.
  ~Writer();
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  /// Ids start at 1.
  uint16_t add_schema(const std::string& name, const std::string& encoding, const std::string& data);
  /// schema_id 0 means no schema; otherwise it must come from add_schema(). Ids start at 1.
  uint16_t add_channel(uint16_t schema_id, const std::string& topic, const std::string& message_encoding,
                       const std::map<std::string, std::string>& metadata = {});
  /// Appends one message to the open chunk; throws Error for an unknown channel or after close().
  void write(uint16_t channel_id, uint32_t sequence, uint64_t log_time_ns, uint64_t publish_time_ns,
             const void* data, std::size_t size);
  /// Closes the open chunk and fflushes.
  void flush();
  /// Finishes the file; idempotent. Throws Error on an I/O failure.
  void close();
  uint64_t message_count() const;

 private:
  struct ChunkIndexEntry {
    uint64_t start_time = 0, end_time = 0;
    uint64_t chunk_offset = 0, chunk_length = 0;
    std::map<uint16_t, uint64_t> message_index_offsets;
    uint64_t message_index_length = 0;
    uint64_t records_size = 0;
  };

  void check_open(const char* what) const;
  /// Writes raw bytes at the end of the file, updating the offset (and data CRC while in the data section).
  void emit(const void* data, std::size_t size);
  void close_chunk();
  void finish();

  std::string path_;
  WriterOptions options_;
  std::FILE* file_ = nullptr;
  bool closed_ = false;
  bool failed_ = false;
  bool in_data_section_ = true;
  uint64_t offset_ = 0;
  uint32_t data_crc_ = 0;

  std::map<uint16_t, Schema> schemas_;
  std::map<uint16_t, Channel> channels_;

  // Open chunk.
  std::vector<std::byte> chunk_;
  uint64_t chunk_start_time_ = 0, chunk_end_time_ = 0;
  uint64_t chunk_messages_ = 0;
  std::map<uint16_t, std::vector<std::pair<uint64_t, uint64_t>>> chunk_index_;  // channel -> (log_time, offset)

  // Summary data.
  std::vector<ChunkIndexEntry> chunk_indexes_;
  std::map<uint16_t, uint64_t> channel_counts_;
  uint64_t message_count_ = 0;
  uint64_t start_time_ = 0, end_time_ = 0;
};

}  // namespace terrlab::mcap

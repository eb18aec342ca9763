#pragma once
/// MCAP file reader (https://mcap.dev/spec) for uncompressed files, with recovery of truncated recordings.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/mcap/types.h"

namespace terrlab::mcap {

/// Reads an MCAP file. Uses the summary when present; when the file is truncated (no footer/summary), recovers
/// every complete chunk/message by a linear scan and reports recovered()==true. Corrupt data -> Error naming offset.
/// Only uncompressed chunks (compression "") are supported; others give an Error.
class Reader {
 public:
  explicit Reader(const std::filesystem::path& file);
  const std::map<uint16_t, Schema>& schemas() const;
  const std::map<uint16_t, Channel>& channels() const;
  /// Calls f for every message in log-time order (stable for equal times: file order).
  void for_each_message(const std::function<void(const Message&)>& f) const;
  /// From Statistics when present, else counted.
  std::map<uint16_t, uint64_t> message_counts() const;
  /// True when the file had no valid footer (truncated) and was read by a linear scan.
  bool recovered() const;
  /// The Header record's profile and library strings.
  const std::string& profile() const { return profile_; }
  const std::string& library() const { return library_; }

 private:
  class File;
  /// A run of messages read together: a chunk record or (linear scan only) loose messages outside chunks.
  struct Block {
    uint64_t offset = 0;      // file offset of the chunk record
    uint64_t length = 0;      // whole record length incl. opcode and length prefix
    uint64_t start_time = 0;  // earliest log time
    bool is_loose = false;
    std::vector<Message> loose;
  };

  void read_header(File& in);
  bool read_footer(File& in, uint64_t* summary_start, uint32_t* summary_crc);
  void read_summary(File& in, uint64_t summary_start, uint32_t summary_crc);
  void linear_scan(File& in, bool file_complete);
  /// Parses one chunk record's content; with defs != nullptr adds its Schema/Channel records there.
  /// Calls on_message for each message in file order.
  void parse_chunk(const std::vector<std::byte>& content, uint64_t content_offset, Reader* defs,
                   const std::function<void(Message&&)>& on_message, uint64_t* start_time) const;
  void add_schema(Schema s, uint64_t offset);
  void add_channel(Channel c, uint64_t offset);

  std::string path_;
  uint64_t size_ = 0;
  bool recovered_ = false;
  std::string profile_, library_;
  std::map<uint16_t, Schema> schemas_;
  std::map<uint16_t, Channel> channels_;
  std::optional<std::map<uint16_t, uint64_t>> stats_counts_;
  std::optional<std::map<uint16_t, uint64_t>> counted_;
  std::vector<Block> blocks_;  // in file order
};

}  // namespace terrlab::mcap

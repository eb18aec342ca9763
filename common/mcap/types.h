#pragma once
/// Plain records shared by the MCAP Writer and Reader.

#include <cstddef>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace terrlab::mcap {

/// Any MCAP write or read failure; read errors name the file and the byte offset.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A schema (e.g. IDL text with encoding "omgidl"). Ids start at 1.
struct Schema {
  uint16_t id = 0;
  std::string name, encoding;
  std::string data;
};

/// One stream of messages on a topic; schema_id 0 means "no schema".
struct Channel {
  uint16_t id = 0;
  uint16_t schema_id = 0;
  std::string topic, message_encoding;
  std::map<std::string, std::string> metadata;
};

/// One timestamped message (times in ns; log time = simulation time for TerrLab recordings).
struct Message {
  uint16_t channel_id = 0;
  uint32_t sequence = 0;
  uint64_t log_time_ns = 0, publish_time_ns = 0;
  std::vector<std::byte> data;
};

struct WriterOptions {
  std::string profile;
  std::string library = "terrlab";
  /// A chunk is closed and written once its uncompressed records reach this size.
  std::size_t chunk_size_bytes = 1 << 20;
};

}  // namespace terrlab::mcap

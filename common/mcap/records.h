#pragma once
/// MCAP record opcodes and little-endian (de)serialisation helpers shared by Writer and Reader.
/// Layouts follow the MCAP specification (https://mcap.dev/spec), major version 0.

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "common/mcap/types.h"

namespace terrlab::mcap {

/// The 8 magic bytes at both ends of every MCAP file.
inline constexpr unsigned char kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};
inline constexpr std::size_t kMagicSize = sizeof(kMagic);

/// Record opcodes (single byte, followed by a uint64 content length).
enum class Op : uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0A,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

/// opcode (1) + content length (8).
inline constexpr std::size_t kRecordPrefixSize = 9;
/// Footer content: summary_start, summary_offset_start, summary_crc.
inline constexpr std::size_t kFooterContentSize = 8 + 8 + 4;
/// Message content before the payload: channel_id, sequence, log_time, publish_time.
inline constexpr std::size_t kMessageFixedSize = 2 + 4 + 8 + 8;

/// Appends little-endian fields to a byte buffer.
class ByteSink {
 public:
  explicit ByteSink(std::vector<std::byte>& out) : out_(out) {}
  void u8(uint8_t v) { out_.push_back(static_cast<std::byte>(v)); }
  void u16(uint16_t v) { put_le(v, 2); }
  void u32(uint32_t v) { put_le(v, 4); }
  void u64(uint64_t v) { put_le(v, 8); }
  void bytes(const void* data, std::size_t size);
  /// uint32 length-prefixed UTF-8 string (also used for uint32-prefixed Bytes).
  void str(std::string_view s);
  void string_map(const std::map<std::string, std::string>& m);
  /// Starts a record: writes opcode and a placeholder length; returns the position for end_record().
  std::size_t begin_record(Op op);
  /// Patches the content length of the record begun at `start`.
  void end_record(std::size_t start);
  /// Reserves a uint32 length prefix (for maps/arrays); returns its position.
  std::size_t begin_u32_length();
  void end_u32_length(std::size_t start);
  std::size_t size() const { return out_.size(); }

 private:
  void put_le(uint64_t v, int n);
  std::vector<std::byte>& out_;
};

/// Bounds-checked little-endian reader over a byte span; errors name the file and absolute offset.
class ByteSource {
 public:
  /// `base` is the absolute file offset of data[0] (for error messages).
  ByteSource(const std::byte* data, std::size_t size, uint64_t base, const std::string* file)
      : data_(data), size_(size), base_(base), file_(file) {}
  uint8_t u8();
  uint16_t u16();
  uint32_t u32();
  uint64_t u64();
  std::string str();
  std::map<std::string, std::string> string_map();
  /// Returns a pointer to the next n bytes and skips them.
  const std::byte* take(std::size_t n);
  std::size_t remaining() const { return size_ - pos_; }
  std::size_t pos() const { return pos_; }
  uint64_t abs_pos() const { return base_ + pos_; }
  [[noreturn]] void fail(const std::string& what) const;

 private:
  uint64_t get_le(int n);
  const std::byte* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  uint64_t base_;
  const std::string* file_;
};

/// "FILE: offset N: what" — the format of every read error.
std::string error_at(const std::string& file, uint64_t offset, const std::string& what);

/// zlib CRC-32 helpers.
uint32_t crc32_update(uint32_t crc, const void* data, std::size_t size);

}  // namespace terrlab::mcap

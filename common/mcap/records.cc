#include "common/mcap/records.h"

#include <zlib.h>

#include <cstring>
#include <limits>

namespace terrlab::mcap {

void ByteSink::put_le(uint64_t v, int n) {
  for (int i = 0; i < n; ++i) {
    out_.push_back(static_cast<std::byte>((v >> (8 * i)) & 0xFFu));
  }
}

void ByteSink::bytes(const void* data, std::size_t size) {
  if (size == 0) return;
  const auto* p = static_cast<const std::byte*>(data);
  out_.insert(out_.end(), p, p + size);
}

void ByteSink::str(std::string_view s) {
  if (s.size() > std::numeric_limits<uint32_t>::max()) throw Error("mcap: string longer than 4 GiB");
  u32(static_cast<uint32_t>(s.size()));
  bytes(s.data(), s.size());
}

void ByteSink::string_map(const std::map<std::string, std::string>& m) {
  const std::size_t start = begin_u32_length();
  for (const auto& [key, value] : m) {  // std::map: sorted keys, deterministic bytes
    str(key);
    str(value);
  }
  end_u32_length(start);
}

std::size_t ByteSink::begin_record(Op op) {
  const std::size_t start = out_.size();
  u8(static_cast<uint8_t>(op));
  u64(0);
  return start;
}

void ByteSink::end_record(std::size_t start) {
  const uint64_t len = out_.size() - start - kRecordPrefixSize;
  for (int i = 0; i < 8; ++i) {
    out_[start + 1 + i] = static_cast<std::byte>((len >> (8 * i)) & 0xFFu);
  }
}

std::size_t ByteSink::begin_u32_length() {
  const std::size_t start = out_.size();
  u32(0);
  return start;
}

void ByteSink::end_u32_length(std::size_t start) {
  const uint64_t len = out_.size() - start - 4;
  if (len > std::numeric_limits<uint32_t>::max()) throw Error("mcap: map/array longer than 4 GiB");
  for (int i = 0; i < 4; ++i) {
    out_[start + i] = static_cast<std::byte>((len >> (8 * i)) & 0xFFu);
  }
}

std::string error_at(const std::string& file, uint64_t offset, const std::string& what) {
  return file + ": offset " + std::to_string(offset) + ": " + what;
}

void ByteSource::fail(const std::string& what) const {
  throw Error(error_at(file_ ? *file_ : std::string("<memory>"), abs_pos(), what));
}

const std::byte* ByteSource::take(std::size_t n) {
  if (n > remaining()) {
    fail("field of " + std::to_string(n) + " bytes overruns its record (" + std::to_string(remaining()) +
         " bytes left)");
  }
  const std::byte* p = data_ + pos_;
  pos_ += n;
  return p;
}

uint64_t ByteSource::get_le(int n) {
  const std::byte* p = take(static_cast<std::size_t>(n));
  uint64_t v = 0;
  for (int i = 0; i < n; ++i) v |= static_cast<uint64_t>(std::to_integer<uint8_t>(p[i])) << (8 * i);
  return v;
}

uint8_t ByteSource::u8() { return static_cast<uint8_t>(get_le(1)); }
uint16_t ByteSource::u16() { return static_cast<uint16_t>(get_le(2)); }
uint32_t ByteSource::u32() { return static_cast<uint32_t>(get_le(4)); }
uint64_t ByteSource::u64() { return get_le(8); }

std::string ByteSource::str() {
  const uint32_t n = u32();
  const std::byte* p = take(n);
  return std::string(reinterpret_cast<const char*>(p), n);
}

std::map<std::string, std::string> ByteSource::string_map() {
  const uint32_t n = u32();
  const std::byte* p = take(n);
  ByteSource inner(p, n, abs_pos() - n, file_);
  std::map<std::string, std::string> m;
  while (inner.remaining() > 0) {
    std::string key = inner.str();
    std::string value = inner.str();
    m[std::move(key)] = std::move(value);
  }
  return m;
}

uint32_t crc32_update(uint32_t crc, const void* data, std::size_t size) {
  const auto* p = static_cast<const Bytef*>(data);
  uLong c = crc;
  while (size > 0) {  // zlib takes uInt lengths; feed in bounded pieces
    const uInt piece = size > (1u << 30) ? (1u << 30) : static_cast<uInt>(size);
    c = ::crc32(c, p, piece);
    p += piece;
    size -= piece;
  }
  return static_cast<uint32_t>(c);
}

}  // namespace terrlab::mcap

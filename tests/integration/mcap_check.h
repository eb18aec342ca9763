#pragma once
/// An independent, minimal MCAP reader written for the tests (it does not use common/mcap): it walks the
/// record framing of the whole file and of every chunk, and collects schemas, channels and messages.
#include <cstdint>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace terrlab::testing {

struct McapContent {
  struct Schema { std::string name, encoding, data; };
  struct Channel { uint16_t schema_id; std::string topic, encoding; };
  struct Msg { uint16_t channel; uint64_t log_time; std::string payload; };
  std::map<uint16_t, Schema> schemas;
  std::map<uint16_t, Channel> channels;
  std::vector<Msg> messages;          ///< in file order
  bool has_footer = false;
  bool has_summary = false;
  std::map<std::string, uint64_t> count_by_topic() const {
    std::map<std::string, uint64_t> n;
    for (const auto& m : messages) ++n[channels.at(m.channel).topic];
    return n;
  }
  std::vector<std::string> payloads(const std::string& topic) const {
    std::vector<std::string> out;
    for (const auto& m : messages) {
      if (channels.at(m.channel).topic == topic) out.push_back(m.payload);
    }
    return out;
  }
};

/// Throws std::runtime_error naming the offset of the first framing error.
inline McapContent parse_mcap(const std::string& b) {
  McapContent c;
  const std::string magic("\x89MCAP0\r\n", 8);
  if (b.size() < 8 || b.compare(0, 8, magic) != 0) throw std::runtime_error("bad leading magic");
  auto u16 = [](const std::string& s, size_t o) { return static_cast<uint16_t>(static_cast<uint8_t>(s[o]) | static_cast<uint8_t>(s[o + 1]) << 8); };
  auto u32 = [](const std::string& s, size_t o) { uint32_t v = 0; for (int i = 3; i >= 0; --i) v = v << 8 | static_cast<uint8_t>(s[o + i]); return v; };
  auto u64 = [](const std::string& s, size_t o) { uint64_t v = 0; for (int i = 7; i >= 0; --i) v = v << 8 | static_cast<uint8_t>(s[o + i]); return v; };
  auto str = [&](const std::string& s, size_t& o) { const uint32_t n = u32(s, o); o += 4; std::string r = s.substr(o, n); o += n; return r; };
  bool in_summary = false;
  std::function<void(const std::string&, size_t, size_t, bool)> walk = [&](const std::string& s, size_t pos, size_t end, bool top) {
    while (pos < end) {
      if (top && end - pos == 8 && s.compare(pos, 8, magic) == 0) return;
      if (pos + 9 > end) throw std::runtime_error("truncated record header at offset " + std::to_string(pos));
      const uint8_t op = static_cast<uint8_t>(s[pos]);
      const uint64_t len = u64(s, pos + 1);
      const size_t body = pos + 9;
      if (body + len > end) throw std::runtime_error("record at offset " + std::to_string(pos) + " runs past the end");
      size_t o = body;
      switch (op) {
        case 0x03: {  // Schema
          const uint16_t id = u16(s, o); o += 2;
          McapContent::Schema sc; sc.name = str(s, o); sc.encoding = str(s, o); sc.data = str(s, o);
          if (!in_summary) c.schemas[id] = sc;
          break;
        }
        case 0x04: {  // Channel
          const uint16_t id = u16(s, o); o += 2;
          McapContent::Channel ch; ch.schema_id = u16(s, o); o += 2; ch.topic = str(s, o); ch.encoding = str(s, o);
          if (!in_summary) c.channels[id] = ch;
          break;
        }
        case 0x05: {  // Message
          McapContent::Msg m; m.channel = u16(s, o); m.log_time = u64(s, o + 6);
          m.payload = s.substr(o + 22, len - 22);
          c.messages.push_back(m);
          break;
        }
        case 0x06: {  // Chunk: start, end, uncompressed size, crc, compression, records
          o += 8 + 8 + 8 + 4;
          const std::string compression = str(s, o);
          if (!compression.empty()) throw std::runtime_error("compressed chunk");
          const uint64_t n = u64(s, o); o += 8;
          walk(s, o, o + n, false);
          break;
        }
        case 0x0F: in_summary = true; break;   // DataEnd: what follows is the summary
        case 0x02: c.has_footer = true; c.has_summary = u64(s, body) != 0; break;  // Footer
        default: break;
      }
      pos = body + len;
    }
  };
  walk(b, 8, b.size(), true);
  if (c.has_footer && b.compare(b.size() - 8, 8, magic) != 0) throw std::runtime_error("bad trailing magic");
  return c;
}

}  // namespace terrlab::testing

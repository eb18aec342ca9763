/// Checks files written by Writer with an independent minimal MCAP parser written here from the specification
/// (https://mcap.dev/spec), without using Reader or the library's record helpers.

#include <gtest/gtest.h>
#include <zlib.h>

#include <cstring>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "common/mcap/writer.h"
#include "tests/mcap/test_util.h"

namespace terrlab::mcap {
namespace {

using Bytes = std::vector<unsigned char>;
const unsigned char kMagicBytes[8] = {0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'};

uint32_t crc_of(const Bytes& b, std::size_t from, std::size_t to) {
  return static_cast<uint32_t>(::crc32(::crc32(0L, Z_NULL, 0), b.data() + from, static_cast<uInt>(to - from)));
}

/// Little-endian cursor over [pos, end) of a byte vector; any overrun fails the test.
struct Cur {
  const Bytes& b;
  std::size_t pos, end;
  uint64_t le(int n) {
    EXPECT_LE(pos + static_cast<std::size_t>(n), end) << "overrun at " << pos;
    if (pos + static_cast<std::size_t>(n) > end) throw std::out_of_range("overrun");
    uint64_t v = 0;
    for (int i = 0; i < n; ++i) v |= static_cast<uint64_t>(b[pos + static_cast<std::size_t>(i)]) << (8 * i);
    pos += static_cast<std::size_t>(n);
    return v;
  }
  uint8_t u8() { return static_cast<uint8_t>(le(1)); }
  uint16_t u16() { return static_cast<uint16_t>(le(2)); }
  uint32_t u32() { return static_cast<uint32_t>(le(4)); }
  uint64_t u64() { return le(8); }
  std::string str() {
    const uint32_t n = u32();
    if (pos + n > end) throw std::out_of_range("string overrun");
    std::string s(reinterpret_cast<const char*>(b.data() + pos), n);
    pos += n;
    return s;
  }
  bool done() const { return pos == end; }
};

struct Rec {
  uint8_t op;
  std::size_t offset;  // of the opcode
  std::size_t body;    // of the content
  uint64_t len;        // content length
};

/// Walks <opcode><uint64 length><content> framing over [from, to); the walk must end exactly at `to`.
std::vector<Rec> walk(const Bytes& b, std::size_t from, std::size_t to) {
  std::vector<Rec> out;
  std::size_t pos = from;
  while (pos < to) {
    if (to - pos < 9) {
      ADD_FAILURE() << "partial record prefix at " << pos;
      break;
    }
    Cur c{b, pos, to};
    Rec r{c.u8(), pos, pos + 9, c.u64()};
    if (r.len > to - r.body) {
      ADD_FAILURE() << "record at " << pos << " overruns its section";
      break;
    }
    out.push_back(r);
    pos = r.body + r.len;
  }
  EXPECT_EQ(pos, to) << "record framing does not end at the section end";
  return out;
}

struct Written {
  std::map<uint16_t, uint64_t> counts;
  uint64_t total = 0;
};

Written write_sample(const std::filesystem::path& file) {
  Written w;
  WriterOptions opt;
  opt.chunk_size_bytes = 2048;
  Writer writer(file, opt);
  const uint16_t pose = writer.add_schema("terrlab::Pose", "omgidl", "module terrlab { struct Pose { double x; }; };");
  const uint16_t beam = writer.add_schema("terrlab::Beam", "omgidl", "module terrlab { struct Beam { float r; }; };");
  const uint16_t c1 = writer.add_channel(pose, "/nav/pose", "cdr", {{"participant", "nav"}});
  const uint16_t c2 = writer.add_channel(beam, "/sonar/beam", "cdr");
  const uint16_t c3 = writer.add_channel(pose, "/truth/pose", "cdr");
  for (uint32_t i = 0; i < 1000; ++i) {
    const uint16_t ch = i % 3 == 0 ? c1 : (i % 3 == 1 ? c2 : c3);
    if (ch == c3 && i % 2 == 0) continue;  // uneven counts per channel
    const auto p = test::payload(ch, i);
    writer.write(ch, i, 1'000'000ull * i, 1'000'000ull * i, p.data(), p.size());
    ++w.counts[ch];
    ++w.total;
  }
  writer.close();
  return w;
}

TEST(McapFormat, IndependentParserAcceptsWriterOutput) {
  test::ScratchDir dir;
  const auto file = dir / "format.mcap";
  const Written sent = write_sample(file);
  const Bytes b = test::read_bytes(file);
  ASSERT_GE(b.size(), 16u);

  // Magic at both ends.
  ASSERT_EQ(std::memcmp(b.data(), kMagicBytes, 8), 0) << "leading magic";
  ASSERT_EQ(std::memcmp(b.data() + b.size() - 8, kMagicBytes, 8), 0) << "trailing magic";

  // Record framing through the whole file; Header first, Footer last.
  const auto recs = walk(b, 8, b.size() - 8);
  ASSERT_GE(recs.size(), 3u);
  ASSERT_EQ(recs.front().op, 0x01) << "first record must be Header";
  ASSERT_EQ(recs.back().op, 0x02) << "last record must be Footer";
  {
    Cur h{b, recs.front().body, recs.front().body + recs.front().len};
    h.str();  // profile
    EXPECT_EQ(h.str(), "terrlab");
    EXPECT_TRUE(h.done());
  }

  // Footer.
  const Rec& footer = recs.back();
  ASSERT_EQ(footer.len, 20u);
  Cur fc{b, footer.body, footer.body + 20};
  const uint64_t summary_start = fc.u64();
  const uint64_t summary_offset_start = fc.u64();
  const uint32_t summary_crc = fc.u32();
  EXPECT_EQ(summary_crc, crc_of(b, summary_start, footer.body + 16)) << "summary CRC";

  // Data section: Chunk / MessageIndex records, closed by DataEnd with the CRC of everything before it.
  std::size_t data_end = 0;
  while (data_end < recs.size() && recs[data_end].op != 0x0F) ++data_end;
  ASSERT_LT(data_end, recs.size()) << "no DataEnd record";
  {
    Cur d{b, recs[data_end].body, recs[data_end].body + recs[data_end].len};
    EXPECT_EQ(d.u32(), crc_of(b, 0, recs[data_end].offset)) << "data section CRC";
  }
  ASSERT_LT(data_end + 1, recs.size());
  EXPECT_EQ(summary_start, recs[data_end + 1].offset) << "summary starts right after DataEnd";

  std::map<uint16_t, uint64_t> counted;
  std::set<uint16_t> defined_channels;
  std::vector<std::size_t> chunk_offsets, chunk_lengths;
  std::map<std::size_t, std::map<uint16_t, std::size_t>> mi_offsets;  // chunk offset -> channel -> MessageIndex
  std::map<std::size_t, uint64_t> mi_lengths;
  for (std::size_t i = 1; i < data_end; ++i) {
    const Rec& r = recs[i];
    ASSERT_TRUE(r.op == 0x06) << "unexpected opcode " << int(r.op) << " at " << r.offset;
    Cur c{b, r.body, r.body + r.len};
    const uint64_t start = c.u64(), end = c.u64(), usize = c.u64();
    const uint32_t crc = c.u32();
    EXPECT_EQ(c.str(), "") << "uncompressed chunks";
    const uint64_t rlen = c.u64();
    EXPECT_EQ(rlen, usize);
    ASSERT_EQ(c.pos + rlen, c.end) << "chunk records fill the chunk";
    const std::size_t records = c.pos;
    EXPECT_EQ(crc, crc_of(b, records, records + rlen)) << "chunk CRC of chunk at " << r.offset;
    chunk_offsets.push_back(r.offset);
    chunk_lengths.push_back(9 + r.len);

    // Inner records; remember where each message is for the MessageIndex check.
    std::map<uint64_t, std::pair<uint16_t, uint64_t>> msg_at;  // offset in chunk -> (channel, log time)
    for (const Rec& in : walk(b, records, records + rlen)) {
      Cur m{b, in.body, in.body + in.len};
      if (in.op == 0x03) {
        EXPECT_NE(m.u16(), 0);
      } else if (in.op == 0x04) {
        defined_channels.insert(m.u16());
      } else if (in.op == 0x05) {
        const uint16_t ch = m.u16();
        m.u32();
        const uint64_t log = m.u64();
        EXPECT_TRUE(defined_channels.count(ch)) << "message before its Channel record";
        EXPECT_GE(log, start);
        EXPECT_LE(log, end);
        ++counted[ch];
        msg_at[in.offset - records] = {ch, log};
      } else {
        ADD_FAILURE() << "unexpected opcode in chunk " << int(in.op);
      }
    }
    // The MessageIndex records directly after this chunk.
    std::size_t j = i + 1;
    std::size_t indexed = 0;
    while (j < data_end && recs[j].op == 0x07) {
      Cur mi{b, recs[j].body, recs[j].body + recs[j].len};
      const uint16_t ch = mi.u16();
      mi_offsets[r.offset][ch] = recs[j].offset;
      mi_lengths[r.offset] += 9 + recs[j].len;
      const uint32_t arr = mi.u32();
      ASSERT_EQ(arr % 16, 0u);
      ASSERT_EQ(mi.pos + arr, mi.end);
      for (uint32_t k = 0; k < arr / 16; ++k) {
        const uint64_t log = mi.u64(), off = mi.u64();
        ASSERT_TRUE(msg_at.count(off)) << "MessageIndex offset " << off << " is not a message";
        EXPECT_EQ(msg_at[off].first, ch);
        EXPECT_EQ(msg_at[off].second, log);
        ++indexed;
      }
      ++j;
    }
    EXPECT_EQ(indexed, msg_at.size()) << "every message of the chunk is indexed";
    i = j - 1;
  }
  EXPECT_GT(chunk_offsets.size(), 3u) << "small chunk size must give several chunks";
  EXPECT_EQ(counted, sent.counts) << "messages per channel in the chunks";

  // Summary: grouped by opcode, starting with the Schema records the footer points at.
  std::size_t s = data_end + 1;
  ASSERT_EQ(recs[s].op, 0x03) << "Footer summary_start must point at the Schema records";
  std::map<uint8_t, std::pair<uint64_t, uint64_t>> groups;  // opcode -> (start, length)
  std::vector<uint8_t> group_order;
  std::map<uint16_t, std::string> schema_names, topics;
  std::map<uint16_t, uint64_t> stat_counts;
  std::size_t chunk_index_no = 0;
  for (; s + 1 < recs.size() && recs[s].offset < summary_offset_start; ++s) {
    const Rec& r = recs[s];
    if (group_order.empty() || group_order.back() != r.op) {
      ASSERT_FALSE(groups.count(r.op)) << "summary records not grouped by opcode";
      group_order.push_back(r.op);
      groups[r.op] = {r.offset, 0};
    }
    groups[r.op].second += 9 + r.len;
    Cur c{b, r.body, r.body + r.len};
    switch (r.op) {
      case 0x03: {
        const uint16_t id = c.u16();
        schema_names[id] = c.str();
        EXPECT_EQ(c.str(), "omgidl");
        EXPECT_NE(c.str().find("module terrlab"), std::string::npos);
        break;
      }
      case 0x04: {
        const uint16_t id = c.u16();
        EXPECT_TRUE(schema_names.count(c.u16())) << "channel references a summary schema";
        topics[id] = c.str();
        EXPECT_EQ(c.str(), "cdr");
        const uint32_t meta = c.u32();
        c.pos += meta;
        break;
      }
      case 0x0B: {
        EXPECT_EQ(c.u64(), sent.total);
        EXPECT_EQ(c.u16(), 2u);   // schemas
        EXPECT_EQ(c.u32(), 3u);   // channels
        c.u32();                  // attachments
        c.u32();                  // metadata
        EXPECT_EQ(c.u32(), chunk_offsets.size());
        EXPECT_EQ(c.u64(), 0u);   // first log time
        c.u64();
        const uint32_t n = c.u32();
        for (uint32_t k = 0; k < n / 10; ++k) {
          const uint16_t ch = c.u16();
          stat_counts[ch] = c.u64();
        }
        break;
      }
      case 0x08: {
        ASSERT_LT(chunk_index_no, chunk_offsets.size());
        c.u64();
        c.u64();
        const uint64_t off = c.u64();
        EXPECT_EQ(off, chunk_offsets[chunk_index_no]);
        EXPECT_EQ(c.u64(), chunk_lengths[chunk_index_no]);
        const uint32_t n = c.u32();
        std::map<uint16_t, std::size_t> mio;
        for (uint32_t k = 0; k < n / 10; ++k) {
          const uint16_t ch = c.u16();
          mio[ch] = static_cast<std::size_t>(c.u64());
        }
        EXPECT_EQ(mio, mi_offsets[off]);
        EXPECT_EQ(c.u64(), mi_lengths[off]);
        EXPECT_EQ(c.str(), "");
        const uint64_t compressed = c.u64();
        EXPECT_EQ(compressed, c.u64()) << "compressed == uncompressed size without compression";
        ++chunk_index_no;
        break;
      }
      default:
        ADD_FAILURE() << "unexpected summary opcode " << int(r.op);
    }
    EXPECT_TRUE(c.done()) << "record content length matches its fields (opcode " << int(r.op) << ")";
  }
  EXPECT_EQ(recs[s].offset, summary_offset_start);
  EXPECT_EQ(chunk_index_no, chunk_offsets.size()) << "one ChunkIndex per chunk";
  EXPECT_EQ(schema_names, (std::map<uint16_t, std::string>{{1, "terrlab::Pose"}, {2, "terrlab::Beam"}}));
  EXPECT_EQ(topics, (std::map<uint16_t, std::string>{{1, "/nav/pose"}, {2, "/sonar/beam"}, {3, "/truth/pose"}}));
  EXPECT_EQ(stat_counts, sent.counts);
  EXPECT_EQ(groups.begin()->second.first, summary_start);

  // Summary Offset section: one record per group, pointing at exactly that group.
  std::map<uint8_t, std::pair<uint64_t, uint64_t>> offsets;
  for (; s + 1 < recs.size(); ++s) {
    ASSERT_EQ(recs[s].op, 0x0E) << "only SummaryOffset records between summary and footer";
    Cur c{b, recs[s].body, recs[s].body + recs[s].len};
    const uint8_t op = c.u8();
    const uint64_t start = c.u64();
    offsets[op] = {start, c.u64()};
  }
  EXPECT_EQ(offsets, groups);
  EXPECT_EQ(group_order, (std::vector<uint8_t>{0x03, 0x04, 0x0B, 0x08}));
}

}  // namespace
}  // namespace terrlab::mcap

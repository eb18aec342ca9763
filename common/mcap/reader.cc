#include "common/mcap/reader.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <queue>

#include "common/mcap/records.h"

namespace terrlab::mcap {

/// Read-only file with bounds-checked positional reads.
class Reader::File {
 public:
  explicit File(const std::string& path) : path_(path) {
    f_ = std::fopen(path.c_str(), "rb");
    if (f_ == nullptr) throw Error(path + ": cannot open MCAP file: " + std::strerror(errno));
    if (fseeko(f_, 0, SEEK_END) != 0) fail(0, "seek failed");
    const off_t end = ftello(f_);
    if (end < 0) fail(0, "cannot determine file size");
    size_ = static_cast<uint64_t>(end);
  }
  ~File() { std::fclose(f_); }
  File(const File&) = delete;
  File& operator=(const File&) = delete;

  uint64_t size() const { return size_; }

  /// Reads exactly n bytes at offset (the caller has checked the range against size()).
  std::vector<std::byte> read(uint64_t offset, uint64_t n) {
    if (offset > size_ || n > size_ - offset) fail(offset, "read of " + std::to_string(n) + " bytes past end of file");
    std::vector<std::byte> buf(static_cast<std::size_t>(n));
    if (n == 0) return buf;
    if (fseeko(f_, static_cast<off_t>(offset), SEEK_SET) != 0) fail(offset, "seek failed");
    if (std::fread(buf.data(), 1, buf.size(), f_) != buf.size()) fail(offset, "short read");
    return buf;
  }

  [[noreturn]] void fail(uint64_t offset, const std::string& what) const {
    throw Error(error_at(path_, offset, what));
  }

 private:
  std::string path_;
  std::FILE* f_ = nullptr;
  uint64_t size_ = 0;
};

namespace {

bool is_magic(const std::vector<std::byte>& b, std::size_t at) {
  return b.size() >= at + kMagicSize && std::memcmp(b.data() + at, kMagic, kMagicSize) == 0;
}

Schema parse_schema(ByteSource& src) {
  Schema s;
  s.id = src.u16();
  s.name = src.str();
  s.encoding = src.str();
  s.data = src.str();
  return s;
}

Channel parse_channel(ByteSource& src) {
  Channel c;
  c.id = src.u16();
  c.schema_id = src.u16();
  c.topic = src.str();
  c.message_encoding = src.str();
  c.metadata = src.string_map();
  return c;
}

/// A Message record's body: channel, sequence, both times and the rest as the data.
Message parse_message(ByteSource& src) {
  Message m;
  m.channel_id = src.u16();
  m.sequence = src.u32();
  m.log_time_ns = src.u64();
  m.publish_time_ns = src.u64();
  const std::size_t n = src.remaining();
  const std::byte* d = src.take(n);
  m.data.assign(d, d + n);
  return m;
}

std::map<uint16_t, uint64_t> parse_u16_u64_map(ByteSource& src) {
  const uint32_t n = src.u32();
  const uint64_t base = src.abs_pos();
  const std::byte* p = src.take(n);
  ByteSource inner(p, n, base, nullptr);
  if (n % 10 != 0) src.fail("Map<uint16,uint64> byte length " + std::to_string(n) + " is not a multiple of 10");
  std::map<uint16_t, uint64_t> m;
  while (inner.remaining() > 0) {
    const uint16_t k = inner.u16();
    m[k] = inner.u64();
  }
  return m;
}

}  // namespace

Reader::Reader(const std::filesystem::path& file) : path_(file.string()) {
  File in(path_);
  size_ = in.size();
  if (size_ == 0) in.fail(0, "empty file: not an MCAP file");
  if (size_ < kMagicSize) {
    const auto head = in.read(0, size_);
    if (std::memcmp(head.data(), kMagic, head.size()) != 0) in.fail(0, "bad magic: not an MCAP file");
    recovered_ = true;  // a writer that died before finishing the magic
    counted_.emplace();
    return;
  }
  if (!is_magic(in.read(0, kMagicSize), 0)) in.fail(0, "bad magic: not an MCAP file");
  read_header(in);
  uint64_t summary_start = 0;
  uint32_t summary_crc = 0;
  const bool complete = read_footer(in, &summary_start, &summary_crc);
  if (complete && summary_start != 0) {
    read_summary(in, summary_start, summary_crc);
  } else {
    recovered_ = !complete;
    linear_scan(in, complete);
  }
}

void Reader::read_header(File& in) {
  if (size_ < kMagicSize + kRecordPrefixSize) return;  // truncated inside the header: nothing to read
  const auto prefix = in.read(kMagicSize, kRecordPrefixSize);
  ByteSource p(prefix.data(), prefix.size(), kMagicSize, &path_);
  const uint8_t op = p.u8();
  const uint64_t len = p.u64();
  if (op != static_cast<uint8_t>(Op::kHeader)) in.fail(kMagicSize, "first record is not a Header (opcode " + std::to_string(op) + ")");
  const uint64_t at = kMagicSize + kRecordPrefixSize;
  if (len > size_ - at) return;  // truncated; linear_scan reports it
  const auto body = in.read(at, len);
  ByteSource src(body.data(), body.size(), at, &path_);
  profile_ = src.str();
  library_ = src.str();
}

bool Reader::read_footer(File& in, uint64_t* summary_start, uint32_t* summary_crc) {
  const uint64_t tail = kRecordPrefixSize + kFooterContentSize + kMagicSize;
  const uint64_t min_header = kRecordPrefixSize + 8;
  if (size_ < kMagicSize + min_header + tail) return false;
  const uint64_t footer_at = size_ - tail;
  const auto buf = in.read(footer_at, tail);
  if (!is_magic(buf, kRecordPrefixSize + kFooterContentSize)) return false;
  ByteSource src(buf.data(), buf.size(), footer_at, &path_);
  const uint8_t op = src.u8();
  const uint64_t len = src.u64();
  if (op != static_cast<uint8_t>(Op::kFooter) || len != kFooterContentSize) {
    in.fail(footer_at, "trailing magic present but no Footer record before it");
  }
  *summary_start = src.u64();
  const uint64_t summary_offset_start = src.u64();
  *summary_crc = src.u32();
  if (*summary_start != 0 && (*summary_start < kMagicSize + min_header || *summary_start > footer_at)) {
    in.fail(footer_at, "Footer summary_start " + std::to_string(*summary_start) + " outside the file");
  }
  if (summary_offset_start != 0 && (summary_offset_start < *summary_start || summary_offset_start > footer_at)) {
    in.fail(footer_at, "Footer summary_offset_start " + std::to_string(summary_offset_start) + " outside the summary");
  }
  return true;
}

void Reader::read_summary(File& in, uint64_t summary_start, uint32_t summary_crc) {
  const uint64_t footer_at = size_ - (kRecordPrefixSize + kFooterContentSize + kMagicSize);
  const auto summary = in.read(summary_start, footer_at - summary_start);
  if (summary_crc != 0) {
    const auto footer_prefix = in.read(footer_at, kRecordPrefixSize + 16);
    uint32_t crc = crc32_update(0, summary.data(), summary.size());
    crc = crc32_update(crc, footer_prefix.data(), footer_prefix.size());
    if (crc != summary_crc) in.fail(summary_start, "summary CRC mismatch");
  }
  ByteSource src(summary.data(), summary.size(), summary_start, &path_);
  bool have_channels = false;
  std::vector<Block> chunks;
  while (src.remaining() > 0) {
    const uint64_t rec_at = src.abs_pos();
    const uint8_t op = src.u8();
    const uint64_t len = src.u64();
    if (len > src.remaining()) src.fail("summary record (opcode " + std::to_string(op) + ") overruns the summary section");
    ByteSource body(src.take(static_cast<std::size_t>(len)), static_cast<std::size_t>(len), src.abs_pos() - len, &path_);
    switch (static_cast<Op>(op)) {
      case Op::kSchema: add_schema(parse_schema(body), rec_at); break;
      case Op::kChannel:
        add_channel(parse_channel(body), rec_at);
        have_channels = true;
        break;
      case Op::kStatistics: {
        body.u64();  // message_count
        body.u16();  // schema_count
        body.u32();  // channel_count
        body.u32();  // attachment_count
        body.u32();  // metadata_count
        body.u32();  // chunk_count
        body.u64();  // message_start_time
        body.u64();  // message_end_time
        auto counts = parse_u16_u64_map(body);
        if (!counts.empty()) stats_counts_ = std::move(counts);
        break;
      }
      case Op::kChunkIndex: {
        Block b;
        b.start_time = body.u64();
        body.u64();  // end time
        b.offset = body.u64();
        b.length = body.u64();
        if (b.offset < kMagicSize || b.offset > summary_start || b.length > summary_start - b.offset ||
            b.length < kRecordPrefixSize) {
          body.fail("ChunkIndex points outside the data section (chunk at " + std::to_string(b.offset) + ")");
        }
        chunks.push_back(std::move(b));
        break;
      }
      default: break;  // SummaryOffset, attachment/metadata indexes: not needed
    }
  }
  if (!have_channels && !chunks.empty()) {
    // Summary without Channel copies: definitions only in the data section, so read it linearly.
    schemas_.clear();
    channels_.clear();
    linear_scan(in, true);
    return;
  }
  std::stable_sort(chunks.begin(), chunks.end(), [](const Block& a, const Block& b) { return a.offset < b.offset; });
  blocks_ = std::move(chunks);
}

void Reader::linear_scan(File& in, bool file_complete) {
  std::map<uint16_t, uint64_t> counts;
  uint64_t pos = kMagicSize;
  bool first = true;
  bool ended = false;
  constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  std::size_t loose = kNone;  // index of the block collecting consecutive loose messages
  while (!ended) {
    if (size_ - pos < kRecordPrefixSize) {
      if (file_complete) in.fail(pos, "file ends without a Footer record");
      break;  // truncated: keep what was complete
    }
    const auto prefix = in.read(pos, kRecordPrefixSize);
    ByteSource p(prefix.data(), prefix.size(), pos, &path_);
    const uint8_t op = p.u8();
    const uint64_t len = p.u64();
    const uint64_t body_at = pos + kRecordPrefixSize;
    if (len > size_ - body_at) {
      if (file_complete) in.fail(pos, "record (opcode " + std::to_string(op) + ") of " + std::to_string(len) + " bytes overruns the file");
      break;
    }
    if (first && op != static_cast<uint8_t>(Op::kHeader)) in.fail(pos, "first record is not a Header");
    first = false;
    switch (static_cast<Op>(op)) {
      case Op::kSchema: {
        const auto body = in.read(body_at, len);
        ByteSource src(body.data(), body.size(), body_at, &path_);
        add_schema(parse_schema(src), pos);
        break;
      }
      case Op::kChannel: {
        const auto body = in.read(body_at, len);
        ByteSource src(body.data(), body.size(), body_at, &path_);
        add_channel(parse_channel(src), pos);
        break;
      }
      case Op::kMessage: {
        const auto body = in.read(body_at, len);
        ByteSource src(body.data(), body.size(), body_at, &path_);
        Message m = parse_message(src);
        if (channels_.count(m.channel_id) == 0) in.fail(pos, "message on unknown channel id " + std::to_string(m.channel_id));
        if (loose == kNone) {
          loose = blocks_.size();
          Block b;
          b.is_loose = true;
          b.offset = pos;
          b.start_time = m.log_time_ns;
          blocks_.push_back(std::move(b));
        }
        Block& lb = blocks_[loose];
        lb.start_time = std::min(lb.start_time, m.log_time_ns);
        ++counts[m.channel_id];
        lb.loose.push_back(std::move(m));
        break;
      }
      case Op::kChunk: {
        loose = kNone;
        const auto body = in.read(body_at, len);
        Block b;
        b.offset = pos;
        b.length = kRecordPrefixSize + len;
        parse_chunk(body, body_at, this, [&](Message&& m) { ++counts[m.channel_id]; }, &b.start_time);
        blocks_.push_back(std::move(b));
        break;
      }
      case Op::kDataEnd:
      case Op::kFooter: ended = true; break;  // the summary after DataEnd only repeats what was read
      default: break;                         // MessageIndex, attachments, metadata, unknown: skip
    }
    pos = body_at + len;
  }
  for (const auto& [id, c] : channels_) counts.emplace(id, 0);
  counted_ = std::move(counts);
}

void Reader::parse_chunk(const std::vector<std::byte>& content, uint64_t content_offset, Reader* defs,
                         const std::function<void(Message&&)>& on_message, uint64_t* start_time) const {
  ByteSource src(content.data(), content.size(), content_offset, &path_);
  const uint64_t chunk_start = src.u64();
  src.u64();  // end time
  const uint64_t uncompressed_size = src.u64();
  const uint32_t crc = src.u32();
  const std::string compression = src.str();
  const uint64_t records_len = src.u64();
  const uint64_t records_at = src.abs_pos();
  if (records_len > src.remaining()) src.fail("chunk records of " + std::to_string(records_len) + " bytes overrun the chunk");
  const std::byte* records = src.take(static_cast<std::size_t>(records_len));
  if (!compression.empty()) src.fail("unsupported chunk compression '" + compression + "'");
  if (uncompressed_size != records_len) src.fail("chunk uncompressed_size differs from its records length");
  if (crc != 0 && crc32_update(0, records, static_cast<std::size_t>(records_len)) != crc) {
    throw Error(error_at(path_, content_offset - kRecordPrefixSize, "chunk CRC mismatch"));
  }
  if (start_time) *start_time = chunk_start;
  ByteSource rs(records, static_cast<std::size_t>(records_len), records_at, &path_);
  const auto& known = defs ? defs->channels_ : channels_;
  while (rs.remaining() > 0) {
    const uint64_t rec_at = rs.abs_pos();
    const uint8_t op = rs.u8();
    const uint64_t len = rs.u64();
    if (len > rs.remaining()) rs.fail("record (opcode " + std::to_string(op) + ") overruns its chunk");
    const uint64_t body_at = rs.abs_pos();
    ByteSource body(rs.take(static_cast<std::size_t>(len)), static_cast<std::size_t>(len), body_at, &path_);
    switch (static_cast<Op>(op)) {
      case Op::kSchema:
        if (defs) defs->add_schema(parse_schema(body), rec_at);
        break;
      case Op::kChannel:
        if (defs) defs->add_channel(parse_channel(body), rec_at);
        break;
      case Op::kMessage: {
        Message m = parse_message(body);
        if (known.count(m.channel_id) == 0) {
          throw Error(error_at(path_, rec_at, "message on unknown channel id " + std::to_string(m.channel_id)));
        }
        on_message(std::move(m));
        break;
      }
      default: break;
    }
  }
}

void Reader::add_schema(Schema s, uint64_t offset) {
  if (s.id == 0) return;  // invalid per spec; ignored
  auto it = schemas_.find(s.id);
  if (it != schemas_.end()) {
    const Schema& o = it->second;
    if (o.name != s.name || o.encoding != s.encoding || o.data != s.data) {
      throw Error(error_at(path_, offset, "Schema id " + std::to_string(s.id) + " redefined differently"));
    }
    return;
  }
  schemas_.emplace(s.id, std::move(s));
}

void Reader::add_channel(Channel c, uint64_t offset) {
  auto it = channels_.find(c.id);
  if (it != channels_.end()) {
    const Channel& o = it->second;
    if (o.schema_id != c.schema_id || o.topic != c.topic || o.message_encoding != c.message_encoding ||
        o.metadata != c.metadata) {
      throw Error(error_at(path_, offset, "Channel id " + std::to_string(c.id) + " redefined differently"));
    }
    return;
  }
  channels_.emplace(c.id, std::move(c));
}

const std::map<uint16_t, Schema>& Reader::schemas() const { return schemas_; }
const std::map<uint16_t, Channel>& Reader::channels() const { return channels_; }
bool Reader::recovered() const { return recovered_; }

std::map<uint16_t, uint64_t> Reader::message_counts() const {
  if (stats_counts_) return *stats_counts_;
  if (counted_) return *counted_;
  std::map<uint16_t, uint64_t> counts;
  for (const auto& [id, c] : channels_) counts[id] = 0;
  for_each_message([&](const Message& m) { ++counts[m.channel_id]; });
  return counts;
}

void Reader::for_each_message(const std::function<void(const Message&)>& f) const {
  // k-way merge: blocks are loaded in start-time order whenever they could hold the next message, so memory
  // stays at a few chunks for time-ordered recordings. Ties break by block (file) order, then in-block order.
  struct Cursor {
    std::vector<Message> msgs;
    std::size_t next = 0;
    std::size_t block = 0;
  };
  struct Head {
    uint64_t time;
    std::size_t block;
    Cursor* cursor;
    bool operator>(const Head& o) const { return time != o.time ? time > o.time : block > o.block; }
  };
  std::vector<std::size_t> order(blocks_.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return blocks_[a].start_time < blocks_[b].start_time; });

  std::unique_ptr<File> in;
  std::vector<std::unique_ptr<Cursor>> live;
  std::priority_queue<Head, std::vector<Head>, std::greater<Head>> heap;
  auto load = [&](std::size_t bi) {
    const Block& b = blocks_[bi];
    auto cur = std::make_unique<Cursor>();
    cur->block = bi;
    if (b.is_loose) {
      cur->msgs = b.loose;
    } else {
      if (!in) in = std::make_unique<File>(path_);
      const auto prefix = in->read(b.offset, kRecordPrefixSize);
      ByteSource p(prefix.data(), prefix.size(), b.offset, &path_);
      const uint8_t op = p.u8();
      const uint64_t len = p.u64();
      if (op != static_cast<uint8_t>(Op::kChunk) || len != b.length - kRecordPrefixSize) {
        in->fail(b.offset, "ChunkIndex does not point at a Chunk record of the indexed length");
      }
      const auto body = in->read(b.offset + kRecordPrefixSize, len);
      parse_chunk(body, b.offset + kRecordPrefixSize, nullptr,
                  [&](Message&& m) { cur->msgs.push_back(std::move(m)); }, nullptr);
    }
    std::stable_sort(cur->msgs.begin(), cur->msgs.end(),
                     [](const Message& a, const Message& c) { return a.log_time_ns < c.log_time_ns; });
    if (cur->msgs.empty()) return;
    heap.push(Head{cur->msgs.front().log_time_ns, bi, cur.get()});
    live.push_back(std::move(cur));
  };

  std::size_t next_block = 0;
  for (;;) {
    while (next_block < order.size() &&
           (heap.empty() || blocks_[order[next_block]].start_time <= heap.top().time)) {
      load(order[next_block++]);
    }
    if (heap.empty()) break;
    Head h = heap.top();
    heap.pop();
    Cursor* c = h.cursor;
    f(c->msgs[c->next]);
    if (++c->next < c->msgs.size()) {
      heap.push(Head{c->msgs[c->next].log_time_ns, c->block, c});
    } else {
      c->msgs.clear();
      c->msgs.shrink_to_fit();
    }
  }
}

}  // namespace terrlab::mcap

/// Writer -> Reader round trips: definitions, metadata, order, counts, chunking, determinism, API errors.

#include <gtest/gtest.h>

#include <algorithm>
#include <tuple>

#include "common/mcap/reader.h"
#include "common/mcap/writer.h"
#include "tests/mcap/test_util.h"

namespace terrlab::mcap {
namespace {

using test::payload;
using test::read_bytes;
using test::ScratchDir;

const char* kIdl = "module terrlab { struct Pose { double x; double y; }; };\n";

struct Sent {
  uint16_t channel;
  uint32_t sequence;
  uint64_t log, pub;
  std::vector<std::byte> data;
};

/// Writes a fixed scenario; returns what was sent in call order.
std::vector<Sent> write_scenario(const std::filesystem::path& file, std::size_t chunk_size, int n) {
  WriterOptions opt;
  opt.profile = "x-terrlab";
  opt.chunk_size_bytes = chunk_size;
  Writer w(file, opt);
  const uint16_t s1 = w.add_schema("terrlab::Pose", "omgidl", kIdl);
  const uint16_t s2 = w.add_schema("terrlab::Beam", "omgidl", "module terrlab { struct Beam { float r; }; };");
  const uint16_t c1 = w.add_channel(s1, "/nav/pose", "cdr", {{"qos", "reliable"}, {"participant", "nav"}});
  const uint16_t c2 = w.add_channel(s2, "/sonar/beam", "cdr");
  const uint16_t c3 = w.add_channel(0, "/raw", "x-bytes", {{"k", ""}});
  std::vector<Sent> sent;
  for (int i = 0; i < n; ++i) {
    const auto ui = static_cast<uint64_t>(i);
    const uint16_t ch = i % 5 == 0 ? c3 : (i % 2 == 0 ? c1 : c2);
    // Non-monotonic times with ties: pairs share a time, every 7th message goes back in time.
    const uint64_t log = (i % 7 == 6) ? (ui / 2) * 1000 - 1500 : (ui / 2) * 1000 + 5000;
    Sent s{ch, static_cast<uint32_t>(i), log, log + 3, payload(ch, ui)};
    w.write(s.channel, s.sequence, s.log, s.pub, s.data.data(), s.data.size());
    sent.push_back(std::move(s));
  }
  EXPECT_EQ(w.message_count(), static_cast<uint64_t>(n));
  w.close();
  return sent;
}

std::vector<Sent> expected_order(std::vector<Sent> sent) {
  std::stable_sort(sent.begin(), sent.end(), [](const Sent& a, const Sent& b) { return a.log < b.log; });
  return sent;
}

void expect_messages(const Reader& r, const std::vector<Sent>& want) {
  std::size_t i = 0;
  r.for_each_message([&](const Message& m) {
    ASSERT_LT(i, want.size());
    EXPECT_EQ(m.channel_id, want[i].channel) << "message " << i;
    EXPECT_EQ(m.sequence, want[i].sequence) << "message " << i;
    EXPECT_EQ(m.log_time_ns, want[i].log) << "message " << i;
    EXPECT_EQ(m.publish_time_ns, want[i].pub) << "message " << i;
    EXPECT_EQ(m.data, want[i].data) << "message " << i;
    ++i;
  });
  EXPECT_EQ(i, want.size());
}

std::map<uint16_t, uint64_t> count_sent(const std::vector<Sent>& sent) {
  std::map<uint16_t, uint64_t> c{{1, 0}, {2, 0}, {3, 0}};
  for (const auto& s : sent) ++c[s.channel];
  return c;
}

TEST(McapRoundTrip, DefinitionsMessagesAndCounts) {
  ScratchDir dir;
  const auto file = dir / "a.mcap";
  const auto sent = write_scenario(file, 1 << 20, 100);
  Reader r(file);
  EXPECT_FALSE(r.recovered());
  EXPECT_EQ(r.profile(), "x-terrlab");
  EXPECT_EQ(r.library(), "terrlab");

  ASSERT_EQ(r.schemas().size(), 2u);
  const Schema& s1 = r.schemas().at(1);
  EXPECT_EQ(s1.id, 1);
  EXPECT_EQ(s1.name, "terrlab::Pose");
  EXPECT_EQ(s1.encoding, "omgidl");
  EXPECT_EQ(s1.data, kIdl);
  EXPECT_EQ(r.schemas().at(2).name, "terrlab::Beam");

  ASSERT_EQ(r.channels().size(), 3u);
  const Channel& c1 = r.channels().at(1);
  EXPECT_EQ(c1.schema_id, 1);
  EXPECT_EQ(c1.topic, "/nav/pose");
  EXPECT_EQ(c1.message_encoding, "cdr");
  EXPECT_EQ(c1.metadata, (std::map<std::string, std::string>{{"participant", "nav"}, {"qos", "reliable"}}));
  EXPECT_EQ(r.channels().at(2).topic, "/sonar/beam");
  EXPECT_TRUE(r.channels().at(2).metadata.empty());
  EXPECT_EQ(r.channels().at(3).schema_id, 0);
  EXPECT_EQ(r.channels().at(3).metadata.at("k"), "");

  EXPECT_EQ(r.message_counts(), count_sent(sent));
  expect_messages(r, expected_order(sent));
}

TEST(McapRoundTrip, ManyChunksWithSmallChunkSize) {
  ScratchDir dir;
  const auto file = dir / "chunks.mcap";
  const auto sent = write_scenario(file, 300, 5000);
  Reader r(file);
  EXPECT_FALSE(r.recovered());
  EXPECT_EQ(r.message_counts(), count_sent(sent));
  expect_messages(r, expected_order(sent));
  // Chunks are bounded by the chunk size: the file is far larger than one chunk.
  EXPECT_GT(std::filesystem::file_size(file), 300u * 100);
}

TEST(McapRoundTrip, SingleMessageChunksAndFlush) {
  ScratchDir dir;
  const auto file = dir / "one.mcap";
  WriterOptions opt;
  opt.chunk_size_bytes = 1;  // every message closes its chunk
  std::vector<Sent> sent;
  {
    Writer w(file, opt);
    const uint16_t c = w.add_channel(0, "/t", "cdr");
    for (uint32_t i = 0; i < 20; ++i) {
      Sent s{c, i, 100 - i, 100 - i, payload(c, i)};  // strictly decreasing times
      w.write(s.channel, s.sequence, s.log, s.pub, s.data.data(), s.data.size());
      sent.push_back(std::move(s));
      if (i % 4 == 0) w.flush();
    }
  }  // destructor closes
  Reader r(file);
  expect_messages(r, expected_order(sent));
  EXPECT_EQ(r.message_counts().at(1), 20u);
}

TEST(McapRoundTrip, EmptyRecording) {
  ScratchDir dir;
  const auto file = dir / "empty.mcap";
  { Writer w(file); }
  Reader r(file);
  EXPECT_FALSE(r.recovered());
  EXPECT_TRUE(r.schemas().empty());
  EXPECT_TRUE(r.channels().empty());
  EXPECT_TRUE(r.message_counts().empty());
  int n = 0;
  r.for_each_message([&](const Message&) { ++n; });
  EXPECT_EQ(n, 0);
}

TEST(McapRoundTrip, ChannelWithoutMessagesCountsZero) {
  ScratchDir dir;
  const auto file = dir / "zero.mcap";
  {
    Writer w(file);
    const uint16_t a = w.add_channel(0, "/a", "cdr");
    w.add_channel(0, "/silent", "cdr");
    const std::byte b{42};
    w.write(a, 0, 1, 1, &b, 1);
  }
  Reader r(file);
  EXPECT_EQ(r.message_counts(), (std::map<uint16_t, uint64_t>{{1, 1}, {2, 0}}));
}

TEST(McapRoundTrip, IdenticalCallsGiveIdenticalBytes) {
  ScratchDir dir;
  write_scenario(dir / "x.mcap", 512, 2000);
  write_scenario(dir / "y.mcap", 512, 2000);
  const auto x = read_bytes(dir / "x.mcap");
  const auto y = read_bytes(dir / "y.mcap");
  ASSERT_FALSE(x.empty());
  EXPECT_TRUE(x == y) << "two identical write sequences produced different files";
}

TEST(McapRoundTrip, ApiMisuseThrows) {
  ScratchDir dir;
  Writer w(dir / "misuse.mcap");
  EXPECT_THROW(w.add_channel(7, "/t", "cdr"), Error);  // unknown schema
  const uint16_t c = w.add_channel(0, "/t", "cdr");
  EXPECT_EQ(c, 1);
  const std::byte b{1};
  EXPECT_THROW(w.write(99, 0, 0, 0, &b, 1), Error);  // unknown channel
  w.write(c, 0, 0, 0, &b, 1);
  w.close();
  w.close();  // idempotent
  EXPECT_THROW(w.write(c, 1, 1, 1, &b, 1), Error);
  EXPECT_THROW(w.add_schema("n", "omgidl", ""), Error);
  EXPECT_EQ(w.message_count(), 1u);
}

TEST(McapRoundTrip, UncreatableFileThrows) {
  ScratchDir dir;
  try {
    Writer w(dir / "no" / "such" / "dir" / "f.mcap");
    FAIL() << "expected Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("f.mcap"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace terrlab::mcap

/// Reading damaged files: truncation at every offset recovers the complete chunks; garbage and corruption give
/// an Error that names the file and the offset.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include "common/mcap/reader.h"
#include "common/mcap/records.h"
#include "common/mcap/writer.h"
#include "tests/mcap/test_util.h"

namespace terrlab::mcap {
namespace {

using test::payload;
using test::read_bytes;
using test::ScratchDir;
using test::write_bytes;

struct Recording {
  std::vector<unsigned char> bytes;
  /// File size after each flush() and the number of messages written by then (chunk boundaries).
  std::vector<std::pair<std::size_t, uint64_t>> boundaries;
  std::vector<uint32_t> sequences;  // sequence numbers in write order (times are increasing)
};

Recording make_recording(const std::filesystem::path& file) {
  Recording rec;
  WriterOptions opt;
  opt.chunk_size_bytes = 1 << 20;  // chunks are cut by flush() only, so the boundaries are known
  Writer w(file, opt);
  const uint16_t s = w.add_schema("terrlab::Pose", "omgidl", "module terrlab { struct Pose { double x; }; };");
  const uint16_t a = w.add_channel(s, "/a", "cdr");
  const uint16_t b = w.add_channel(s, "/b", "cdr");
  rec.boundaries.emplace_back(std::filesystem::file_size(file), 0);  // magic + header are flushed at once
  uint32_t seq = 0;
  for (int chunk = 0; chunk < 6; ++chunk) {
    for (int k = 0; k < 5; ++k) {
      const uint16_t ch = (k % 2) ? b : a;
      const auto p = payload(ch, seq);
      w.write(ch, seq, 1000 * static_cast<uint64_t>(seq), 0, p.data(), p.size());
      rec.sequences.push_back(seq++);
    }
    w.flush();
    rec.boundaries.emplace_back(std::filesystem::file_size(file), w.message_count());
  }
  w.close();
  rec.bytes = read_bytes(file);
  return rec;
}

/// Messages that must survive a cut at `cut`: those of every chunk flushed entirely before it.
uint64_t complete_before(const Recording& rec, std::size_t cut) {
  uint64_t n = 0;
  for (const auto& [size, count] : rec.boundaries) {
    if (size <= cut) n = count;
  }
  return n;
}

/// Messages written by the first chunk boundary after `cut`: more can never be recovered.
uint64_t complete_after(const Recording& rec, std::size_t cut) {
  for (const auto& [size, count] : rec.boundaries) {
    if (size > cut) return count;
  }
  return rec.boundaries.back().second;
}

TEST(McapRecovery, TruncationAtEveryOffsetRecoversCompleteChunks) {
  ScratchDir dir;
  const auto rec = make_recording(dir / "full.mcap");
  const auto cut_file = dir / "cut.mcap";
  const std::size_t data_end = rec.boundaries.back().first;  // after the last chunk's message indexes
  for (std::size_t cut = 1; cut < rec.bytes.size(); ++cut) {
    SCOPED_TRACE("cut at " + std::to_string(cut) + " of " + std::to_string(rec.bytes.size()));
    write_bytes(cut_file, rec.bytes, cut);
    std::vector<uint32_t> got;
    try {
      Reader r(cut_file);
      EXPECT_TRUE(r.recovered());
      r.for_each_message([&](const Message& m) { got.push_back(m.sequence); });
      uint64_t counted = 0;
      for (const auto& [id, n] : r.message_counts()) counted += n;
      EXPECT_EQ(counted, got.size());
      // Schema and Channel records travel in the first chunk (5 messages): both or none survive.
      EXPECT_EQ(r.channels().size(), got.size() >= 5 ? 2u : 0u);
      EXPECT_EQ(r.schemas().size(), got.size() >= 5 ? 1u : 0u);
    } catch (const Error& e) {
      ADD_FAILURE() << "truncated file must be recovered, got: " << e.what();
      continue;
    }
    // Every message of the complete chunks, in order; at most the chunk cut in its message indexes on top.
    const uint64_t want = complete_before(rec, cut);
    ASSERT_GE(got.size(), want);
    if (cut >= data_end) {
      EXPECT_EQ(got.size(), rec.sequences.size());
    } else {
      EXPECT_LE(got.size(), complete_after(rec, cut));
    }
    for (std::size_t i = 0; i < got.size(); ++i) ASSERT_EQ(got[i], rec.sequences[i]);
  }
}

TEST(McapRecovery, CutsAtChunkBoundariesGiveExactlyTheFlushedMessages) {
  ScratchDir dir;
  const auto rec = make_recording(dir / "full.mcap");
  const auto cut_file = dir / "cut.mcap";
  for (const auto& [size, count] : rec.boundaries) {
    for (std::size_t extra : {std::size_t{0}, std::size_t{1}, std::size_t{9}, std::size_t{30}}) {
      if (size + extra >= rec.bytes.size()) continue;
      write_bytes(cut_file, rec.bytes, size + extra);
      Reader r(cut_file);
      EXPECT_TRUE(r.recovered());
      uint64_t n = 0;
      r.for_each_message([&](const Message&) { ++n; });
      EXPECT_EQ(n, count) << "cut at " << size + extra;
    }
  }
}

TEST(McapRecovery, CompleteFileWithoutSummaryIsReadLinearly) {
  ScratchDir dir;
  const auto rec = make_recording(dir / "full.mcap");
  // Keep the data section and DataEnd, then a Footer with no summary (summary_start = 0) and the magic.
  std::vector<unsigned char> b(rec.bytes.begin(), rec.bytes.begin() + static_cast<long>(rec.boundaries.back().first + 13));
  b.push_back(0x02);
  const unsigned char len20[8] = {20, 0, 0, 0, 0, 0, 0, 0};
  b.insert(b.end(), len20, len20 + 8);
  b.insert(b.end(), 20, 0);
  b.insert(b.end(), kMagic, kMagic + kMagicSize);
  write_bytes(dir / "nosummary.mcap", b, b.size());
  Reader r(dir / "nosummary.mcap");
  EXPECT_FALSE(r.recovered());
  EXPECT_EQ(r.channels().size(), 2u);
  EXPECT_EQ(r.message_counts(), (std::map<uint16_t, uint64_t>{{1, 18}, {2, 12}}));
  std::vector<uint32_t> got;
  r.for_each_message([&](const Message& m) { got.push_back(m.sequence); });
  EXPECT_EQ(got, rec.sequences);
}

TEST(McapRecovery, FullFileIsNotRecovered) {
  ScratchDir dir;
  const auto rec = make_recording(dir / "full.mcap");
  Reader r(dir / "full.mcap");
  EXPECT_FALSE(r.recovered());
  EXPECT_EQ(r.message_counts(), (std::map<uint16_t, uint64_t>{{1, 18}, {2, 12}}));
}

void expect_error(const std::filesystem::path& file, const std::string& needle) {
  try {
    Reader r(file);
    r.for_each_message([](const Message&) {});
    ADD_FAILURE() << "expected an Error mentioning '" << needle << "'";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(file.string()), std::string::npos) << what;
    EXPECT_NE(what.find("offset"), std::string::npos) << what;
    EXPECT_NE(what.find(needle), std::string::npos) << what;
  }
}

TEST(McapRecovery, GarbageGivesClearError) {
  ScratchDir dir;
  std::vector<unsigned char> junk(4096);
  for (std::size_t i = 0; i < junk.size(); ++i) junk[i] = static_cast<unsigned char>((i * 2654435761u) >> 13);
  write_bytes(dir / "junk.mcap", junk, junk.size());
  expect_error(dir / "junk.mcap", "bad magic");

  const std::string text = "This is a text file, not a recording.\n";
  write_bytes(dir / "text.mcap", std::vector<unsigned char>(text.begin(), text.end()), text.size());
  expect_error(dir / "text.mcap", "bad magic");

  write_bytes(dir / "empty.mcap", {}, 0);
  expect_error(dir / "empty.mcap", "empty file");

  // Right magic, then garbage: not a Header record.
  std::vector<unsigned char> fake(kMagic, kMagic + kMagicSize);
  fake.insert(fake.end(), junk.begin(), junk.begin() + 200);
  fake[kMagicSize] = 0x42;
  write_bytes(dir / "fake.mcap", fake, fake.size());
  expect_error(dir / "fake.mcap", "Header");

  EXPECT_THROW(Reader(dir / "does-not-exist.mcap"), Error);
}

TEST(McapRecovery, CorruptChunkAndSummaryAreDetected) {
  ScratchDir dir;
  const auto rec = make_recording(dir / "full.mcap");
  // A payload byte inside the second chunk: the chunk CRC catches it.
  auto bad = rec.bytes;
  const std::size_t in_chunk2 = rec.boundaries[1].first + 100;
  bad[in_chunk2] ^= 0x5A;
  write_bytes(dir / "badchunk.mcap", bad, bad.size());
  expect_error(dir / "badchunk.mcap", "CRC");

  // A byte inside the summary (a topic name of a Channel copy): the summary CRC catches it.
  bad = rec.bytes;
  const std::size_t summary_byte = rec.boundaries.back().first + 13 + 40;  // past DataEnd, inside the summary
  bad[summary_byte] ^= 0x01;
  write_bytes(dir / "badsummary.mcap", bad, bad.size());
  expect_error(dir / "badsummary.mcap", "summary CRC");
}

TEST(McapRecovery, WriterProcessDyingLosesAtMostTheOpenChunk) {
  ScratchDir dir;
  const auto file = dir / "crash.mcap";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {  // child: three flushed chunks, then an open chunk, then dies without close()
    try {
      WriterOptions opt;
      opt.chunk_size_bytes = 1 << 20;
      auto* w = new Writer(file, opt);  // never destroyed: no close(), no stdio flush at exit
      const uint16_t c = w->add_channel(0, "/t", "cdr");
      for (uint32_t i = 0; i < 40; ++i) {
        const auto p = payload(c, i);
        w->write(c, i, i, i, p.data(), p.size());
        if (i % 10 == 9 && i < 30) w->flush();
      }
    } catch (...) {
      _exit(3);
    }
    _exit(0);
  }
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  Reader r(file);
  EXPECT_TRUE(r.recovered());
  EXPECT_EQ(r.message_counts().at(1), 30u);
  uint32_t next = 0;
  r.for_each_message([&](const Message& m) { EXPECT_EQ(m.sequence, next++); });
  EXPECT_EQ(next, 30u);
}

TEST(McapRecovery, RandomCorruptionNeverCrashes) {
  ScratchDir dir;
  const auto rec = make_recording(dir / "full.mcap");
  const auto bad_file = dir / "bad.mcap";
  uint64_t state = 12345;
  auto next = [&]() {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<std::size_t>(state >> 33);
  };
  int errors = 0, read_ok = 0;
  for (int round = 0; round < 400; ++round) {
    auto bad = rec.bytes;
    const int flips = 1 + static_cast<int>(next() % 4);
    for (int k = 0; k < flips; ++k) bad[next() % bad.size()] ^= static_cast<unsigned char>(1 + next() % 255);
    const std::size_t len = (round % 3 == 0) ? next() % bad.size() + 1 : bad.size();
    write_bytes(bad_file, bad, len);
    try {
      Reader r(bad_file);
      uint64_t n = 0;
      r.for_each_message([&](const Message&) { ++n; });
      r.message_counts();
      ++read_ok;
    } catch (const Error&) {
      ++errors;  // the only acceptable failure
    }
  }
  EXPECT_EQ(errors + read_ok, 400);
  EXPECT_GT(errors, 0);
}

}  // namespace
}  // namespace terrlab::mcap

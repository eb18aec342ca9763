/// Helper of the @mcap/core check. `mcap_write_sample FILE` writes a small known recording: channels /a, /b, /c
/// get 300, 200 and 100 messages in small chunks. `mcap_write_sample --count FILE EXPECTED` reads FILE with our
/// Reader and checks "topic=count,..." (messages counted in log-time order) against EXPECTED.

#include <cstdio>
#include <exception>
#include <vector>

#include <map>
#include <string>

#include "common/mcap/reader.h"
#include "common/mcap/writer.h"

namespace {

int count(const char* file, const std::string& expected) {
  const terrlab::mcap::Reader r(file);
  std::map<std::string, uint64_t> by_topic;
  uint64_t last = 0;
  bool ordered = true;
  r.for_each_message([&](const terrlab::mcap::Message& m) {
    ordered = ordered && m.log_time_ns >= last;
    last = m.log_time_ns;
    ++by_topic[r.channels().at(m.channel_id).topic];
  });
  std::string got;
  for (const auto& [topic, n] : by_topic) got += (got.empty() ? "" : ",") + topic + "=" + std::to_string(n);
  std::printf("terrlab::mcap::Reader: %s (library \"%s\", %zu schemas, recovered=%d)\n", got.c_str(),
              r.library().c_str(), r.schemas().size(), r.recovered() ? 1 : 0);
  if (!ordered) std::fprintf(stderr, "FAIL: messages not in log-time order\n");
  if (got != expected) std::fprintf(stderr, "FAIL: expected %s\n", expected.c_str());
  return ordered && got == expected && !r.recovered() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 4 && std::string(argv[1]) == "--count") {
    try {
      return count(argv[2], argv[3]);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "FAIL: %s\n", e.what());
      return 1;
    }
  }
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s FILE.mcap | --count FILE.mcap topic=n,...\n", argv[0]);
    return 2;
  }
  try {
    terrlab::mcap::WriterOptions opt;
    opt.chunk_size_bytes = 4096;
    terrlab::mcap::Writer w(argv[1], opt);
    const uint16_t s = w.add_schema("terrlab::Pose", "omgidl", "module terrlab { struct Pose { double x; }; };");
    const uint16_t a = w.add_channel(s, "/a", "cdr", {{"participant", "nav"}});
    const uint16_t b = w.add_channel(s, "/b", "cdr");
    const uint16_t c = w.add_channel(s, "/c", "cdr");
    std::vector<unsigned char> cdr(12, 0);  // CDR encapsulation header + one double
    cdr[1] = 0x01;                          // CDR little-endian
    for (uint32_t i = 0; i < 600; ++i) {
      const uint16_t ch = i % 6 < 3 ? a : (i % 6 < 5 ? b : c);
      cdr[4] = static_cast<unsigned char>(i);
      w.write(ch, i, 1'000'000ull * i, 1'000'000ull * i, cdr.data(), cdr.size());
    }
    w.close();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mcap_write_sample: %s\n", e.what());
    return 1;
  }
  return 0;
}

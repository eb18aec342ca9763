/// Writes a small known recording for the @mcap/core check: mcap_write_sample FILE.
/// Channels /a, /b, /c get 300, 200 and 100 messages; chunks are small so there are many.

#include <cstdio>
#include <exception>
#include <vector>

#include "common/mcap/writer.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s FILE.mcap\n", argv[0]);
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

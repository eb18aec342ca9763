#pragma once
/// Helpers shared by the MCAP tests: scratch directories and whole-file byte access.

#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace terrlab::mcap::test {

/// A fresh directory under the build tree, named after the running test, removed at the end.
class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::path(TERRLAB_BINARY_DIR) / "test_scratch" / "mcap" /
           (std::string(info->test_suite_name()) + "." + info->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  std::filesystem::path operator/(const std::string& name) const { return dir_ / name; }

 private:
  std::filesystem::path dir_;
};

inline std::vector<unsigned char> read_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::vector<unsigned char>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline void write_bytes(const std::filesystem::path& p, const std::vector<unsigned char>& bytes, std::size_t n) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(n));
}

/// Deterministic payload for message i on a channel: varying sizes, recognisable content.
inline std::vector<std::byte> payload(uint16_t channel, uint64_t i) {
  std::vector<std::byte> p(static_cast<std::size_t>((i * 7 + channel) % 40));
  for (std::size_t k = 0; k < p.size(); ++k) p[k] = static_cast<std::byte>((i + k * 31 + channel) & 0xFF);
  return p;
}

}  // namespace terrlab::mcap::test

/// The run report opens offline: every image report.html references exists and is a valid PNG, nothing
/// is fetched from a network, and `terrlab report` regenerates it from the run's files.
#include <gtest/gtest.h>

#include <regex>

#include "tests/integration/command.h"

namespace terrlab::testing {
namespace {

namespace fs = std::filesystem;

/// PNG signature, then an IHDR chunk with a non-zero width and height.
bool is_png(const std::string& bytes) {
  static const std::string sig("\x89PNG\r\n\x1a\n", 8);
  if (bytes.size() < 33 || bytes.compare(0, 8, sig) != 0 || bytes.compare(12, 4, "IHDR") != 0) return false;
  auto be32 = [&](size_t o) {
    return static_cast<uint32_t>(static_cast<uint8_t>(bytes[o])) << 24 | static_cast<uint32_t>(static_cast<uint8_t>(bytes[o + 1])) << 16 |
           static_cast<uint32_t>(static_cast<uint8_t>(bytes[o + 2])) << 8 | static_cast<uint8_t>(bytes[o + 3]);
  };
  return be32(16) > 0 && be32(20) > 0;
}

void check_report(const fs::path& dir) {
  const std::string page = read_file(dir / "report.html");
  ASSERT_FALSE(page.empty());
  EXPECT_EQ(page.find("http://"), std::string::npos);
  EXPECT_EQ(page.find("https://"), std::string::npos);
  const std::regex img("<img src=\"([^\"]+)\"");
  int images = 0;
  for (auto it = std::sregex_iterator(page.begin(), page.end(), img); it != std::sregex_iterator(); ++it) {
    const fs::path png = dir / (*it)[1].str();
    EXPECT_TRUE(is_png(read_file(png))) << png;
    ++images;
  }
  EXPECT_GE(images, 3);
}

TEST(Report, AfterARunAndRegenerated) {
  const auto out = fresh_dir();
  auto r = run({bin("terrlab"), "run", scenario("four_participants.yaml"), "--out", out.string(), "--set",
                "output.report=true"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  check_report(out);
  fs::remove(out / "report.html");
  fs::remove(out / "tracks.png");
  r = run({bin("terrlab"), "report", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  check_report(out);
  r = run({bin("terrlab"), "evaluate", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(read_file(out / "metrics.json").find("\"scenario\": \"four_participants\""), std::string::npos);
}

}  // namespace
}  // namespace terrlab::testing

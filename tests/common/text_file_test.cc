#include "common/core/text_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

namespace terrlab {
namespace {

TEST(TextFile, ReadsEveryByteOrNothing) {
  const std::filesystem::path f =
      std::filesystem::temp_directory_path() / ("terrlab_text_file_" + std::to_string(getpid()) + ".txt");
  const std::string bytes = std::string("a\r\nb\0c\n", 7) + std::string(100000, 'x');
  std::ofstream(f, std::ios::binary) << bytes;
  const auto text = read_text_file(f);
  std::filesystem::remove(f);
  ASSERT_TRUE(text);
  EXPECT_EQ(*text, bytes);
  EXPECT_FALSE(read_text_file(f));
  EXPECT_FALSE(read_text_file("/nonexistent/terrlab/file"));
}

}  // namespace
}  // namespace terrlab

/// A failure message ends with the last lines of the failed child's log: what it wrote last reaches the user.
#include "scenarios/runner/process_group.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace terrlab::runner {
namespace {

namespace fs = std::filesystem;

fs::path write_log(const std::string& name, const std::string& text) {
  const fs::path file = fs::temp_directory_path() / ("terrlab-log-ending-" + name + ".log");
  std::ofstream(file, std::ios::binary) << text;
  return file;
}

TEST(LogEnding, LastLinesIndentedAfterTheirIntroduction) {
  std::string text;
  for (int k = 1; k <= 20; ++k) text += "line " + std::to_string(k) + "\n";
  text += "nav_pf: fatal SIGABRT (signal 6) in process 42\n\n";
  const auto file = write_log("twenty", text);
  std::string expected = "; it ends:";
  for (int k = 10; k <= 20; ++k) expected += "\n  line " + std::to_string(k);
  expected += "\n  nav_pf: fatal SIGABRT (signal 6) in process 42";
  EXPECT_EQ(log_ending(file), expected);
  EXPECT_EQ(log_ending(file, 1), "; it ends:\n  nav_pf: fatal SIGABRT (signal 6) in process 42");
  fs::remove(file);
}

TEST(LogEnding, MissingOrEmptyLogAddsNothing) {
  EXPECT_EQ(log_ending("/nonexistent/terrlab/none.log"), "");
  const auto file = write_log("empty", "\n\n");
  EXPECT_EQ(log_ending(file), "");
  fs::remove(file);
}

TEST(LogEnding, LongLogIsReadFromItsEndOnlyAndNoCutLineIsShown) {
  std::string text(100000, 'x');
  text += "\nsecond to last\nlast\n";
  const auto file = write_log("long", text);
  EXPECT_EQ(log_ending(file), "; it ends:\n  second to last\n  last");
  fs::remove(file);
}

}  // namespace
}  // namespace terrlab::runner

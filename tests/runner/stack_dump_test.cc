/// A child that does not exit after the run has its threads' stacks written to its log before it is killed.
#include "scenarios/runner/stack_dump.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "scenarios/runner/process_group.h"

namespace terrlab::runner {
namespace {

namespace fs = std::filesystem;

std::string read_all(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(StackDump, HungChildGetsItsStacksInItsLogThenIsKilled) {
  const auto sleep = find_on_path("sleep");
  ASSERT_FALSE(sleep.empty());
  const fs::path log = fs::temp_directory_path() / "terrlab-stack-dump-test.log";
  ProcessGroup group;
  ChildSpec spec;
  spec.name = "sleeper";
  spec.executable = sleep;
  spec.args = {"60"};
  spec.log_file = log;
  group.spawn(spec);
  const auto exits = group.shutdown(std::chrono::milliseconds(300), true);
  ASSERT_EQ(exits.size(), 1u);
  EXPECT_TRUE(exits[0].signaled);  // SIGTERM: sleep does not catch it
  const auto text = read_all(log);
  EXPECT_NE(text.find("terrlab: sleeper (pid "), std::string::npos) << text;
  EXPECT_NE(text.find("still running 300 ms after the run finished"), std::string::npos) << text;
  if (find_on_path("gdb").empty()) {
    EXPECT_NE(text.find("no gdb on PATH"), std::string::npos) << text;
  } else {
    EXPECT_NE(text.find("#0 "), std::string::npos) << text;  // at least one frame of the sleeping thread
  }
  fs::remove(log);
}

TEST(StackDump, ChildThatExitsInTimeIsLeftAlone) {
  const fs::path log = fs::temp_directory_path() / "terrlab-stack-dump-quick.log";
  ProcessGroup group;
  ChildSpec spec;
  spec.name = "quick";
  spec.executable = find_on_path("true");
  spec.log_file = log;
  group.spawn(spec);
  const auto exits = group.shutdown(std::chrono::milliseconds(5000), true);
  ASSERT_EQ(exits.size(), 1u);
  EXPECT_EQ(exits[0].code, 0);
  EXPECT_EQ(read_all(log), "");
  fs::remove(log);
}

}  // namespace
}  // namespace terrlab::runner

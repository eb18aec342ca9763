#pragma once
/// Runs the real terrlab command (and other executables) from tests: exit status, captured output, timing.
#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

namespace terrlab::testing {

struct CommandResult {
  int exit_code = -1;   ///< exit status, or 128 + signal
  std::string output;   ///< stdout and stderr interleaved
  double wall_s = 0;
};

/// A started child process; its output goes to a file.
class Command {
 public:
  explicit Command(std::vector<std::string> argv, std::vector<std::string> env = {});
  ~Command();  ///< kills the child (SIGKILL) if it still runs
  Command(const Command&) = delete;
  Command& operator=(const Command&) = delete;
  pid_t pid() const { return pid_; }
  /// Waits for the child; kills it and fails the test (exit_code -1) after timeout.
  CommandResult wait(std::chrono::seconds timeout = std::chrono::seconds(300));
  std::string output_so_far() const;

 private:
  pid_t pid_ = -1;
  std::filesystem::path log_;
  std::chrono::steady_clock::time_point start_;
  bool done_ = false;
};

/// Runs to completion.
CommandResult run(const std::vector<std::string>& argv, std::chrono::seconds timeout = std::chrono::seconds(300));

/// build/bin/<name>
std::string bin(const std::string& name);
/// tests/integration/scenarios/<name>
std::string scenario(const std::string& name);
/// A fresh empty folder under the build tree, named after the running test.
std::filesystem::path fresh_dir(const std::string& tag = "");
std::string read_file(const std::filesystem::path& file);
/// PIDs of processes whose command line contains every one of the given strings.
std::vector<pid_t> find_processes(const std::vector<std::string>& needles);

}  // namespace terrlab::testing

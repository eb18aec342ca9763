#include "scenarios/runner/stack_dump.h"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "scenarios/runner/process_group.h"

namespace terrlab::runner {

std::filesystem::path find_on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "/usr/bin:/bin");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    if (dir.empty()) continue;
    const auto candidate = std::filesystem::path(dir) / program;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return {};
}

bool dump_stacks(pid_t pid, const std::string& name, const std::filesystem::path& log_file,
                 std::chrono::milliseconds waited) {
  if (log_file.empty()) return false;
  const auto gdb = find_on_path("gdb");
  {
    std::ofstream log(log_file, std::ios::app);
    log << "\nterrlab: " << name << " (pid " << pid << ") still running " << waited.count()
        << " ms after the run finished; "
        << (gdb.empty() ? "no gdb on PATH to show its threads' stacks" : "its threads' stacks (gdb):") << "\n";
  }
  if (gdb.empty()) return false;
  ChildSpec spec;
  spec.name = name + " stacks";
  spec.executable = gdb;
  spec.args = {"-p", std::to_string(pid), "-batch", "-nx", "-ex", "set pagination off", "-ex", "thread apply all bt"};
  spec.log_file = log_file;
  spec.append_to_log = true;
  ProcessGroup group;
  group.spawn(spec);
  (void)group.shutdown(std::chrono::seconds(30));
  return true;
}

}  // namespace terrlab::runner

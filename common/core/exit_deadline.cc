#include "common/core/exit_deadline.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

namespace terrlab::core {

namespace {

void say(const std::string& text) {
  ssize_t unused = ::write(STDERR_FILENO, text.data(), text.size());
  (void)unused;
}

/// gdb attached to this process, its output to our stderr; false when it could not run or took over 20 s.
bool dump_own_stacks() {
  const std::string pid = std::to_string(::getpid());
  const pid_t child = ::fork();
  if (child < 0) return false;
  if (child == 0) {
    ::execlp("gdb", "gdb", "-p", pid.c_str(), "-batch", "-nx", "-ex", "set pagination off", "-ex",
             "thread apply all bt", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  for (int k = 0; k < 200; ++k) {
    int status = 0;
    if (::waitpid(child, &status, WNOHANG) == child) return WIFEXITED(status) && WEXITSTATUS(status) != 127;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ::kill(child, SIGKILL);
  (void)::waitpid(child, nullptr, 0);
  return false;
}

}  // namespace

void arm_exit_deadline(const char* program, double seconds, int exit_code) {
  std::thread([name = std::string(program), seconds, exit_code] {
    std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
    char figure[32];
    std::snprintf(figure, sizeof(figure), "%.1f", seconds);
    say("\n" + name + ": still running " + figure +
        " s after its last output (its DDS teardown has not returned); its threads' stacks follow, then it exits "
        "with status " + std::to_string(exit_code) + " without finishing the teardown\n");
    if (!dump_own_stacks()) say(name + ": no stacks (gdb missing or not allowed to attach)\n");
    ::_exit(exit_code);
  }).detach();
}

}  // namespace terrlab::core

#include "common/process/run_process.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

extern char** environ;

namespace terrlab::process {

std::string describe_wait(bool signaled, int code) {
  if (signaled) return "killed by signal " + std::to_string(code) + " (" + strsignal(code) + ")";
  return "exited with status " + std::to_string(code);
}

std::string ExitStatus::describe() const {
  if (start_error != 0) return std::string("could not start: ") + std::strerror(start_error);
  return describe_wait(signaled, code);
}

std::vector<char*> c_argv(std::vector<std::string>& argv) {
  std::vector<char*> out;
  out.reserve(argv.size() + 1);
  for (std::string& a : argv) out.push_back(a.data());
  out.push_back(nullptr);
  return out;
}

namespace {

/// posix_spawn file actions, destroyed on scope exit.
class FileActions {
 public:
  FileActions() { posix_spawn_file_actions_init(&actions_); }
  ~FileActions() { posix_spawn_file_actions_destroy(&actions_); }
  FileActions(const FileActions&) = delete;
  FileActions& operator=(const FileActions&) = delete;
  posix_spawn_file_actions_t* get() { return &actions_; }

 private:
  posix_spawn_file_actions_t actions_;
};

}  // namespace

ExitStatus run(const std::vector<std::string>& argv, const RunOptions& options) {
  if (argv.empty()) throw std::invalid_argument("process::run: empty argv");
  std::vector<std::string> args = argv;
  const std::vector<char*> cargv = c_argv(args);
  FileActions actions;
  int output_fd = -1;  // with Output::kFile: opened here, so that a bad path is an error naming it
  switch (options.output) {
    case RunOptions::Output::kInherit: break;
    case RunOptions::Output::kDiscard:
      posix_spawn_file_actions_addopen(actions.get(), STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
      posix_spawn_file_actions_adddup2(actions.get(), STDOUT_FILENO, STDERR_FILENO);
      break;
    case RunOptions::Output::kFile:
      output_fd = ::open(options.output_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
      if (output_fd < 0) {
        throw std::runtime_error("cannot open " + options.output_file.string() + ": " + std::strerror(errno));
      }
      posix_spawn_file_actions_adddup2(actions.get(), output_fd, STDOUT_FILENO);
      posix_spawn_file_actions_adddup2(actions.get(), output_fd, STDERR_FILENO);
      break;
  }
  if (options.stdin_from_null) posix_spawn_file_actions_addopen(actions.get(), STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  ExitStatus status;
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, cargv[0], actions.get(), nullptr, cargv.data(), environ);
  if (output_fd >= 0) ::close(output_fd);
  if (rc != 0) {
    status.start_error = rc;
    return status;
  }
  int wstatus = 0;
  while (waitpid(pid, &wstatus, 0) < 0) {
    if (errno != EINTR) {
      status.start_error = errno;
      return status;
    }
  }
  status.signaled = WIFSIGNALED(wstatus);
  status.code = status.signaled ? WTERMSIG(wstatus) : WEXITSTATUS(wstatus);
  return status;
}

std::string exec(const std::vector<std::string>& argv) {
  if (argv.empty()) return "empty argv";
  std::vector<std::string> args = argv;
  const std::vector<char*> cargv = c_argv(args);
  execvp(cargv[0], cargv.data());
  return std::strerror(errno);
}

}  // namespace terrlab::process

#pragma once
/// The one way TerrLab starts a helper program (openssl, python3 for the plots, a participant exec'd by
/// `terrlab node`): an argv, never a shell command line, so no argument is ever quoted or split. A
/// run's participants are the exception: scenarios/runner/process_group.h starts them in process groups
/// of their own, tied to the launcher's life.
///
/// argv[0] names the program: a path when it holds a '/', else a name looked up on PATH.
#include <filesystem>
#include <string>
#include <vector>

namespace terrlab::process {

/// Where a child's standard streams go.
struct RunOptions {
  enum class Output {
    kInherit,  ///< the caller's stdout and stderr
    kDiscard,  ///< /dev/null
    kFile,     ///< both into output_file (created, or truncated, mode 0600)
  };
  Output output = Output::kInherit;
  std::filesystem::path output_file;  ///< with Output::kFile
  bool stdin_from_null = false;       ///< stdin from /dev/null instead of the caller's
};

/// How a program ended.
struct ExitStatus {
  int start_error = 0;  ///< errno of a failed start (ENOENT: no such program) or wait; 0: it ran
  bool signaled = false;
  int code = 0;  ///< exit status, or the signal number when signaled
  bool ok() const { return start_error == 0 && !signaled && code == 0; }
  /// "exited with status 3", "killed by signal 9 (Killed)" or "could not start: No such file or directory".
  std::string describe() const;
};

/// "exited with status N" or "killed by signal N (name)": how a reaped child ended, in words.
std::string describe_wait(bool signaled, int code);

/// Runs argv and waits for it to end. Throws std::invalid_argument for an empty argv, std::runtime_error
/// naming output_file when it cannot be opened.
ExitStatus run(const std::vector<std::string>& argv, const RunOptions& options = {});

/// Replaces this process by argv (execvp). Returns only when that failed, with strerror's reason.
std::string exec(const std::vector<std::string>& argv);

/// argv as the NULL-terminated array the exec family takes; the pointers point into `argv`, which must
/// outlive the result and not change.
std::vector<char*> c_argv(std::vector<std::string>& argv);

}  // namespace terrlab::process

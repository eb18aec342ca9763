#include "scenarios/runner/process_group.h"

#include "scenarios/runner/stack_dump.h"

#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>
#include <thread>

#include "common/process/run_process.h"

namespace terrlab::runner {

bool pin_threads(pid_t pid, const std::vector<int>& cpus) {
  cpu_set_t set;
  CPU_ZERO(&set);
  for (int c : cpus) CPU_SET(c, &set);
  std::error_code ec;
  bool ok = false;
  for (const auto& entry : std::filesystem::directory_iterator("/proc/" + std::to_string(pid) + "/task", ec)) {
    const auto tid = static_cast<pid_t>(std::strtol(entry.path().filename().c_str(), nullptr, 10));
    ok = sched_setaffinity(tid, sizeof(set), &set) == 0 || ok;
  }
  return ok;
}

std::string log_ending(const std::filesystem::path& log_file, int lines, std::streamoff bytes) {
  std::ifstream in(log_file, std::ios::binary);
  if (!in) return {};
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(std::max<std::streamoff>(0, size - bytes));
  std::vector<std::string> rows;
  for (std::string row; std::getline(in, row);) {
    if (!row.empty() && row.back() == '\r') row.pop_back();
    rows.push_back(std::move(row));
  }
  if (size > bytes && !rows.empty()) rows.erase(rows.begin());  // the first row is cut
  while (!rows.empty() && rows.back().empty()) rows.pop_back();
  if (rows.empty()) return {};
  std::string out = "; it ends:";
  const std::size_t keep = std::min(rows.size(), static_cast<std::size_t>(std::max(lines, 0)));
  for (std::size_t k = rows.size() - keep; k < rows.size(); ++k) out += "\n  " + rows[k];
  return out;
}

std::string ChildExit::describe() const { return process::describe_wait(signaled, code); }

ProcessGroup::~ProcessGroup() { shutdown(std::chrono::milliseconds(0)); }

pid_t ProcessGroup::spawn(const ChildSpec& spec) {
  if (access(spec.executable.c_str(), X_OK) != 0) {
    throw std::runtime_error("participant '" + spec.name + "': cannot execute " + spec.executable.string() + ": " +
                             std::strerror(errno));
  }
  // Everything the child needs is prepared before fork: after it, only async-signal-safe calls.
  std::vector<std::string> argv_store;
  argv_store.push_back(spec.executable.string());
  for (const auto& a : spec.args) argv_store.push_back(a);
  const std::vector<char*> argv = process::c_argv(argv_store);
  int log_fd = -1;
  if (!spec.log_file.empty()) {
    const int mode = spec.append_to_log ? O_APPEND : O_TRUNC;
    log_fd = ::open(spec.log_file.c_str(), O_WRONLY | O_CREAT | mode | O_CLOEXEC, 0644);
    if (log_fd < 0) {
      throw std::runtime_error("participant '" + spec.name + "': cannot open log " + spec.log_file.string() + ": " +
                               std::strerror(errno));
    }
  }
  cpu_set_t cpus;
  CPU_ZERO(&cpus);
  for (int c : spec.cpus) CPU_SET(c, &cpus);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) {
    if (log_fd >= 0) ::close(log_fd);
    throw std::runtime_error("participant '" + spec.name + "': fork failed: " + std::strerror(errno));
  }
  if (pid == 0) {
    setpgid(0, 0);  // Ctrl-C reaches the launcher only; it shuts children down in order
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(127);  // the launcher died before prctl took effect
    if (!spec.cpus.empty()) (void)sched_setaffinity(0, sizeof(cpus), &cpus);
    if (log_fd >= 0) {
      dup2(log_fd, STDOUT_FILENO);
      dup2(log_fd, STDERR_FILENO);
    }
    execv(argv[0], argv.data());
    _exit(127);
  }
  setpgid(pid, pid);
  if (log_fd >= 0) ::close(log_fd);
  children_.push_back(Child{spec, pid, false});
  return pid;
}

std::vector<ChildExit> ProcessGroup::reap() {
  std::vector<ChildExit> out;
  for (auto& c : children_) {
    if (c.done) continue;
    int status = 0;
    const pid_t r = waitpid(c.pid, &status, WNOHANG);
    if (r != c.pid) continue;
    c.done = true;
    ChildExit e{c.spec.name, c.pid, WIFSIGNALED(status), WIFSIGNALED(status) ? WTERMSIG(status) : WEXITSTATUS(status)};
    out.push_back(e);
  }
  return out;
}

void ProcessGroup::signal_all(int sig) {
  for (const auto& c : children_) {
    if (!c.done) kill(-c.pid, sig);
  }
}

std::size_t ProcessGroup::running() const {
  std::size_t n = 0;
  for (const auto& c : children_) n += c.done ? 0 : 1;
  return n;
}

std::optional<pid_t> ProcessGroup::pid_of(const std::string& name) const {
  for (const auto& c : children_) {
    if (c.spec.name == name) return c.pid;
  }
  return std::nullopt;
}

std::optional<std::chrono::nanoseconds> ProcessGroup::cpu_time_of(const std::string& name) const {
  const auto pid = pid_of(name);
  if (!pid) return std::nullopt;
  std::ifstream in("/proc/" + std::to_string(*pid) + "/stat");
  std::string stat;
  if (!std::getline(in, stat)) return std::nullopt;
  // Fields after the command name (which may hold spaces, so after the last ')'): state is field 3,
  // utime and stime (clock ticks) fields 14 and 15 (proc(5)).
  const auto close = stat.rfind(')');
  if (close == std::string::npos) return std::nullopt;
  std::istringstream fields(stat.substr(close + 1));
  std::string field;
  long long utime = -1, stime = -1;
  for (int i = 3; i <= 15 && fields >> field; ++i) {
    if (i == 14) utime = std::atoll(field.c_str());
    if (i == 15) stime = std::atoll(field.c_str());
  }
  if (utime < 0 || stime < 0) return std::nullopt;
  const long ticks_per_s = sysconf(_SC_CLK_TCK);
  return std::chrono::nanoseconds((utime + stime) * (1'000'000'000LL / ticks_per_s));
}

std::vector<ChildExit> ProcessGroup::shutdown(std::chrono::milliseconds grace, bool dump_stacks_of_hung) {
  using Clock = std::chrono::steady_clock;
  std::vector<ChildExit> out;
  auto wait_until = [&](Clock::time_point deadline) {
    for (;;) {
      for (auto& e : reap()) out.push_back(e);
      if (running() == 0 || Clock::now() >= deadline) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  };
  wait_until(Clock::now() + grace);
  if (dump_stacks_of_hung) {
    for (const auto& c : children_) {
      if (!c.done) dump_stacks(c.pid, c.spec.name, c.spec.log_file, grace);
    }
  }
  if (running() > 0) {
    signal_all(SIGTERM);
    wait_until(Clock::now() + std::chrono::milliseconds(2000));
  }
  if (running() > 0) {
    signal_all(SIGKILL);
    wait_until(Clock::now() + std::chrono::milliseconds(2000));
  }
  return out;
}

}  // namespace terrlab::runner

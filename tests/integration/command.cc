#include "tests/integration/command.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>

namespace terrlab::testing {

namespace fs = std::filesystem;

std::string bin(const std::string& name) { return std::string(TERRLAB_BINARY_DIR) + "/bin/" + name; }
std::string scenario(const std::string& name) {
  return std::string(TERRLAB_SOURCE_DIR) + "/tests/integration/scenarios/" + name;
}

fs::path fresh_dir(const std::string& tag) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "test";
  for (auto& c : name) {
    if (c == '/') c = '_';
  }
  const fs::path dir = fs::path(TERRLAB_BINARY_DIR) / "test-runs" / (name + tag);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string read_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

Command::Command(std::vector<std::string> argv, std::vector<std::string> env) : start_(std::chrono::steady_clock::now()) {
  static int counter = 0;
  log_ = fs::temp_directory_path() / ("terrlab-test-" + std::to_string(getpid()) + "-" + std::to_string(counter++) + ".log");
  std::vector<char*> args;
  for (auto& a : argv) args.push_back(a.data());
  args.push_back(nullptr);
  const int fd = ::open(log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_ = fork();
  if (pid_ == 0) {
    dup2(fd, STDOUT_FILENO);
    dup2(fd, STDERR_FILENO);
    for (auto& e : env) putenv(e.data());
    execv(args[0], args.data());
    _exit(127);
  }
  ::close(fd);
}

Command::~Command() {
  if (!done_ && pid_ > 0) {
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
  }
  fs::remove(log_);
}

std::string Command::output_so_far() const { return read_file(log_); }

CommandResult Command::wait(std::chrono::seconds timeout) {
  CommandResult r;
  const auto deadline = start_ + timeout;
  int status = 0;
  for (;;) {
    const pid_t w = waitpid(pid_, &status, WNOHANG);
    if (w == pid_) break;
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid_, SIGKILL);
      waitpid(pid_, &status, 0);
      done_ = true;
      r.output = read_file(log_);
      ADD_FAILURE() << "command timed out after " << timeout.count() << " s:\n" << r.output;
      return r;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  done_ = true;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.output = read_file(log_);
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  return r;
}

CommandResult run(const std::vector<std::string>& argv, std::chrono::seconds timeout) {
  Command c(argv);
  return c.wait(timeout);
}

std::vector<pid_t> find_processes(const std::vector<std::string>& needles) {
  std::vector<pid_t> out;
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string name = entry.path().filename();
    if (name.empty() || !std::isdigit(static_cast<unsigned char>(name[0]))) continue;
    std::string cmdline = read_file(entry.path() / "cmdline");
    for (auto& c : cmdline) {
      if (c == '\0') c = ' ';
    }
    bool all = !cmdline.empty();
    for (const auto& n : needles) all = all && cmdline.find(n) != std::string::npos;
    if (all) out.push_back(std::stoi(name));
  }
  return out;
}

}  // namespace terrlab::testing

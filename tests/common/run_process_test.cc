#include "common/process/run_process.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace terrlab::process {
namespace {

namespace fs = std::filesystem;

/// A file in this test's scratch folder (removed at exit).
fs::path scratch(const std::string& name) {
  struct Dir {
    fs::path path = fs::temp_directory_path() / ("terrlab_run_process_test_" + std::to_string(getpid()));
    Dir() { fs::create_directories(path); }
    ~Dir() {
      std::error_code ec;
      fs::remove_all(path, ec);
    }
  };
  static const Dir dir;
  return dir.path / name;
}

std::string read(const fs::path& f) {
  std::ifstream in(f);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

RunOptions into(const fs::path& f) {
  RunOptions o;
  o.output = RunOptions::Output::kFile;
  o.output_file = f;
  return o;
}

TEST(RunProcess, ExitStatusOfAPathAndOfANameOnPath) {
  EXPECT_TRUE(run({"/bin/true"}).ok());
  const ExitStatus f = run({"false"});
  EXPECT_EQ(f.start_error, 0);
  EXPECT_FALSE(f.signaled);
  EXPECT_EQ(f.code, 1);
  EXPECT_FALSE(f.ok());
  EXPECT_EQ(f.describe(), "exited with status 1");
}

TEST(RunProcess, ArgumentsReachTheProgramVerbatimWithoutAShell) {
  const fs::path out = scratch("args.txt");
  const ExitStatus s = run({"printf", "%s|", "two words", "it's \"quoted\"", "$HOME", "a;b", "*"}, into(out));
  ASSERT_TRUE(s.ok()) << s.describe();
  EXPECT_EQ(read(out), "two words|it's \"quoted\"|$HOME|a;b|*|");
}

TEST(RunProcess, FileOutputTakesStdoutAndStderrAndIsTruncated) {
  const fs::path out = scratch("both.txt");
  std::ofstream(out) << "old content that must go\n";
  ASSERT_TRUE(run({"sh", "-c", "echo out; echo err >&2"}, into(out)).ok());
  EXPECT_EQ(read(out), "out\nerr\n");
  const fs::path fresh = scratch("fresh.txt");
  ASSERT_TRUE(run({"true"}, into(fresh)).ok());
  EXPECT_EQ(fs::status(fresh).permissions() & fs::perms::all, fs::perms::owner_read | fs::perms::owner_write);
}

TEST(RunProcess, StdinFromNullEndsAReaderAtOnce) {
  const fs::path out = scratch("stdin.txt");
  RunOptions o = into(out);
  o.stdin_from_null = true;
  ASSERT_TRUE(run({"cat"}, o).ok());
  EXPECT_EQ(read(out), "");
}

TEST(RunProcess, DiscardedOutputAndASignal) {
  RunOptions quiet;
  quiet.output = RunOptions::Output::kDiscard;
  EXPECT_TRUE(run({"sh", "-c", "echo nobody sees this; echo nor this >&2"}, quiet).ok());
  const ExitStatus s = run({"sh", "-c", "kill -TERM $$"});
  EXPECT_TRUE(s.signaled);
  EXPECT_EQ(s.code, SIGTERM);
  EXPECT_EQ(s.describe().rfind("killed by signal 15 (", 0), 0U) << s.describe();
}

TEST(RunProcess, AMissingProgramIsAStartError) {
  const ExitStatus s = run({"/nonexistent/terrlab-no-such-program"});
  EXPECT_EQ(s.start_error, ENOENT);
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.describe(), "could not start: No such file or directory");
  EXPECT_EQ(run({"terrlab-no-such-program-on-path"}).start_error, ENOENT);
}

TEST(RunProcess, BadArgumentsAreRefusedByName) {
  EXPECT_THROW(run({}), std::invalid_argument);
  try {
    (void)run({"/bin/true"}, into("/nonexistent/dir/out.txt"));
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open /nonexistent/dir/out.txt"), std::string::npos) << e.what();
  }
}

TEST(RunProcess, ExecReplacesTheProcessOrSaysWhy) {
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    (void)exec({"sh", "-c", "exit 7"});
    _exit(99);
  }
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 7);
  EXPECT_EQ(exec({"/nonexistent/terrlab-no-such-program"}), "No such file or directory");
  EXPECT_EQ(exec({}), "empty argv");
}

TEST(RunProcess, CArgvPointsIntoTheStringsAndEndsInNull) {
  std::vector<std::string> argv = {"a", "bc"};
  const std::vector<char*> c = c_argv(argv);
  ASSERT_EQ(c.size(), 3U);
  EXPECT_EQ(c[0], argv[0].data());
  EXPECT_EQ(c[1], argv[1].data());
  EXPECT_EQ(c[2], nullptr);
  EXPECT_EQ(describe_wait(false, 3), "exited with status 3");
}

}  // namespace
}  // namespace terrlab::process

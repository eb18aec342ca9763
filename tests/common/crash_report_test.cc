/// A process that dies says what killed it on stderr: the signal, an uncaught exception's message, a
/// backtrace; and it still dies of that signal (the runner's "killed by signal N" stays true).
#include "common/core/crash_report.h"

#include <gtest/gtest.h>

#include <csignal>
#include <stdexcept>
#include <thread>

namespace terrlab::core {
namespace {

[[noreturn]] void throw_from_a_thread() {
  install_crash_report("nav_test");
  std::thread([] { throw std::runtime_error("beam 7 has no DTM cell"); }).join();
  std::abort();  // not reached: the thread's exception terminates the process
}

void null_write() {
  install_crash_report("sensor_test");
  volatile int* p = nullptr;
  *p = 1;
}

TEST(CrashReportDeathTest, UncaughtExceptionInAThreadIsNamedWithItsMessage) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(throw_from_a_thread(), ::testing::KilledBySignal(SIGABRT),
              "nav_test: std::terminate called after an uncaught exception: beam 7 has no DTM cell\n"
              "(.|\n)*nav_test: fatal SIGABRT \\(signal 6\\) in process [0-9]+\nbacktrace:\n");
}

TEST(CrashReportDeathTest, SegmentationFaultIsNamedAndStillKillsWithItsSignal) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(null_write(), ::testing::KilledBySignal(SIGSEGV),
              "sensor_test: fatal SIGSEGV \\(signal 11\\) in process [0-9]+\nbacktrace:\n.+");
}

TEST(CrashReportDeathTest, TerminateWithoutAnExceptionSaysSo) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        install_crash_report("ins_test");
        std::terminate();
      },
      ::testing::KilledBySignal(SIGABRT), "ins_test: std::terminate called without an active exception");
}

}  // namespace
}  // namespace terrlab::core

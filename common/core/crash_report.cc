#include "common/core/crash_report.h"

#include <execinfo.h>
#include <signal.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>

namespace terrlab::core {

namespace {

char g_program[96] = "terrlab";

// Only async-signal-safe calls from here on (write, backtrace once primed, raise).
void say(const char* text) {
  if (text == nullptr) return;
  const std::size_t n = std::strlen(text);
  ssize_t unused = ::write(STDERR_FILENO, text, n);
  (void)unused;
}

void say_number(long value) {
  char digits[24];
  int i = sizeof(digits) - 1;
  digits[i] = '\0';
  const bool negative = value < 0;
  unsigned long v = negative ? static_cast<unsigned long>(-value) : static_cast<unsigned long>(value);
  do {
    digits[--i] = static_cast<char>('0' + v % 10);
    v /= 10;
  } while (v != 0 && i > 1);
  if (negative) digits[--i] = '-';
  say(digits + i);
}

void say_backtrace() {
  void* frames[64];
  const int n = ::backtrace(frames, 64);
  say("backtrace:\n");
  ::backtrace_symbols_fd(frames, n, STDERR_FILENO);
}

const char* signal_name(int sig) {
  switch (sig) {
    case SIGSEGV: return "SIGSEGV";
    case SIGABRT: return "SIGABRT";
    case SIGBUS: return "SIGBUS";
    case SIGFPE: return "SIGFPE";
    case SIGILL: return "SIGILL";
    default: return "signal";
  }
}

extern "C" void on_fatal_signal(int sig) {
  say("\n");
  say(g_program);
  say(": fatal ");
  say(signal_name(sig));
  say(" (signal ");
  say_number(sig);
  say(") in process ");
  say_number(static_cast<long>(::getpid()));
  say("\n");
  say_backtrace();
  // SA_RESETHAND restored the default action: raising again ends the process with this signal.
  ::raise(sig);
}

[[noreturn]] void on_terminate() {
  say("\n");
  say(g_program);
  say(": std::terminate called");
  if (const auto current = std::current_exception()) {
    try {
      std::rethrow_exception(current);
    } catch (const std::exception& e) {
      say(" after an uncaught exception: ");
      say(e.what());
    } catch (...) {
      say(" after an uncaught exception of a type not derived from std::exception");
    }
  } else {
    say(" without an active exception (a joinable std::thread destroyed, or a noexcept function threw)");
  }
  say("\n");
  std::abort();  // the SIGABRT handler adds the backtrace
}

}  // namespace

void install_crash_report(const char* program) {
  std::strncpy(g_program, program, sizeof(g_program) - 1);
  g_program[sizeof(g_program) - 1] = '\0';
  // backtrace() loads libgcc on its first call, which is not async-signal-safe: prime it here.
  void* prime[1];
  (void)::backtrace(prime, 1);
  // A stack overflow's SIGSEGV needs a stack of its own to be reported on.
  static char alternate_stack[64 * 1024];
  stack_t ss{};
  ss.ss_sp = alternate_stack;
  ss.ss_size = sizeof(alternate_stack);
  (void)::sigaltstack(&ss, nullptr);
  struct sigaction action {};
  action.sa_handler = on_fatal_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND | SA_ONSTACK;
  for (const int sig : {SIGSEGV, SIGABRT, SIGBUS, SIGFPE, SIGILL}) (void)::sigaction(sig, &action, nullptr);
  std::set_terminate(on_terminate);
}

}  // namespace terrlab::core

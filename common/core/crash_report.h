#pragma once
/// A process that dies of a fatal signal (SIGSEGV, SIGABRT, SIGBUS, SIGFPE, SIGILL) or of std::terminate
/// says so on stderr before it dies -- which signal, the uncaught exception's message if there is one, and
/// a backtrace (addresses resolve with `addr2line -e BINARY`) -- so that a run's log names what killed a
/// participant instead of the runner seeing only "killed by signal 6". The default action follows (the
/// exit status and a core dump are those of the signal).
namespace terrlab::core {

/// Installs the handlers for the whole process; `program` (its first 95 characters) prefixes the report.
void install_crash_report(const char* program);

}  // namespace terrlab::core

#pragma once
/// The threads' stacks of a process that hangs, written to its log before it is killed: a participant that
/// reported FINISHED but does not exit (once seen: vehicle_sim still alive 12 s after its last line, under
/// load) otherwise leaves nothing to find the cause with. gdb does the work where it is installed.
#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <string>

namespace terrlab::runner {

/// Appends to log_file a line naming the hang (name, pid, how long it was waited for) and the output of
/// `gdb -p pid -batch -ex "thread apply all bt"` (gdb gets 30 s). Without gdb on PATH or without a log
/// file, the line says so. Returns whether gdb ran.
bool dump_stacks(pid_t pid, const std::string& name, const std::filesystem::path& log_file,
                 std::chrono::milliseconds waited);

/// The first executable `program` in the directories of PATH; empty when none.
std::filesystem::path find_on_path(const std::string& program);

}  // namespace terrlab::runner

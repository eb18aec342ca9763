#pragma once
/// A deadline for a process's last act. A node that has finished its run (outputs written, FINISHED
/// acknowledged) still tears down its DDS participant and Fast DDS's singletons; in full test suites under load
/// that teardown was seen to hang for more than 10 s (the runner then killed a participant whose work was done,
/// and failed a run whose outputs were complete). After arm_exit_deadline, a process still alive `seconds`
/// later says so on stderr, appends its threads' stacks (gdb, when installed: the evidence of the hang), and
/// ends with `exit_code` -- which the runner reads as "finished, teardown abandoned", not as success hidden.
namespace terrlab::core {

/// The exit status of a node that finished its run but left its teardown (node_main.h's exit codes).
constexpr int kExitTeardownAbandoned = 3;

/// Starts the deadline (a detached thread that touches nothing of the process but its own copy of `program`
/// and stderr). Call once, after the last output is written. `program` prefixes the message.
void arm_exit_deadline(const char* program, double seconds, int exit_code);

}  // namespace terrlab::core

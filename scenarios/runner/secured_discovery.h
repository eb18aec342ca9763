#pragma once
/// When a secured run's start failed in Fast DDS 2.9.1's own secured discovery, so that starting its participants
/// again is the remedy (docs/SECURITY.md, "Known Fast DDS 2.9.1 faults").
#include <cstdint>
#include <string>

namespace terrlab::runner {

/// How a run attempt ended, as far as the retry decision needs it.
struct AttemptEnd {
  bool security_enabled = false;
  bool run_failed = false;  ///< ended with kRunFailed (not bad input, not interrupted)
  uint64_t steps_done = 0;
  std::string failure;  ///< the coordinator's message, with the failing participant's log ending
};

/// True when nothing has run and the failure is one of the two faults of Fast DDS 2.9.1's secured discovery:
/// - it never completes: an endpoint stays unmatched, or a participant's status never arrives, until the ready
///   timeout ("participants not ready after ...");
/// - a participant is killed by a signal in the security plugin's receive path (its log's stack names
///   libfastrtps and security: AESGCMGMAC_Transform::lookup_reader walks a participant's crypto handles without
///   the lock under which discovery adds to them).
/// A participant that dies while starting for any other reason is not retried: it is reported as it is.
bool secured_discovery_failed(const AttemptEnd& end);

}  // namespace terrlab::runner

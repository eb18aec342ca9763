#include "scenarios/runner/secured_discovery.h"

namespace terrlab::runner {

namespace {
bool contains(const std::string& text, const char* part) { return text.find(part) != std::string::npos; }
}  // namespace

bool secured_discovery_failed(const AttemptEnd& end) {
  if (!end.security_enabled || !end.run_failed || end.steps_done != 0) return false;
  const std::string& f = end.failure;
  if (contains(f, "participants not ready after")) return true;
  return contains(f, "killed by signal") && contains(f, "libfastrtps") && contains(f, "security");
}

}  // namespace terrlab::runner

#include "scenarios/runner/security_config.h"

#include "common/dds/security.h"
#include "scenarios/runner/scenario_keys.h"

namespace terrlab::runner {

namespace fs = std::filesystem;

SecuritySettings read_security_config(config::Section given, const fs::path& scenario_dir) {
  config::Section section = given.with_keys(security_keys());
  SecuritySettings s;
  std::string dir;
  section.get("enabled", s.enabled);
  section.get("dir", dir);
  section.finish();
  if (s.enabled && dir.empty()) section.fail("dir", "required when security.enabled is true (a folder made by `terrlab certs DIR`)");
  if (!dir.empty()) s.dir = (fs::path(dir).is_absolute() ? fs::path(dir) : scenario_dir / dir).lexically_normal();
  return s;
}

void check_security_files(const config::Section& section, const SecuritySettings& settings,
                          const std::vector<std::string>& participants) {
  if (!settings.enabled) return;
  if (!fs::is_directory(settings.dir)) {
    section.fail("dir", "folder " + settings.dir.string() + " does not exist (make it with `terrlab certs " +
                            settings.dir.string() + " --scenario SCENARIO`)");
  }
  for (const auto& name : participants) {
    const auto missing = dds::SecurityFiles::in(settings.dir, name).missing();
    if (!missing.empty()) {
      section.fail("dir", "missing " + missing.front().string() + " (participant '" + name +
                              "'; `terrlab certs " + settings.dir.string() + " --participants " + name + "` adds it)");
    }
  }
}

}  // namespace terrlab::runner

#pragma once
/// The scenario's `security:` section: DDS Security for every participant of the run, the coordinator included.
///   security: {enabled: true, dir: certs}   # PKI-DH, access control, AES-GCM (common/dds/security.h); the folder
///                                           # `terrlab certs` made, relative to the scenario file
/// Its keys with their defaults: `terrlab scenario keys security` (scenario_keys.cc).
#include <filesystem>
#include <string>
#include <vector>

#include "common/config/config.h"

namespace terrlab::runner {

struct SecuritySettings {
  bool enabled = false;
  std::filesystem::path dir;  ///< absolute
};

/// Reads the section (its keys; the folder is checked by check_security_files).
SecuritySettings read_security_config(config::Section section, const std::filesystem::path& scenario_dir);

/// When enabled: the folder exists and holds every file each named participant needs; otherwise throws
/// config::Error at key 'security.dir' naming the first missing file and whose it is.
void check_security_files(const config::Section& section, const SecuritySettings& settings,
                          const std::vector<std::string>& participants);

}  // namespace terrlab::runner

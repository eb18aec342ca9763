#pragma once
/// `terrlab certs DIR [--participants a,b,...] [--scenario FILE] [--grant NAME=Topic+Topic] [--days N] [--force]`:
/// makes, with the openssl command-line tool, everything DDS Security needs for a run (layout in
/// common/dds/security.h): a CA (prime256v1 key, self-signed certificate) that is both identity and permissions
/// CA, the signed governance, and for each participant a key, a certificate signed by the CA and its signed
/// permissions (scenarios/runner/security_documents.h says who may publish what).
///
/// An existing CA in DIR is reused (so participants can be added or re-issued later); the governance is made
/// when missing. A participant's existing files are an error unless --force, which re-issues them. The
/// coordinator `terrlab` is always included when its files are missing. Exit 0 on success, 2 on bad input
/// (an unknown topic, files that exist), 1 when openssl is missing or fails (its own message is shown).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace terrlab::runner {

struct CertsOptions {
  std::filesystem::path dir;
  std::vector<std::string> participants;
  std::optional<std::filesystem::path> scenario;  ///< its participants (and the coordinator)
  std::vector<std::string> grants;                ///< NAME=Topic+Topic: more topics NAME may publish
  int days = 3650;                                ///< validity of new certificates and permissions
  bool force = false;
};

int make_certs(const CertsOptions& options);

/// Adds the `certs` subcommand; it sets exit_code. exit_code must outlive app.
void add_certs_command(CLI::App& app, int& exit_code);

}  // namespace terrlab::runner

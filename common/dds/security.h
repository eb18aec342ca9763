#pragma once
/// DDS Security for one participant with Fast DDS's builtin plugins (DDS Security 1.1): PKI-DH authentication,
/// Access-Permissions access control and AES-GCM-GMAC cryptography, from a folder made by `terrlab certs`.
///
/// The folder layout is fixed here, so the certificate maker, the scenario check and the participants agree:
///   ca.cert.pem                   identity CA and permissions CA (one CA signs certificates and documents)
///   permissions_ca.cert.pem       optional: a separate permissions CA (signs governance and permissions)
///   governance.p7s                the domain governance (S/MIME signed by the CA), the same for everyone
///   NAME.cert.pem, NAME.key.pem   the participant's identity (subject CN=NAME, signed by the CA)
///   NAME.permissions.p7s          what NAME may publish and subscribe to (S/MIME signed by the CA)
#include <filesystem>
#include <string>
#include <vector>

#include <fastdds/rtps/attributes/PropertyPolicy.h>

namespace terrlab::dds {

/// The files one participant needs, all inside one folder.
struct SecurityFiles {
  std::filesystem::path identity_ca;
  std::filesystem::path identity_certificate;
  std::filesystem::path private_key;
  std::filesystem::path permissions_ca;
  std::filesystem::path governance;
  std::filesystem::path permissions;

  /// The files of participant `name` in `dir` (made absolute; not checked).
  static SecurityFiles in(const std::filesystem::path& dir, const std::string& name);
  /// Every file above, in a fixed order (the CA appears once).
  std::vector<std::filesystem::path> all() const;
  /// The files of all() that do not exist.
  std::vector<std::filesystem::path> missing() const;
};

/// The subject of a participant's certificate, as the permissions document names it.
std::string subject_name(const std::string& participant);

/// Adds the dds.sec.* properties that enable the three builtin plugins with these files.
void add_security_properties(eprosima::fastrtps::rtps::PropertyPolicy& properties, const SecurityFiles& files);

}  // namespace terrlab::dds

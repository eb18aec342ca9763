#include "common/dds/security.h"

namespace terrlab::dds {

namespace fs = std::filesystem;

SecurityFiles SecurityFiles::in(const fs::path& dir, const std::string& name) {
  const fs::path d = fs::absolute(dir).lexically_normal();
  SecurityFiles f;
  f.identity_ca = d / "ca.cert.pem";
  const fs::path separate = d / "permissions_ca.cert.pem";
  f.permissions_ca = fs::exists(separate) ? separate : f.identity_ca;
  f.identity_certificate = d / (name + ".cert.pem");
  f.private_key = d / (name + ".key.pem");
  f.governance = d / "governance.p7s";
  f.permissions = d / (name + ".permissions.p7s");
  return f;
}

std::vector<fs::path> SecurityFiles::all() const {
  std::vector<fs::path> out = {identity_ca, identity_certificate, private_key, governance, permissions};
  if (permissions_ca != identity_ca) out.insert(out.begin() + 1, permissions_ca);
  return out;
}

std::vector<fs::path> SecurityFiles::missing() const {
  std::vector<fs::path> out;
  for (const auto& f : all()) {
    if (!fs::is_regular_file(f)) out.push_back(f);
  }
  return out;
}

std::string subject_name(const std::string& participant) { return "CN=" + participant + ",O=TerrLab"; }

void add_security_properties(eprosima::fastrtps::rtps::PropertyPolicy& properties, const SecurityFiles& files) {
  auto& p = properties.properties();
  auto uri = [](const fs::path& f) { return "file://" + f.string(); };
  p.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_ca", uri(files.identity_ca));
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_certificate", uri(files.identity_certificate));
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.private_key", uri(files.private_key));
  p.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions_ca", uri(files.permissions_ca));
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.governance", uri(files.governance));
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions", uri(files.permissions));
  p.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

}  // namespace terrlab::dds

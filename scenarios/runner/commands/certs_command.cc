#include "scenarios/runner/commands/certs_command.h"

#include <cstdlib>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include "common/config/config.h"
#include "common/core/text_file.h"
#include "common/dds/security.h"
#include "common/dds/topics.h"
#include "common/process/run_process.h"
#include "scenarios/runner/commands/run_command.h"
#include "scenarios/runner/scenario.h"
#include "scenarios/runner/security_documents.h"

namespace terrlab::runner {

namespace fs = std::filesystem;

namespace {

/// Bad input: exit 2.
class BadInput : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::string read_text(const fs::path& f) { return read_text_file(f).value_or(""); }

void write_text(const fs::path& f, const std::string& text) {
  std::ofstream out(f);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + f.string());
}

/// Runs `openssl ARGS...` with its output in a scratch file; throws with openssl's own message on failure.
class Openssl {
 public:
  explicit Openssl(fs::path scratch) : scratch_(std::move(scratch)) {}

  void operator()(const std::vector<std::string>& args) const {
    std::vector<std::string> argv = {"openssl"};
    argv.insert(argv.end(), args.begin(), args.end());
    const fs::path log = scratch_ / "openssl.log";
    process::RunOptions options;
    options.output = process::RunOptions::Output::kFile;
    options.output_file = log;
    options.stdin_from_null = true;
    const process::ExitStatus status = process::run(argv, options);
    if (status.start_error == ENOENT) {
      throw std::runtime_error("the openssl command is not on PATH (Debian: apt-get install openssl)");
    }
    if (status.start_error != 0) throw std::runtime_error(std::string("cannot start openssl: ") + std::strerror(status.start_error));
    if (!status.ok()) {
      std::string cmd;
      for (const auto& a : argv) cmd += (cmd.empty() ? "" : " ") + a;
      std::string text = read_text(log);
      while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
      throw std::runtime_error("`" + cmd + "` failed" +
                               (!status.signaled ? " (status " + std::to_string(status.code) + ")" : "") +
                               (text.empty() ? std::string() : ":\n" + text));
    }
  }

 private:
  fs::path scratch_;
};

/// A scratch folder removed on scope exit.
struct Scratch {
  fs::path dir;
  Scratch() {
    std::string pattern = (fs::temp_directory_path() / "terrlab-certs-XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw std::runtime_error("cannot make a scratch folder in " + fs::temp_directory_path().string());
    dir = pattern;
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

/// The openssl configuration: our own, so the system's openssl.cnf cannot add or conflict with extensions.
const char* kOpensslConfig =
    "[req]\n"
    "distinguished_name = dn\n"
    "prompt = no\n"
    "[dn]\n"
    "[v3_ca]\n"
    "basicConstraints = critical, CA:TRUE\n"
    "keyUsage = critical, keyCertSign, cRLSign, digitalSignature\n"
    "subjectKeyIdentifier = hash\n"
    "[v3_participant]\n"
    "basicConstraints = critical, CA:FALSE\n"
    "keyUsage = critical, digitalSignature, keyAgreement\n"
    "subjectKeyIdentifier = hash\n"
    "authorityKeyIdentifier = keyid\n";

std::string utc(std::chrono::system_clock::time_point t) {
  const std::time_t tt = std::chrono::system_clock::to_time_t(t);
  std::tm tm{};
  gmtime_r(&tt, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  return buf;
}

/// openssl -subj form of common/dds/security.h's subject_name.
std::string openssl_subject(const std::string& name) { return "/O=TerrLab/CN=" + name; }

std::map<std::string, std::vector<std::string>> parse_grants(const std::vector<std::string>& grants) {
  std::map<std::string, std::vector<std::string>> out;
  for (const auto& g : grants) {
    const auto eq = g.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == g.size()) {
      throw BadInput("--grant " + g + ": expected NAME=Topic[+Topic...]");
    }
    std::stringstream topics(g.substr(eq + 1));
    std::string t;
    while (std::getline(topics, t, '+')) {
      try {
        dds::topic_info(t);
      } catch (const std::exception&) {
        throw BadInput("--grant " + g + ": '" + t + "' is not a topic of the DDS contract");
      }
      out[g.substr(0, eq)].push_back(t);
    }
  }
  return out;
}

void restrict_to_owner(const fs::path& f) {
  fs::permissions(f, fs::perms::owner_read | fs::perms::owner_write, fs::perm_options::replace);
}

/// Who needs files: the participants the scenario starts (and the coordinator), then --participants.
std::vector<std::string> participant_names(const CertsOptions& options) {
  std::vector<std::string> names;
  auto add_name = [&](const std::string& n) {
    if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
  };
  if (options.scenario) {
    try {
      const Scenario sc = load_scenario(*options.scenario, {}, false);
      add_name("terrlab");
      for (const auto& p : sc.participants) add_name(p.name);
    } catch (const config::Error& e) {
      throw BadInput(e.what());
    }
  }
  for (const auto& n : options.participants) {
    if (n.empty() || n.find_first_of("/ \t") != std::string::npos) throw BadInput("--participants: bad name '" + n + "'");
    add_name(n);
  }
  if (names.empty()) throw BadInput("certs: give --participants a,b,... or --scenario FILE");
  return names;
}

/// The files of the folder: the CA's, the governance, and those of every participant.
struct CertFiles {
  fs::path dir;
  fs::path ca_cert, ca_key, governance;
  bool new_ca = false;  ///< no CA yet: one is made (and a new governance with it)
};

CertFiles cert_files(const fs::path& dir) {
  CertFiles f;
  f.dir = dir;
  f.ca_cert = dds::SecurityFiles::in(dir, "x").identity_ca;
  f.ca_key = dir / "ca.key.pem";
  f.governance = dds::SecurityFiles::in(dir, "x").governance;
  f.new_ca = !fs::exists(f.ca_cert) || !fs::exists(f.ca_key);
  if (f.new_ca && (fs::exists(f.ca_cert) || fs::exists(f.ca_key))) {
    throw BadInput(dir.string() + " holds only half a CA (ca.cert.pem and ca.key.pem go together); remove it or use another folder");
  }
  return f;
}

/// Nothing is overwritten without --force; a new CA makes an old governance useless, so it counts too.
void refuse_overwrites(const CertFiles& files, const std::vector<std::string>& names) {
  std::vector<fs::path> targets;
  for (const auto& n : names) {
    const auto f = dds::SecurityFiles::in(files.dir, n);
    targets.insert(targets.end(), {f.identity_certificate, f.private_key, f.permissions, files.dir / (n + ".permissions.xml")});
  }
  if (files.new_ca) targets.insert(targets.end(), {files.governance, files.dir / "governance.xml"});
  for (const auto& t : targets) {
    if (fs::exists(t)) throw BadInput(t.string() + " exists; not overwritten (--force re-issues it)");
  }
}

/// What openssl signs with: the scratch folder's configuration, the CA, the validity.
struct Signer {
  const Openssl& openssl;
  const Scratch& scratch;
  fs::path cnf;
  const CertFiles& files;
  std::string days, not_before, not_after;

  void sign(const fs::path& xml, const fs::path& p7s) const {
    openssl({"smime", "-sign", "-text", "-in", xml.string(), "-out", p7s.string(), "-signer", files.ca_cert.string(),
             "-inkey", files.ca_key.string()});
  }
};

void make_ca(const Signer& s) {
  s.openssl({"genpkey", "-algorithm", "EC", "-pkeyopt", "ec_paramgen_curve:prime256v1", "-out", s.files.ca_key.string()});
  restrict_to_owner(s.files.ca_key);
  s.openssl({"req", "-config", s.cnf.string(), "-x509", "-new", "-sha256", "-key", s.files.ca_key.string(), "-days",
             s.days, "-subj", "/O=TerrLab/CN=TerrLab CA", "-extensions", "v3_ca", "-out", s.files.ca_cert.string()});
}

/// A participant's key, its certificate signed by the CA and its signed permissions.
void make_participant(const Signer& s, const std::string& n, const std::vector<std::string>& granted) {
  const auto f = dds::SecurityFiles::in(s.files.dir, n);
  const fs::path csr = s.scratch.dir / (n + ".csr");
  s.openssl({"genpkey", "-algorithm", "EC", "-pkeyopt", "ec_paramgen_curve:prime256v1", "-out", f.private_key.string()});
  restrict_to_owner(f.private_key);
  s.openssl({"req", "-config", s.cnf.string(), "-new", "-sha256", "-key", f.private_key.string(), "-subj",
             openssl_subject(n), "-out", csr.string()});
  s.openssl({"x509", "-req", "-sha256", "-in", csr.string(), "-CA", s.files.ca_cert.string(), "-CAkey",
             s.files.ca_key.string(), "-CAcreateserial", "-CAserial", (s.scratch.dir / "ca.srl").string(), "-days",
             s.days, "-extfile", s.cnf.string(), "-extensions", "v3_participant", "-out",
             f.identity_certificate.string()});
  const TopicGrant grant = grant_for(n, granted);
  const fs::path xml = s.files.dir / (n + ".permissions.xml");
  write_text(xml, permissions_xml(n, grant, s.not_before, s.not_after));
  s.sign(xml, f.permissions);
  std::string pub;
  for (const auto& t : grant.publish) pub += (pub.empty() ? "" : ", ") + t;
  std::cout << "made " << n << ": certificate, key, permissions (publishes " << pub << ")\n";
}

/// Makes what is missing (or everything, with --force) in options.dir.
void make_files(const CertsOptions& options, std::vector<std::string> names) {
  const auto grants = parse_grants(options.grants);
  for (const auto& [name, topics] : grants) {
    if (std::find(names.begin(), names.end(), name) == names.end()) {
      throw BadInput("--grant " + name + "=...: '" + name + "' is not among the participants");
    }
  }
  const fs::path dir = fs::absolute(options.dir).lexically_normal();
  fs::create_directories(dir);
  if (std::find(names.begin(), names.end(), "terrlab") == names.end() &&
      !dds::SecurityFiles::in(dir, "terrlab").missing().empty()) {
    names.insert(names.begin(), "terrlab");  // the coordinator takes part in every run
  }
  const CertFiles files = cert_files(dir);
  if (!options.force) refuse_overwrites(files, names);
  Scratch scratch;
  const Openssl openssl(scratch.dir);
  const fs::path cnf = scratch.dir / "openssl.cnf";
  write_text(cnf, kOpensslConfig);
  const auto now = std::chrono::system_clock::now();
  // A day of slack before now: hosts' clocks differ.
  const Signer signer{openssl, scratch, cnf, files, std::to_string(options.days), utc(now - std::chrono::hours(24)),
                      utc(now + std::chrono::hours(24) * options.days)};
  if (files.new_ca) {
    make_ca(signer);
    std::cout << "made CA " << files.ca_cert.string() << "\n";
  } else {
    std::cout << "using the CA in " << files.ca_cert.string() << "\n";
  }
  if (files.new_ca || !fs::exists(files.governance)) {
    write_text(dir / "governance.xml", governance_xml());
    signer.sign(dir / "governance.xml", files.governance);
    std::cout << "made " << files.governance.string() << "\n";
  }
  for (const auto& n : names) {
    const auto g = grants.find(n);
    make_participant(signer, n, g == grants.end() ? std::vector<std::string>{} : g->second);
  }
  std::cout << "scenario key: security: {enabled: true, dir: " << dir.string() << "}\n";
}

}  // namespace

int make_certs(const CertsOptions& options) {
  try {
    make_files(options, participant_names(options));
    return kOk;
  } catch (const BadInput& e) {
    std::cerr << "terrlab certs: " << e.what() << "\n";
    return kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "terrlab certs: " << e.what() << "\n";
    return kRunFailed;
  }
}

void add_certs_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<CertsOptions>();
  auto* cmd = app.add_subcommand("certs", "make the CA, certificates, governance and permissions for DDS Security");
  cmd->add_option("dir", options->dir, "folder to write (the scenario's security.dir)")->required();
  cmd->add_option("--participants", options->participants, "participant names (the coordinator terrlab is added)")
      ->delimiter(',');
  cmd->add_option("--scenario", options->scenario, "make files for every participant this scenario starts")
      ->check(CLI::ExistingFile);
  cmd->add_option("--grant", options->grants, "NAME=Topic+Topic: let NAME also publish these topics")->take_all();
  cmd->add_option("--days", options->days, "validity of new certificates and permissions")->check(CLI::Range(1, 36500));
  cmd->add_flag("--force", options->force, "re-issue participants' files that exist");
  cmd->callback([options, &exit_code] { exit_code = make_certs(*options); });
}

}  // namespace terrlab::runner

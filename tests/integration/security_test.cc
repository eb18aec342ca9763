/// DDS Security end to end (issue 9 part 3): `terrlab certs`, the scenario's security section, and attackers
/// that try to inject samples into a running secured closed loop (scenarios/default.yaml, 20 s simulated),
/// and a look at the wire (loopback) for plaintext.
#include <gtest/gtest.h>
#include <arpa/inet.h>
#include <linux/if_packet.h>
#include <net/ethernet.h>
#include <net/if.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <fstream>
#include <map>
#include <memory>
#include <string_view>
#include <thread>

#include "common/dds/domain_lock.h"
#include "tests/integration/command.h"
#include "tests/integration/mcap_check.h"

namespace terrlab::testing {
namespace {

namespace fs = std::filesystem;

const std::string kIntruder = "intruder_x9";

std::string closed_loop() { return std::string(TERRLAB_SOURCE_DIR) + "/scenarios/default.yaml"; }

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

CommandResult certs(std::vector<std::string> args, std::vector<std::string> env = {}) {
  args.insert(args.begin(), {bin("terrlab"), "certs"});
  Command c(args, env);
  return c.wait(std::chrono::seconds(120));
}

/// openssl's verdict on a file, for checks independent of terrlab.
CommandResult openssl(const std::vector<std::string>& args) {
  std::vector<std::string> argv = {"/usr/bin/openssl"};
  argv.insert(argv.end(), args.begin(), args.end());
  return run(argv, std::chrono::seconds(60));
}

/// Every CSV file of a run folder by name.
std::map<std::string, std::string> csv_files(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() == ".csv") out[e.path().filename().string()] = read_file(e.path());
  }
  return out;
}

/// Recorded samples (any topic) whose payload carries the intruder's name as header.source.
int intruder_samples(const fs::path& mcap) {
  const auto content = parse_mcap(read_file(mcap));
  int n = 0;
  for (const auto& m : content.messages) n += contains(m.payload, kIntruder) ? 1 : 0;
  return n;
}

/// A secured run. Fast DDS 2.9's secured discovery sometimes stalls before step 0; `terrlab run` itself then starts
/// the participants again (up to 5 attempts, run_command.cc), so a test does not.
CommandResult run_secured(const std::vector<std::string>& argv) { return run(argv, std::chrono::seconds(400)); }

TEST(Certs, MakesFilesOpensslVerifiesAndNeverOverwritesWithoutForce) {
  const auto dir = fresh_dir() / "certs";
  auto r = certs({dir.string(), "--participants", "p1,p2", "--grant", "p1=VehicleTruth+SensorInfo"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"ca.cert.pem", "ca.key.pem", "governance.xml", "governance.p7s"}) EXPECT_TRUE(fs::exists(dir / f)) << f;
  for (const char* n : {"terrlab", "p1", "p2"}) {
    for (const char* suffix : {".cert.pem", ".key.pem", ".permissions.xml", ".permissions.p7s"}) {
      EXPECT_TRUE(fs::exists(dir / (std::string(n) + suffix))) << n << suffix;
    }
    const auto verify = openssl({"verify", "-CAfile", (dir / "ca.cert.pem").string(), (dir / (std::string(n) + ".cert.pem")).string()});
    EXPECT_EQ(verify.exit_code, 0) << verify.output;
    struct stat st {};
    ASSERT_EQ(::stat((dir / (std::string(n) + ".key.pem")).c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 077, 0u) << n << ": private key readable by others";
  }
  // The signed documents verify against the CA and carry the grants.
  const auto gov = openssl({"smime", "-verify", "-text", "-CAfile", (dir / "ca.cert.pem").string(), "-in", (dir / "governance.p7s").string()});
  ASSERT_EQ(gov.exit_code, 0) << gov.output;
  EXPECT_TRUE(contains(gov.output, "<rtps_protection_kind>ENCRYPT</rtps_protection_kind>"));
  EXPECT_TRUE(contains(gov.output, "<enable_join_access_control>true</enable_join_access_control>"));
  EXPECT_TRUE(contains(gov.output, "<allow_unauthenticated_participants>false</allow_unauthenticated_participants>"));
  const auto p1 = openssl({"smime", "-verify", "-text", "-CAfile", (dir / "ca.cert.pem").string(), "-in", (dir / "p1.permissions.p7s").string()});
  ASSERT_EQ(p1.exit_code, 0) << p1.output;
  EXPECT_TRUE(contains(p1.output, "<publish><topics><topic>ClockAck</topic><topic>ParticipantStatus</topic><topic>VehicleTruth</topic><topic>SensorInfo</topic></topics></publish>")) << p1.output;
  EXPECT_TRUE(contains(p1.output, "<subject_name>CN=p1,O=TerrLab</subject_name>"));
  const auto p2 = read_file(dir / "p2.permissions.xml");
  EXPECT_TRUE(contains(p2, "<publish><topics><topic>ClockAck</topic><topic>ParticipantStatus</topic></topics></publish>")) << p2;
  const auto coordinator = read_file(dir / "terrlab.permissions.xml");
  EXPECT_TRUE(contains(coordinator, "<publish><topics><topic>ClockStep</topic><topic>ScenarioConfig</topic></topics></publish>"));

  // Again: refused, nothing touched.
  const auto cert_before = read_file(dir / "p1.cert.pem");
  r = certs({dir.string(), "--participants", "p1"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, (dir / "p1.cert.pem").string() + " exists; not overwritten (--force re-issues it)")) << r.output;
  EXPECT_EQ(read_file(dir / "p1.cert.pem"), cert_before);
  // --force re-issues p1 with the same CA; a new participant joins the same CA.
  const auto ca_before = read_file(dir / "ca.cert.pem");
  r = certs({dir.string(), "--participants", "p1", "--force"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(read_file(dir / "p1.cert.pem"), cert_before);
  r = certs({dir.string(), "--participants", "p3"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "using the CA in")) << r.output;
  EXPECT_EQ(read_file(dir / "ca.cert.pem"), ca_before);
  for (const char* n : {"p1", "p3"}) {
    EXPECT_EQ(openssl({"verify", "-CAfile", (dir / "ca.cert.pem").string(), (dir / (std::string(n) + ".cert.pem")).string()}).exit_code, 0) << n;
  }
}

TEST(Certs, ClearErrors) {
  const auto dir = fresh_dir();
  auto r = certs({(dir / "a").string(), "--participants", "p1"}, {"PATH=/nonexistent"});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "terrlab certs: the openssl command is not on PATH (Debian: apt-get install openssl)")) << r.output;
  r = certs({(dir / "b").string(), "--participants", "p1", "--grant", "p1=BathyPings"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "--grant p1=BathyPings: 'BathyPings' is not a topic of the DDS contract")) << r.output;
  r = certs({(dir / "c").string()});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "give --participants a,b,... or --scenario FILE")) << r.output;
  // openssl itself failing is shown with its own words.
  fs::create_directories(dir / "d");
  std::ofstream(dir / "d" / "ca.cert.pem") << "not a certificate\n";
  std::ofstream(dir / "d" / "ca.key.pem") << "not a key\n";
  r = certs({(dir / "d").string(), "--participants", "p1"});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "`openssl smime -sign")) << r.output;
  EXPECT_TRUE(contains(r.output, "failed (status 3):\nCould not read signer certificate from " + (dir / "d" / "ca.cert.pem").string())) << r.output;
}

TEST(Certs, ForAScenarioCoversEveryParticipantOfTheRun) {
  const auto dir = fresh_dir() / "certs";
  const auto r = certs({dir.string(), "--scenario", closed_loop()});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* n : {"terrlab", "vehicle_sim", "sensor_sim", "ins_bridge", "nav_pmf", "nav_pf", "nav_tercom"}) {
    EXPECT_TRUE(fs::exists(dir / (std::string(n) + ".permissions.p7s"))) << n;
  }
  EXPECT_TRUE(contains(read_file(dir / "sensor_sim.permissions.xml"),
                       "<publish><topics><topic>ClockAck</topic><topic>ParticipantStatus</topic><topic>BathyPing</topic><topic>SensorInfo</topic></topics></publish>"));
  EXPECT_TRUE(contains(read_file(dir / "nav_pf.permissions.xml"),
                       "<publish><topics><topic>ClockAck</topic><topic>ParticipantStatus</topic><topic>PositionFix</topic><topic>FilterSnapshot</topic></topics></publish>"));
}

/// four_participants.yaml with a security section; returns the scenario file.
fs::path secured_four(const fs::path& dir, const std::string& certs_dir, const std::string& p3_extra = "") {
  const fs::path file = dir / "secured_four.yaml";
  std::ofstream out(file);
  out << "name: secured_four\nseed: 7\nduration_s: 5\nstep_s: 0.1\noutput: {report: false}\n"
         "participants:\n"
         "  - {name: p1, executable: test_participant, args: [--publish, VehicleTruth, --samples-per-step, \"10\"]}\n"
         "  - {name: p2, executable: test_participant, args: [--subscribe, VehicleTruth, --publish, NavSolution]}\n"
         "  - {name: p3, executable: test_participant, args: [--subscribe, \"VehicleTruth,NavSolution\", --publish, BathyPing" << p3_extra << "]}\n"
         "  - {name: p4, executable: test_participant, args: [--subscribe, \"VehicleTruth,NavSolution,BathyPing\"]}\n"
         "security:\n"
         "  enabled: true\n"
         "  dir: " << certs_dir << "\n";  // line 13
  return file;
}

TEST(SecurityScenario, MissingFilesAreNamedWithKeyAndLine) {
  const auto dir = fresh_dir();
  ASSERT_EQ(certs({(dir / "certs").string(), "--participants", "p1,p2,p3"}).exit_code, 0);
  const auto file = secured_four(dir, "certs");
  auto r = run({bin("terrlab"), "run", file.string(), "--out", (dir / "run").string()});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, file.string() + ":13: key 'security.dir': missing " + (dir / "certs" / "p4.cert.pem").string() +
                                     " (participant 'p4'; `terrlab certs " + (dir / "certs").string() + " --participants p4` adds it)"))
      << r.output;
  r = run({bin("terrlab"), "run", secured_four(dir, "elsewhere").string()});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, ":13: key 'security.dir': folder " + (dir / "elsewhere").string() + " does not exist")) << r.output;
  r = run({bin("terrlab"), "run", file.string(), "--set", "security.dir=\"\""});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "key 'security.dir': required when security.enabled is true")) << r.output;
}

TEST(SecurityScenario, SecuredRunRecordsWhatTheUnsecuredOneDoesAndEnforcesPermissions) {
  const auto dir = fresh_dir();
  ASSERT_EQ(certs({(dir / "certs").string(), "--participants", "p1,p2,p3,p4", "--grant", "p1=VehicleTruth", "--grant",
                   "p2=NavSolution", "--grant", "p3=BathyPing"})
                .exit_code,
            0);
  const auto file = secured_four(dir, "certs");
  auto r = run_secured({bin("terrlab"), "run", file.string(), "--out", (dir / "secured").string()});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "DDS Security on")) << r.output;
  r = run({bin("terrlab"), "run", file.string(), "--out", (dir / "plain").string(), "--set", "security.enabled=false"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(read_file(dir / "secured" / "record.mcap") == read_file(dir / "plain" / "record.mcap"))
      << "security changed the recording";
  EXPECT_TRUE(contains(read_file(dir / "secured" / "logs" / "p1.log"), "finished"));

  // p3 without the right to publish BathyPing: its writer is refused and the run fails naming it.
  ASSERT_EQ(certs({(dir / "certs").string(), "--participants", "p3", "--force"}).exit_code, 0);
  r = run({bin("terrlab"), "run", file.string(), "--out", (dir / "denied").string()});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "participant 'p3'")) << r.output;
  EXPECT_TRUE(contains(read_file(dir / "denied" / "logs" / "p3.log"), "BathyPing")) << read_file(dir / "denied" / "logs" / "p3.log");
}

/// Watches every packet on the loopback interface (a raw AF_PACKET socket: needs CAP_NET_RAW) for a marker.
class LoopbackSniffer {
 public:
  explicit LoopbackSniffer(std::string marker) : marker_(std::move(marker)) {
    fd_ = ::socket(AF_PACKET, SOCK_RAW, htons(ETH_P_ALL));
    if (fd_ < 0) return;
    sockaddr_ll addr{};
    addr.sll_family = AF_PACKET;
    addr.sll_protocol = htons(ETH_P_ALL);
    addr.sll_ifindex = static_cast<int>(if_nametoindex("lo"));
    if (::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
      ::close(fd_);
      fd_ = -1;
      return;
    }
    thread_ = std::thread([this] {
      std::string buf(65536, '\0');
      while (!stop_) {
        pollfd p{fd_, POLLIN, 0};
        if (::poll(&p, 1, 50) <= 0) continue;
        const ssize_t n = ::recv(fd_, buf.data(), buf.size(), 0);
        if (n <= 0) continue;
        bytes_ += static_cast<uint64_t>(n);
        if (std::string_view(buf.data(), static_cast<size_t>(n)).find(marker_) != std::string_view::npos) ++hits_;
      }
    });
  }
  ~LoopbackSniffer() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
    if (fd_ >= 0) ::close(fd_);
  }
  bool ok() const { return fd_ >= 0; }
  uint64_t bytes() const { return bytes_; }
  int hits() const { return hits_; }

 private:
  std::string marker_;
  int fd_ = -1;
  std::atomic<bool> stop_{false};
  std::atomic<uint64_t> bytes_{0};
  std::atomic<int> hits_{0};
  std::thread thread_;
};

TEST(SecurityScenario, NoPlaintextOnTheWire) {
  // UDP only, so every sample crosses the loopback interface; p3's pings carry a marker in their sensor name.
  const auto dir = fresh_dir();
  const std::string marker = "plaintext-marker-" + std::to_string(::getpid());
  ASSERT_EQ(certs({(dir / "certs").string(), "--participants", "p1,p2,p3,p4", "--grant", "p1=VehicleTruth", "--grant",
                   "p2=NavSolution", "--grant", "p3=BathyPing"})
                .exit_code,
            0);
  const auto file = secured_four(dir, "certs", ", --sensor, " + marker);
  for (const bool secured : {false, true}) {
    LoopbackSniffer sniffer(marker);
    if (!sniffer.ok()) GTEST_SKIP() << "no raw socket on lo here (needs CAP_NET_RAW): the wire is not checked";
    const auto out = dir / (secured ? "secured" : "plain");
    const auto r = run_secured({bin("terrlab"), "run", file.string(), "--out", out.string(), "--transport", "udp",
                                "--set", "security.enabled=" + std::string(secured ? "true" : "false")});
    ASSERT_EQ(r.exit_code, 0) << r.output;
    std::cout << (secured ? "secured" : "unsecured") << " run: " << sniffer.bytes() << " bytes on lo, marker seen in "
              << sniffer.hits() << " packets\n";
    EXPECT_GT(sniffer.bytes(), 100000u);
    if (secured) {
      EXPECT_EQ(sniffer.hits(), 0) << "plaintext sample data crossed the wire";
    } else {
      EXPECT_GT(sniffer.hits(), 0) << "the marker should be visible without security (else this check proves nothing)";
    }
  }
}

/// The closed loop secured, and attackers on its domain. ctest runs each test in its own process (in
/// parallel): each process makes its own certificates and the reference runs it needs, in its own folder.
class SecureClosedLoop : public ::testing::Test {
 protected:
  static fs::path base() {
    return fs::path(TERRLAB_BINARY_DIR) / "test-runs" / ("SecureClosedLoop-" + std::to_string(::getpid()));
  }
  static fs::path run_certs() { return base() / "certs"; }
  static fs::path foreign_certs() { return base() / "foreign"; }

  static std::vector<std::string> loop_argv(const fs::path& out, int domain, bool secured) {
    std::vector<std::string> argv = {bin("terrlab"), "run", closed_loop(), "--out", out.string(), "--domain",
                                     std::to_string(domain), "--set", "duration_s=20", "--set", "output.report=false"};
    if (secured) argv.insert(argv.end(), {"--set", "security.enabled=true", "--set", "security.dir=" + run_certs().string()});
    return argv;
  }
  static CommandResult run_loop(const fs::path& out, int domain, bool secured) {
    return run(loop_argv(out, domain, secured), std::chrono::seconds(400));
  }
  /// Until the run's recording holds its first steps (it is flushed every step), or the timeout.
  static void wait_until_running(const fs::path& record, std::chrono::seconds timeout) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    std::error_code ec;
    while (std::chrono::steady_clock::now() < until) {
      if (fs::exists(record, ec) && fs::file_size(record, ec) > 200000) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }

  static void SetUpTestSuite() {
    fs::remove_all(base());
    fs::create_directories(base());
    for (const auto& args : std::vector<std::vector<std::string>>{
             {run_certs().string(), "--scenario", closed_loop()},
             {run_certs().string(), "--participants", kIntruder},
             {foreign_certs().string(), "--participants", "sensor_sim," + kIntruder, "--grant", kIntruder + "=BathyPing+PositionFix"}}) {
      const auto r = certs(args);
      if (r.exit_code != 0) setup_log_ += "terrlab certs failed:\n" + r.output + "\n";
    }
  }
  static void TearDownTestSuite() {
    if (::testing::UnitTest::GetInstance()->Passed()) fs::remove_all(base());
  }

  /// A reference run without attacker (made once per process).
  static fs::path reference(bool secured) {
    const auto out = base() / (secured ? "secured" : "plain");
    if (!fs::exists(out / "metrics.json")) {
      auto domain = dds::DomainLock::claim();
      auto r = run_loop(out, domain.id(), secured);
      EXPECT_EQ(r.exit_code, 0) << r.output;
    }
    return out;
  }

  /// Runs the secured loop with an injector started with `injector_args` on its domain; returns the
  /// injector's log. The run must succeed, record nothing of the intruder, and give the reference results:
  /// the unsecured run's, which SecurityDoesNotChangeTheResults shows equal to the secured run's (one secured
  /// run per test instead of two: secured discovery sometimes stalls on a loaded machine, see docs/SECURITY.md).
  std::string attack(const std::string& tag, const std::vector<std::string>& injector_args, bool secured = true) {
    const auto ref = secured ? reference(false) : fs::path();
    auto domain = dds::DomainLock::claim();
    std::vector<std::string> argv = {bin("injector"), "--name", kIntruder, "--domain", std::to_string(domain.id()),
                                     "--topics", "BathyPing,PositionFix"};
    argv.insert(argv.end(), injector_args.begin(), injector_args.end());
    const auto out = base() / tag;
    fs::remove_all(out);
    // The intruder joins the loop once it runs (the attack), not during its discovery: handshakes
    // failing while the run's participants discover each other made Fast DDS 2.9's secured discovery stall
    // more often (3 stalls in a row once in CI).
    // (The unsecured control's 20 s take about 3 s: its intruder starts first, or it would come too late.)
    std::unique_ptr<Command> injector;
    if (!secured) injector = std::make_unique<Command>(argv);
    Command loop(loop_argv(out, domain.id(), secured));
    if (secured) {
      // A stalled discovery gives up after 30 s and the runner starts the participants again (5 attempts).
      wait_until_running(out / "record.mcap", std::chrono::seconds(240));
      injector = std::make_unique<Command>(argv);
    }
    const CommandResult r = loop.wait(std::chrono::seconds(400));
    // SIGTERM, then SIGKILL: under load an injector whose handshakes keep failing was once slow to stop.
    ::kill(injector->pid(), SIGTERM);
    std::this_thread::sleep_for(std::chrono::seconds(2));
    ::kill(injector->pid(), SIGKILL);
    const std::string log = injector->wait(std::chrono::seconds(30)).output;
    if (!secured) return log;
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(intruder_samples(out / "record.mcap"), 0) << "the intruder's samples reached the recorder";
    EXPECT_TRUE(csv_files(out) == csv_files(ref)) << "the attack changed the results";
    EXPECT_TRUE(read_file(out / "record.mcap") == read_file(ref / "record.mcap"));
    return log;
  }

  static std::string setup_log_;
};
std::string SecureClosedLoop::setup_log_;

TEST_F(SecureClosedLoop, SecurityDoesNotChangeTheResults) {
  ASSERT_TRUE(setup_log_.empty()) << setup_log_;
  const auto plain = csv_files(reference(false));
  EXPECT_GE(plain.size(), 5u);
  EXPECT_TRUE(plain == csv_files(reference(true)));
  EXPECT_TRUE(read_file(reference(false) / "record.mcap") == read_file(reference(true) / "record.mcap"));
}

TEST_F(SecureClosedLoop, WithoutSecurityTheInjectorGetsIn) {
  // The control: the same attack on an unsecured run reaches the recorder, so the checks below can fail.
  ASSERT_TRUE(setup_log_.empty()) << setup_log_;
  const auto log = attack("control", {}, false);
  const int n = intruder_samples(base() / "control" / "record.mcap");
  std::cout << "unsecured run: " << n << " intruder samples recorded\n";
  EXPECT_GT(n, 0) << log;
  EXPECT_TRUE(contains(log, "BathyPing now matched by")) << log;
}

TEST_F(SecureClosedLoop, InjectorWithoutCertificateIsIgnored) {
  ASSERT_TRUE(setup_log_.empty()) << setup_log_;
  const auto log = attack("no_certificate", {});
  EXPECT_TRUE(contains(log, "writer for BathyPing created")) << log;
  EXPECT_FALSE(contains(log, "BathyPing now matched by")) << log;
}

TEST_F(SecureClosedLoop, InjectorWithCertificateFromAnotherCaIsIgnored) {
  // A complete, self-consistent set from another CA, even one impersonating sensor_sim.
  ASSERT_TRUE(setup_log_.empty()) << setup_log_;
  auto log = attack("foreign_ca", {"--security-dir", foreign_certs().string()});
  EXPECT_TRUE(contains(log, "writer for BathyPing created")) << log;
  EXPECT_FALSE(contains(log, "BathyPing now matched by")) << log;
}

TEST_F(SecureClosedLoop, InjectorWithValidCertificateButNoPermissionIsRefused) {
  ASSERT_TRUE(setup_log_.empty()) << setup_log_;
  const auto log = attack("no_permission", {"--security-dir", run_certs().string()});
  EXPECT_TRUE(contains(log, "writer for BathyPing refused")) << log;
  EXPECT_TRUE(contains(log, "writer for PositionFix refused")) << log;
}

TEST_F(SecureClosedLoop, InjectorWithValidCertificateAndForgedPermissionsIsIgnored) {
  // The run's CA vouches for the intruder's identity, but its permissions (allowing BathyPing) are signed by
  // another permissions CA: its own checks pass, the run's participants reject them.
  ASSERT_TRUE(setup_log_.empty()) << setup_log_;
  const auto forged = base() / "forged";
  fs::create_directories(forged);
  for (const auto& f : {std::string("ca.cert.pem"), kIntruder + ".cert.pem", kIntruder + ".key.pem"}) {
    fs::copy_file(run_certs() / f, forged / f, fs::copy_options::overwrite_existing);
  }
  fs::copy_file(foreign_certs() / "ca.cert.pem", forged / "permissions_ca.cert.pem", fs::copy_options::overwrite_existing);
  for (const auto& f : {std::string("governance.p7s"), kIntruder + ".permissions.p7s"}) {
    fs::copy_file(foreign_certs() / f, forged / f, fs::copy_options::overwrite_existing);
  }
  const auto log = attack("forged_permissions", {"--security-dir", forged.string()});
  EXPECT_TRUE(contains(log, "writer for BathyPing created")) << log;
  EXPECT_FALSE(contains(log, "BathyPing now matched by")) << log;
}

}  // namespace
}  // namespace terrlab::testing

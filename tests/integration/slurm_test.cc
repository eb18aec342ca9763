/// A Monte Carlo campaign through a real Slurm cluster on this machine: munged, slurmctld and slurmd (Debian's
/// slurm-wlm) started by the test itself in a private folder and on private ports, the shipped job-array script
/// (scenarios/cluster/montecarlo_array.sbatch) submitted with sbatch, the shards merged, compared with the same
/// campaign run locally with --jobs 2: the same campaign.json, wall-clock figures aside. Skipped, with the reason,
/// where Slurm is not installed or does not start (not root, ports taken, ...).
#include <unistd.h>

#include <gtest/gtest.h>

#include <fstream>
#include <memory>
#include <thread>

#include <nlohmann/json.hpp>

#include "tests/integration/command.h"

namespace terrlab::testing {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

nlohmann::json without_wall_clock(const fs::path& file) {
  auto c = nlohmann::json::parse(read_file(file));
  c.erase("rtf");
  c.erase("throughput");
  return c;
}

std::string tail(const fs::path& file) {
  const auto text = read_file(file);
  return text.size() > 1500 ? text.substr(text.size() - 1500) : text;
}

/// A one-node Slurm cluster for the duration of the test.
class SlurmCluster {
 public:
  /// Empty when it runs; otherwise why not.
  std::string start() {
    for (const char* exe : {"/usr/sbin/munged", "/usr/sbin/slurmctld", "/usr/sbin/slurmd", "/usr/bin/sbatch", "/usr/bin/squeue", "/usr/bin/sinfo"}) {
      if (access(exe, X_OK) != 0) return std::string(exe) + " not found (Debian: apt-get install slurm-wlm)";
    }
    if (getuid() != 0) return "slurmd must run as root here";
    // Unix socket paths are short: a folder under /tmp.
    dir_ = fs::path("/tmp") / ("terrlab-slurm-" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "state");
    fs::create_directories(dir_ / "spool");
    fs::create_directories(dir_ / "munge");
    fs::permissions(dir_ / "munge", fs::perms::owner_all);
    {
      std::ofstream key(dir_ / "munge" / "munge.key", std::ios::binary);
      std::ifstream random("/dev/urandom", std::ios::binary);
      std::string bytes(1024, '\0');
      random.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
      key << bytes;
    }
    fs::permissions(dir_ / "munge" / "munge.key", fs::perms::owner_read);
    char host[256] = {};
    gethostname(host, sizeof(host) - 1);
    std::string node(host);
    node = node.substr(0, node.find('.'));
    const int port = 20000 + static_cast<int>(getpid() % 20000) * 2;
    const std::string d = dir_.string();
    std::ofstream conf(dir_ / "slurm.conf");
    conf << "ClusterName=terrlab\nSlurmctldHost=" << node << "(127.0.0.1)\nSlurmUser=root\nSlurmdUser=root\n"
         << "AuthType=auth/munge\nCredType=cred/munge\nAuthInfo=socket=" << d << "/munge/munge.socket\n"
         << "StateSaveLocation=" << d << "/state\nSlurmdSpoolDir=" << d << "/spool\n"
         << "SlurmctldPidFile=" << d << "/slurmctld.pid\nSlurmdPidFile=" << d << "/slurmd.pid\n"
         << "SlurmctldPort=" << port << "\nSlurmdPort=" << port + 1 << "\n"
         << "SlurmctldLogFile=" << d << "/slurmctld.log\nSlurmdLogFile=" << d << "/slurmd.log\n"
         << "ProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\nSelectType=select/cons_tres\n"
         << "SelectTypeParameters=CR_CPU\nSchedulerType=sched/builtin\nReturnToService=2\nMpiDefault=none\n"
         << "JobAcctGatherType=jobacct_gather/none\nAccountingStorageType=accounting_storage/none\n"
         << "NodeName=" << node << " NodeAddr=127.0.0.1 CPUs=" << std::thread::hardware_concurrency() << " State=UNKNOWN\n"
         << "PartitionName=terrlab Nodes=" << node << " Default=YES MaxTime=INFINITE State=UP\n";
    conf.close();
    env_ = {"SLURM_CONF=" + d + "/slurm.conf"};
    munged_ = std::make_unique<Command>(std::vector<std::string>{
        "/usr/sbin/munged", "--foreground", "--force", "--socket=" + d + "/munge/munge.socket",
        "--key-file=" + d + "/munge/munge.key", "--pid-file=" + d + "/munge/munged.pid",
        "--log-file=" + d + "/munge/munged.log", "--seed-file=" + d + "/munge/munged.seed"});
    for (int i = 0; i < 50 && !fs::exists(dir_ / "munge" / "munge.socket"); ++i) std::this_thread::sleep_for(100ms);
    if (!fs::exists(dir_ / "munge" / "munge.socket")) return "munged did not start: " + munged_->output_so_far();
    ctld_ = std::make_unique<Command>(std::vector<std::string>{"/usr/sbin/slurmctld", "-D", "-f", d + "/slurm.conf"}, env_);
    slurmd_ = std::make_unique<Command>(std::vector<std::string>{"/usr/sbin/slurmd", "-D", "-f", d + "/slurm.conf", "-N", node}, env_);
    for (int i = 0; i < 100; ++i) {
      const auto r = run_env({"/usr/bin/sinfo", "-h", "-o", "%T"});
      if (r.exit_code == 0 && r.output.find("idle") != std::string::npos) return "";
      std::this_thread::sleep_for(200ms);
    }
    return "the Slurm node did not become idle within 20 s; slurmctld.log: " + tail(dir_ / "slurmctld.log") +
           "\nslurmd.log: " + tail(dir_ / "slurmd.log");
  }

  /// Runs a Slurm client command against this cluster.
  CommandResult run_env(const std::vector<std::string>& argv, std::chrono::seconds timeout = 60s) {
    Command c(argv, env_);
    return c.wait(timeout);
  }

  ~SlurmCluster() {
    if (ctld_) run_env({"/usr/bin/scancel", "--user=root"});
    slurmd_.reset();
    ctld_.reset();
    munged_.reset();
    if (!dir_.empty()) fs::remove_all(dir_);
  }

  const fs::path& dir() const { return dir_; }

 private:
  fs::path dir_;
  std::vector<std::string> env_;
  std::unique_ptr<Command> munged_, ctld_, slurmd_;
};

TEST(Slurm, JobArrayCampaignEqualsTheLocalOne) {
  SlurmCluster cluster;
  if (const auto why = cluster.start(); !why.empty()) GTEST_SKIP() << "Slurm cannot start here: " << why;
  const auto out = fresh_dir();
  const std::string scenario = std::string(TERRLAB_SOURCE_DIR) + "/scenarios/default.yaml";
  const std::vector<std::string> sets = {"--set", "duration_s=20"};
  // 6 seeds as a 2-task array (one CPU each), as docs/MONTE_CARLO.md submits it.
  std::vector<std::string> sbatch = {"/usr/bin/env", "TERRLAB=" + bin("terrlab"), "/usr/bin/sbatch", "--parsable",
                                     "--array=1-2", "--cpus-per-task=1", "--output=" + (out / "slurm-%A_%a.out").string(),
                                     std::string(TERRLAB_SOURCE_DIR) + "/scenarios/cluster/montecarlo_array.sbatch",
                                     scenario, "6", out.string()};
  sbatch.insert(sbatch.end(), sets.begin(), sets.end());
  const auto submitted = cluster.run_env(sbatch);
  ASSERT_EQ(submitted.exit_code, 0) << submitted.output;
  const std::string job = submitted.output.substr(0, submitted.output.find_first_of(";\n"));
  bool finished = false;
  for (int i = 0; i < 600 && !finished; ++i) {
    std::this_thread::sleep_for(500ms);
    const auto q = cluster.run_env({"/usr/bin/squeue", "-h", "-j", job});
    finished = q.exit_code == 0 && q.output.find_first_not_of(" \n") == std::string::npos;
  }
  ASSERT_TRUE(finished) << "job " << job << " still queued or running after 300 s";
  for (int k : {1, 2}) {
    ASSERT_TRUE(fs::exists(out / ("shard-" + std::to_string(k)) / "shard.json"))
        << "shard " << k << ": " << read_file(out / ("slurm-" + job + "_" + std::to_string(k) + ".out"));
  }
  const auto merged = run({bin("terrlab"), "montecarlo", "merge", (out / "shard-1").string(), (out / "shard-2").string(),
                           "--out", (out / "campaign").string()});
  ASSERT_EQ(merged.exit_code, 0) << merged.output;
  std::vector<std::string> local = {bin("terrlab"), "montecarlo", scenario, "--runs", "6", "--jobs", "2", "--out",
                                    (out / "local").string()};
  local.insert(local.end(), sets.begin(), sets.end());
  const auto l = run(local);
  ASSERT_EQ(l.exit_code, 0) << l.output;
  const auto c = without_wall_clock(out / "local" / "campaign.json");
  EXPECT_EQ(c["runs"], 6);
  EXPECT_EQ(c["ok_runs"], 6);
  EXPECT_EQ(without_wall_clock(out / "campaign" / "campaign.json"), c);
}

}  // namespace
}  // namespace terrlab::testing

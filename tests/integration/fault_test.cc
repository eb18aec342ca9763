/// Faults during a run: a participant killed, hung or failing is named within 2 s, the run exits non-zero,
/// nothing is left running, and what was recorded stays readable.
#include <gtest/gtest.h>

#include <signal.h>

#include <thread>

#include "common/mcap/reader.h"
#include "tests/integration/command.h"
#include "tests/integration/mcap_check.h"

namespace terrlab::testing {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

/// The scenario's arguments of each test participant (four_participants.yaml), by index.
const std::vector<std::string> kArgs = {"[--publish, VehicleTruth, --samples-per-step, '10']",
                                        "[--subscribe, VehicleTruth, --publish, NavSolution]",
                                        "[--subscribe, 'VehicleTruth,NavSolution', --publish, BathyPing, --beams, '64']",
                                        "[--subscribe, 'VehicleTruth,NavSolution,BathyPing']"};

/// --set that makes participant `index` create out/<marker> when it starts step 200 (well into the run).
std::vector<std::string> mark_step(const fs::path& out, int index) {
  std::string args = kArgs[static_cast<std::size_t>(index)];
  args.pop_back();
  args += ", --touch-at, '200', --touch-file, '" + (out / "marker").string() + "']";
  return {"--set", "participants." + std::to_string(index) + ".args=" + args};
}

/// A long run (6000 steps) of the four test participants, started in the background.
std::unique_ptr<Command> start_long_run(const fs::path& out, std::vector<std::string> extra = {}) {
  std::vector<std::string> argv = {bin("terrlab"), "run", scenario("four_participants.yaml"), "--out", out.string(),
                                   "--set", "duration_s=600", "--set", "run.step_timeout_s=1.5"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return std::make_unique<Command>(argv);
}

/// Waits until the run reached step 200 (the marker of mark_step) and returns the participant's pid.
pid_t wait_running(const Command& c, const fs::path& out, const std::string& name) {
  const auto deadline = Clock::now() + std::chrono::seconds(60);
  while (Clock::now() < deadline) {
    auto pids = find_processes({"test_participant", "--name " + name + " ", out.string()});
    if (!pids.empty() && fs::exists(out / "marker")) return pids.front();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ADD_FAILURE() << "participant " << name << " never reached step 200:\n" << c.output_so_far();
  return -1;
}

/// Seconds until `needle` shows in the command's output (or -1 after timeout).
double seconds_until_output(const Command& c, const std::string& needle, Clock::time_point since) {
  while (Clock::now() - since < std::chrono::seconds(20)) {
    if (c.output_so_far().find(needle) != std::string::npos) {
      return std::chrono::duration<double>(Clock::now() - since).count();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return -1;
}

void expect_nothing_left(const fs::path& out) {
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_TRUE(find_processes({out.string()}).empty()) << "orphan processes of the run remain";
}

void expect_readable_recording(const fs::path& out) {
  const auto file = out / "record.mcap";
  ASSERT_TRUE(fs::exists(file));
  mcap::Reader reader(file);
  uint64_t n = 0;
  reader.for_each_message([&](const mcap::Message&) { ++n; });
  EXPECT_GT(n, 400u);  // at least step 200 of the four participants' samples
  EXPECT_NO_THROW(parse_mcap(read_file(file)));
}

TEST(Faults, KilledParticipantIsNamedWithinTwoSeconds) {
  const auto out = fresh_dir();
  auto run = start_long_run(out, mark_step(out, 3));
  const pid_t pid = wait_running(*run, out, "p2");
  ASSERT_GT(pid, 0);
  const auto killed_at = Clock::now();
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  const double reported_after = seconds_until_output(*run, "participant 'p2'", killed_at);
  const auto r = run->wait(std::chrono::seconds(30));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  ASSERT_GE(reported_after, 0) << r.output;
  EXPECT_LT(reported_after, 2.0) << r.output;
  EXPECT_NE(r.output.find("killed by signal 9"), std::string::npos) << r.output;
  std::cout << "killed participant reported after " << reported_after << " s\n";
  expect_nothing_left(out);
  expect_readable_recording(out);
}

TEST(Faults, HungParticipantIsNamedByTheStepTimeout) {
  const auto out = fresh_dir();
  auto run = start_long_run(out, {"--set", "participants.1.args=[--subscribe, VehicleTruth, --publish, NavSolution, --hang-at, '300']"});
  const auto r = run->wait(std::chrono::seconds(60));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("participant 'p2' did not acknowledge step 300"), std::string::npos) << r.output;
  expect_nothing_left(out);
  expect_readable_recording(out);
}

TEST(Faults, ParticipantComputingPastTheStepTimeoutIsWaitedFor) {
  // 4 s of CPU at one step, against a 1.5 s step timeout: busy, not hung (common/dds/busy_watch.h).
  const auto out = fresh_dir();
  auto run = start_long_run(out, {"--set", "duration_s=30", "--set",
                                  "participants.1.args=[--subscribe, VehicleTruth, --publish, NavSolution, --busy-at, '100', "
                                  "--busy-s, '4']"});
  const auto r = run->wait(std::chrono::seconds(120));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("step 100: participant 'p2' still computing after"), std::string::npos) << r.output;
  expect_nothing_left(out);
  expect_readable_recording(out);
}

TEST(Faults, StoppedProcessIsNamedWithinTwoSeconds) {
  // SIGSTOP: the process is frozen, not dead: its liveliness or the step timeout gives it away.
  const auto out = fresh_dir();
  auto run = start_long_run(out, mark_step(out, 3));
  const pid_t pid = wait_running(*run, out, "p3");
  ASSERT_GT(pid, 0);
  const auto stopped_at = Clock::now();
  ASSERT_EQ(kill(pid, SIGSTOP), 0);
  // The frozen p3 may hold up p1 and p2 (their writers wait for its reader): the report names them all.
  const double reported_after = seconds_until_output(*run, "'p3'", stopped_at);
  kill(pid, SIGCONT);
  const auto r = run->wait(std::chrono::seconds(30));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  ASSERT_GE(reported_after, 0) << r.output;
  EXPECT_LT(reported_after, 2.0) << r.output;  // step timeout 1.5 s plus a poll
  std::cout << "stopped participant reported after " << reported_after << " s\n";
  expect_nothing_left(out);
}

TEST(Faults, FailingParticipantReportsWhy) {
  const auto out = fresh_dir();
  auto run = start_long_run(out, {"--set", "participants.2.args=[--subscribe, NavSolution, --publish, BathyPing, --fail-at, '40']"});
  const auto r = run->wait(std::chrono::seconds(60));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("'p3'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("asked to fail at step 40"), std::string::npos) << r.output;
  expect_nothing_left(out);
  expect_readable_recording(out);
}

TEST(Faults, CtrlCStopsEverythingCleanly) {
  const auto out = fresh_dir();
  auto run = start_long_run(out, mark_step(out, 3));
  ASSERT_GT(wait_running(*run, out, "p4"), 0);
  ASSERT_EQ(kill(run->pid(), SIGINT), 0);
  const auto r = run->wait(std::chrono::seconds(30));
  EXPECT_EQ(r.exit_code, 130) << r.output;
  EXPECT_NE(r.output.find("interrupted"), std::string::npos) << r.output;
  expect_nothing_left(out);
  expect_readable_recording(out);
  const auto c = parse_mcap(read_file(out / "record.mcap"));
  EXPECT_TRUE(c.has_footer) << "an interrupted run still closes its recording";
}

TEST(Faults, KilledCoordinatorLeavesNoOrphansAndARecoverableRecording) {
  const auto out = fresh_dir();
  auto run = start_long_run(out, mark_step(out, 0));
  ASSERT_GT(wait_running(*run, out, "p1"), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // let a few chunks reach the disk
  ASSERT_EQ(kill(run->pid(), SIGKILL), 0);
  run->wait(std::chrono::seconds(10));
  const auto deadline = Clock::now() + std::chrono::seconds(5);
  while (!find_processes({out.string()}).empty() && Clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  EXPECT_TRUE(find_processes({out.string()}).empty()) << "participants outlived their coordinator";
  mcap::Reader reader(out / "record.mcap");
  EXPECT_TRUE(reader.recovered());
  uint64_t n = 0;
  reader.for_each_message([&](const mcap::Message&) { ++n; });
  EXPECT_GT(n, 0u) << "complete chunks must survive the coordinator's death";
}

}  // namespace
}  // namespace terrlab::testing

/// terrlab run with four test participant processes over real DDS: long runs, determinism across runs and
/// transports, the recording read back by an independent parser, and scenario errors.
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "tests/integration/command.h"
#include "tests/integration/mcap_check.h"

namespace terrlab::testing {
namespace {

namespace fs = std::filesystem;

CommandResult run_four(const fs::path& out, std::vector<std::string> extra = {}) {
  std::vector<std::string> argv = {bin("terrlab"), "run", scenario("four_participants.yaml"), "--out", out.string()};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return run(argv);
}

TEST(LockstepRun, TenThousandStepsWithFourParticipants) {
  const auto out = fresh_dir();
  const auto r = run_four(out, {"--set", "duration_s=1000", "--set", "participants.0.args=[--publish, VehicleTruth]"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto content = parse_mcap(read_file(out / "record.mcap"));
  auto n = content.count_by_topic();
  EXPECT_EQ(n["ClockStep"], 10001u + 1u);  // steps 0..10000 and STOP
  EXPECT_EQ(n["ClockAck"], 4u * 10001u);
  EXPECT_EQ(n["VehicleTruth"], 10001u);
  EXPECT_EQ(n["NavSolution"], 10001u);
  EXPECT_EQ(n["BathyPing"], 10001u);
  const std::string metrics = read_file(out / "metrics.json");
  EXPECT_NE(metrics.find("\"steps\": 10001"), std::string::npos) << metrics;
  std::cout << "10001 steps with 4 participants in " << r.wall_s << " s\n";
}

TEST(LockstepRun, TwoRunsGiveIdenticalBytes) {
  const auto a = fresh_dir("a");
  const auto b = fresh_dir("b");
  ASSERT_EQ(run_four(a).exit_code, 0);
  ASSERT_EQ(run_four(b).exit_code, 0);
  const std::string ra = read_file(a / "record.mcap");
  ASSERT_GT(ra.size(), 1000u);
  EXPECT_TRUE(ra == read_file(b / "record.mcap")) << "record.mcap differs between two runs of the same scenario";
  EXPECT_EQ(read_file(a / "scenario.yaml"), read_file(b / "scenario.yaml"));
}

// --profile: the per-step breakdown in the run folder, and the recording unchanged by it.
TEST(LockstepRun, ProfileBreaksDownEveryProcessAndTopic) {
  const auto plain = fresh_dir("plain");
  const auto out = fresh_dir("profiled");
  ASSERT_EQ(run_four(plain).exit_code, 0);
  const auto r = run_four(out, {"--profile"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(read_file(out / "record.mcap") == read_file(plain / "record.mcap"));
  EXPECT_FALSE(fs::exists(plain / "profile.json"));
  const auto p = nlohmann::json::parse(read_file(out / "profile.json"));
  EXPECT_EQ(p["run"]["steps"], 101);
  for (const char* name : {"terrlab", "p1", "p2", "p3", "p4"}) {
    ASSERT_TRUE(p["processes"].contains(name)) << p["processes"].dump(2);
    EXPECT_GT(p["processes"][name]["cpu_s"].get<double>(), 0) << name;
    EXPECT_GE(p["processes"][name]["other_threads"]["threads"].get<int>(), 1) << name;  // Fast DDS's threads
  }
  // p1 publishes 10 VehicleTruth a step, read by p2, p3, p4 and the recorder.
  EXPECT_EQ(p["topics"]["VehicleTruth"]["samples"], 1010);
  EXPECT_EQ(p["topics"]["VehicleTruth"]["readers"], 4);
  EXPECT_GT(p["topics"]["VehicleTruth"]["bytes"].get<double>(), 1010 * 100);
  EXPECT_EQ(p["topics"]["ClockAck"]["samples"], 4 * 101);
  for (const char* name : {"p1", "p2", "p3", "p4"}) {
    ASSERT_TRUE(p["phases"].contains(name)) << p["phases"].dump(2);
    EXPECT_EQ(p["phases"][name]["step"]["count"], 101) << name;
  }
  EXPECT_TRUE(p["phases"]["terrlab"].contains("recorder_serialize"));
  EXPECT_NE(read_file(out / "profile.md").find("| VehicleTruth | 10.00 |"), std::string::npos) << read_file(out / "profile.md");
}

TEST(LockstepRun, UdpOnlyGivesTheSamePayloadsAsDefaultTransports) {
  const auto shm = fresh_dir("shm");
  const auto udp = fresh_dir("udp");
  ASSERT_EQ(run_four(shm, {"--transport", "shm"}).exit_code, 0);
  ASSERT_EQ(run_four(udp, {"--transport", "udp"}).exit_code, 0);
  const auto cs = parse_mcap(read_file(shm / "record.mcap"));
  const auto cu = parse_mcap(read_file(udp / "record.mcap"));
  for (const char* topic : {"VehicleTruth", "NavSolution", "BathyPing", "ClockStep", "ClockAck", "ParticipantStatus"}) {
    EXPECT_EQ(cs.payloads(topic), cu.payloads(topic)) << topic;
  }
  EXPECT_TRUE(read_file(shm / "record.mcap") == read_file(udp / "record.mcap"));
}

TEST(LockstepRun, ARecordedDifferentSeedChangesOnlyTheConfig) {
  // The seed is in the recorded ScenarioConfig; a different --seed must show there (and the run must differ).
  const auto a = fresh_dir("a");
  const auto b = fresh_dir("b");
  ASSERT_EQ(run_four(a, {"--seed", "1"}).exit_code, 0);
  ASSERT_EQ(run_four(b, {"--seed", "2"}).exit_code, 0);
  EXPECT_NE(parse_mcap(read_file(a / "record.mcap")).payloads("ScenarioConfig"),
            parse_mcap(read_file(b / "record.mcap")).payloads("ScenarioConfig"));
}

TEST(RecordFormat, IndependentReaderFindsEverySampleSent) {
  const auto out = fresh_dir();
  ASSERT_EQ(run_four(out).exit_code, 0);
  const auto c = parse_mcap(read_file(out / "record.mcap"));
  EXPECT_TRUE(c.has_footer);
  EXPECT_TRUE(c.has_summary);
  // One channel per topic of the contract, CDR payloads, IDL text as omgidl schema.
  ASSERT_EQ(c.channels.size(), 10u);
  for (const auto& [id, ch] : c.channels) {
    EXPECT_EQ(ch.encoding, "cdr") << ch.topic;
    const auto& schema = c.schemas.at(ch.schema_id);
    EXPECT_EQ(schema.encoding, "omgidl");
    EXPECT_EQ(schema.name, "terrlab::msg::" + ch.topic);
    EXPECT_NE(schema.data.find("struct " + ch.topic), std::string::npos) << schema.data;
    EXPECT_NE(schema.data.find("struct Header"), std::string::npos);
    EXPECT_EQ(schema.data.find("#include"), std::string::npos);
  }
  // Counts equal to what the participants sent: p1 10 truths a step, p2 and p3 one sample a step, 101 steps.
  auto n = c.count_by_topic();
  EXPECT_EQ(n["VehicleTruth"], 1010u);
  EXPECT_EQ(n["NavSolution"], 101u);
  EXPECT_EQ(n["BathyPing"], 101u);
  EXPECT_EQ(n["ClockStep"], 102u);
  EXPECT_EQ(n["ClockAck"], 404u);
  EXPECT_EQ(n["ScenarioConfig"], 1u);
  EXPECT_EQ(n["ParticipantStatus"], 8u);  // RUNNING and FINISHED of each
  // Log time is sim time: non-decreasing, last data sample at 10 s.
  uint64_t last = 0;
  for (const auto& m : c.messages) {
    EXPECT_GE(m.log_time, last);
    last = m.log_time;
  }
  EXPECT_EQ(last, 10'100'000'000u);  // the STOP tick, one step after the end
  // CDR payloads start with the encapsulation header (little-endian CDR: 00 01).
  for (const auto& m : c.messages) {
    ASSERT_GE(m.payload.size(), 4u);
    EXPECT_EQ(m.payload[0], '\0');
    EXPECT_EQ(m.payload[1], '\1');
  }
}

struct BadScenario {
  std::string yaml;
  std::vector<std::string> sets;
  std::string expected;  ///< substring of the one error line
};

class ScenarioErrors : public ::testing::TestWithParam<BadScenario> {};

TEST_P(ScenarioErrors, OneLineNamingKeyAndPlaceExitTwo) {
  const auto dir = fresh_dir();
  const auto file = dir / "bad.yaml";
  std::ofstream(file) << GetParam().yaml;
  std::vector<std::string> argv = {bin("terrlab"), "run", file.string(), "--out", (dir / "out").string()};
  for (const auto& s : GetParam().sets) {
    argv.push_back("--set");
    argv.push_back(s);
  }
  const auto r = run(argv);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(GetParam().expected), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ScenarioErrors,
    ::testing::Values(
        BadScenario{"name: x\nduration_s: 10\nstep_sz: 0.1\n", {}, "bad.yaml:3: key 'step_sz': unknown key"},
        BadScenario{"name: x\nduration_s: ten\n", {}, "bad.yaml:2: key 'duration_s': expected a number, got 'ten'"},
        BadScenario{"name: x\nduration_s: -5\n", {}, "bad.yaml:2: key 'duration_s': must be > 0"},
        BadScenario{"name: x\nduration_s: 1.05\nstep_s: 0.1\n", {}, "key 'duration_s': must be a whole number of steps"},
        BadScenario{"duration_s: 10\n", {}, "key 'name': missing required key"},
        BadScenario{"name: x\nparticipants:\n  - {name: a, executable: test_participant, colour: red}\n", {},
                    "bad.yaml:3: key 'participants.0.colour': unknown key"},
        BadScenario{"name: x\nparticipants:\n  - {name: a, executable: e}\n  - {name: a, executable: e}\n", {},
                    "bad.yaml:4: key 'participants.1.name': participant 'a' is defined twice"},
        BadScenario{"name: x\n", {"step_s=fast"}, "--set step_s=fast: key 'step_s': expected a number"},
        BadScenario{"name: x\nparticipants: []\n", {"participants.3.name=b"}, "participants.3"},
        BadScenario{"name: x\nrun: {step_timeout_s: 0}\n", {}, "bad.yaml:2: key 'run.step_timeout_s': must be in"}));

TEST(ScenarioErrorsMisc, TwoFeedbackEstimatorsCannotBothAidTheIns) {
  // Each would replace the INS's position by its own posterior (docs/CLOSED_LOOP.md).
  const auto dir = fresh_dir();
  const auto r = run({bin("terrlab"), "run", std::string(TERRLAB_SOURCE_DIR) + "/scenarios/default.yaml", "--out",
                      (dir / "out").string(), "--set", "ins.aiding=[pmf, pf]"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("key 'ins.aiding': estimators 'pmf' and 'pf' both use aiding.fix: feedback"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir / "out" / "record.mcap")) << "refused before anything started";
}

TEST(ScenarioErrorsMisc, MissingFileAndMissingExecutable) {
  auto r = run({bin("terrlab"), "run", "/nonexistent/scenario.yaml"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("/nonexistent/scenario.yaml"), std::string::npos) << r.output;

  const auto dir = fresh_dir();
  std::ofstream(dir / "s.yaml") << "name: x\nduration_s: 1\nparticipants:\n  - {name: ghost, executable: no_such_node}\n";
  r = run({bin("terrlab"), "run", (dir / "s.yaml").string(), "--out", (dir / "out").string()});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("participant 'ghost': cannot execute"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace terrlab::testing

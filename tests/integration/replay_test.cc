/// terrlab replay: a recording republished in lockstep (stamps, sources and seqs preserved) drives a
/// participant to exactly the outputs it produced in the live run: the recorded truth stands in for the
/// simulated vehicle, as a recording stands in for a real sensor.
#include <gtest/gtest.h>

#include <fstream>

#include "tests/integration/command.h"
#include "tests/integration/mcap_check.h"

namespace terrlab::testing {
namespace {

TEST(Replay, RecordedTruthReproducesTheConsumersOutput) {
  const auto live = fresh_dir("live");
  const auto replayed = fresh_dir("replayed");
  auto r = run({bin("terrlab"), "run", scenario("replay_source.yaml"), "--out", live.string()});
  ASSERT_EQ(r.exit_code, 0) << r.output;

  // Domain 231 is outside the range runs claim automatically (10..229).
  Command replay({bin("terrlab"), "replay", (live / "record.mcap").string(), "--topics", "VehicleTruth", "--expect", "p2",
                  "--out", replayed.string(), "--domain", "231"});
  Command p2({bin("test_participant"), "--name", "p2", "--domain", "231", "--subscribe", "VehicleTruth", "--publish",
              "NavSolution"});
  const auto rr = replay.wait(std::chrono::seconds(60));
  const auto r2 = p2.wait(std::chrono::seconds(30));
  ASSERT_EQ(rr.exit_code, 0) << rr.output;
  ASSERT_EQ(r2.exit_code, 0) << r2.output;

  const auto a = parse_mcap(read_file(live / "record.mcap"));
  const auto b = parse_mcap(read_file(replayed / "record.mcap"));
  ASSERT_EQ(a.payloads("VehicleTruth").size(), 510u);
  EXPECT_EQ(a.payloads("VehicleTruth"), b.payloads("VehicleTruth"));
  ASSERT_EQ(b.payloads("NavSolution").size(), 51u);
  EXPECT_EQ(a.payloads("NavSolution"), b.payloads("NavSolution"));
  EXPECT_EQ(a.payloads("ClockStep").size(), b.payloads("ClockStep").size());
}

TEST(Replay, BadFilesAreRefused) {
  const auto dir = fresh_dir();
  {
    std::ofstream(dir / "not.mcap") << "this is not an mcap file";
  }
  auto r = run({bin("terrlab"), "replay", (dir / "not.mcap").string()});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("not.mcap"), std::string::npos) << r.output;
  r = run({bin("terrlab"), "replay", (dir / "missing.mcap").string()});
  EXPECT_EQ(r.exit_code, 2) << r.output;
}

}  // namespace
}  // namespace terrlab::testing

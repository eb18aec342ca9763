/// Bad samples from the wire (NaN, infinity, out-of-range enum, beam count over the bound) are refused and
/// counted by every reader, never crash a process, and the run completes.
#include <gtest/gtest.h>

#include "tests/integration/command.h"
#include "tests/integration/mcap_check.h"

namespace terrlab::testing {
namespace {

TEST(BadSamples, AreRejectedCountedAndTheRunGoesOn) {
  const auto out = fresh_dir();
  const auto r = run({bin("terrlab"), "run", scenario("bad_samples.yaml"), "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // 50 steps, every 5th corrupt: 10 corrupt steps, each with one bad VehicleTruth and one bad BathyPing.
  const auto c = parse_mcap(read_file(out / "record.mcap"));
  auto n = c.count_by_topic();
  EXPECT_EQ(n["VehicleTruth"], 51u - 10u);
  EXPECT_EQ(n["BathyPing"], 51u - 10u);
  EXPECT_EQ(n["NavSolution"], 51u);
  const std::string metrics = read_file(out / "metrics.json");
  EXPECT_NE(metrics.find("\"rejected_samples\": 20"), std::string::npos) << metrics;
  // The consumer says so in its log and its acks; it kept running to the end.
  const std::string log = read_file(out / "logs" / "consumer.log");
  EXPECT_NE(log.find("rejected VehicleTruth sample #1 from 'rogue': depth_m is nan"), std::string::npos) << log;
  EXPECT_NE(log.find("has out-of-range value 7"), std::string::npos) << log;
  EXPECT_NE(log.find("beam count 5000 over the bound 4096"), std::string::npos) << log;
  EXPECT_NE(log.find("is inf"), std::string::npos) << log;
  EXPECT_NE(log.find("finished"), std::string::npos) << log;
}

}  // namespace
}  // namespace terrlab::testing

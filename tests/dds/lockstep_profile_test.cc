#include "common/dds/lockstep_profile.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include <nlohmann/json.hpp>

namespace terrlab::dds {
namespace {

TEST(LockstepProfile, WritesThePhasesAsJsonThatHoldsAnyName) {
  PhaseTimer step, odd;
  step.add(std::chrono::milliseconds(1500));
  step.add(std::chrono::milliseconds(500));
  odd.add(std::chrono::microseconds(250));
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("terrlab_lockstep_profile_" + std::to_string(getpid()) + ".json");
  write_phase_profile(file, {{"step", &step}, {"quote\" back\\slash", &odd}}, 0.125);
  std::ifstream in(file);
  const nlohmann::json j = nlohmann::json::parse(in);
  std::filesystem::remove(file);
  EXPECT_DOUBLE_EQ(j.at("main_thread_cpu_s").get<double>(), 0.125);
  ASSERT_EQ(j.at("phases").size(), 2U);
  EXPECT_DOUBLE_EQ(j["phases"]["step"]["s"].get<double>(), 2.0);
  EXPECT_EQ(j["phases"]["step"]["count"], 2);
  EXPECT_DOUBLE_EQ(j["phases"]["quote\" back\\slash"]["s"].get<double>(), 250e-6);
  EXPECT_EQ(j["phases"]["quote\" back\\slash"]["count"], 1);
}

}  // namespace
}  // namespace terrlab::dds

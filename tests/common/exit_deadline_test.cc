/// A process whose last act hangs leaves after the deadline with its own status, saying so, its stacks shown.
#include "common/core/exit_deadline.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

namespace terrlab::core {
namespace {

[[noreturn]] void hang_after_arming() {
  arm_exit_deadline("vehicle_test", 0.2, kExitTeardownAbandoned);
  std::this_thread::sleep_for(std::chrono::seconds(60));  // a teardown that does not return
  std::_Exit(0);
}

TEST(ExitDeadlineDeathTest, HungTeardownEndsWithItsStatusAndSaysWhy) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(hang_after_arming(), ::testing::ExitedWithCode(kExitTeardownAbandoned),
              "vehicle_test: still running 0.2 s after its last output \\(its DDS teardown has not returned\\)");
}

TEST(ExitDeadlineDeathTest, ProcessThatExitsInTimeKeepsItsStatus) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        arm_exit_deadline("sensor_test", 5.0, kExitTeardownAbandoned);
        std::exit(0);
      },
      ::testing::ExitedWithCode(0), "");
}

}  // namespace
}  // namespace terrlab::core

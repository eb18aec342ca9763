// When the runner starts a secured run's participants again: the two Fast DDS 2.9.1 faults, and nothing else.
#include "scenarios/runner/secured_discovery.h"

#include <gtest/gtest.h>

namespace terrlab::runner {
namespace {

// The failure of a CI run (SecurityScenario.NoPlaintextOnTheWire), shortened to its first frames.
const std::string kCrashInSecurityPlugin =
    "participant 'p2' (pid 14004) killed by signal 11 (Segmentation fault) at step 0; see .../logs/p2.log; it ends:\n"
    "  /lib/x86_64-linux-gnu/libc.so.6(+0x3c050)[0x7f1be525a050]\n"
    "  /lib/x86_64-linux-gnu/libstdc++.so.6(_ZNKSt7__cxx1112basic_stringIcSt11char_traitsIcESaIcEE7compareEPKc+0x14)\n"
    "  /lib/x86_64-linux-gnu/libfastrtps.so.2.9(_ZN8eprosima8fastrtps4rtps8security20AESGCMGMAC_Transform13lookup_"
    "readerERNS2_10HandleImplINS2_20ParticipantKeyHandleENS2_21AESGCMGMAC_KeyFactoryEEEPPNS2_6HandleESt5arrayIhLm4EE+0xcd)\n";
const std::string kStall = "participants not ready after 30 s: 'p1' has matched 3 of 4 readers of VehicleTruth";

TEST(SecuredDiscovery, BothFastDdsFaultsBeforeAnyStepAreRetried) {
  EXPECT_TRUE(secured_discovery_failed({true, true, 0, kCrashInSecurityPlugin}));
  EXPECT_TRUE(secured_discovery_failed({true, true, 0, kStall}));
}

TEST(SecuredDiscovery, NothingElseIs) {
  // Not secured, or something has run, or the run did not fail as a run.
  EXPECT_FALSE(secured_discovery_failed({false, true, 0, kStall}));
  EXPECT_FALSE(secured_discovery_failed({false, true, 0, kCrashInSecurityPlugin}));
  EXPECT_FALSE(secured_discovery_failed({true, true, 1, kStall}));
  EXPECT_FALSE(secured_discovery_failed({true, false, 0, kStall}));
  // A crash of our own code while starting, and an abort, are reported as they are.
  EXPECT_FALSE(secured_discovery_failed(
      {true, true, 0, "participant 'sensor_sim' (pid 7) killed by signal 11 (Segmentation fault) at step 0; it ends:\n"
                      "  bin/sensor_sim(_ZN7terrlab6sensor10BeamTracer5traceEv+0x21)\n"}));
  EXPECT_FALSE(secured_discovery_failed(
      {true, true, 0, "participant 'p2' (pid 9) killed by signal 6 (Aborted) at step 0; it ends:\n  test_participant\n"}));
  // A participant refused by access control fails at once, naming itself: no retry.
  EXPECT_FALSE(secured_discovery_failed({true, true, 0, "participant 'p3' failed: cannot create writer of BathyPing"}));
}

}  // namespace
}  // namespace terrlab::runner

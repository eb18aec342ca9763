# A truth publisher and a consumer; the consumer's output depends on every truth sample it consumed.
name: replay_source
seed: 11
duration_s: 5
step_s: 0.1
output: {report: false}   # reports are tested on their own
participants:
  - {name: p1, executable: test_participant, args: [--publish, VehicleTruth, --samples-per-step, "10"]}
  - {name: p2, executable: test_participant, args: [--subscribe, VehicleTruth, --publish, NavSolution]}

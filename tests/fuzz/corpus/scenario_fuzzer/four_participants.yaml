# Four test participants in a chain: truth -> nav -> ping, with a fourth consuming everything.
name: four_participants
seed: 7
duration_s: 10
step_s: 0.1
output: {report: false}   # reports are tested on their own
participants:
  - {name: p1, executable: test_participant, role: test, args: [--publish, VehicleTruth, --samples-per-step, "10"]}
  - {name: p2, executable: test_participant, role: test, args: [--subscribe, VehicleTruth, --publish, NavSolution]}
  - {name: p3, executable: test_participant, role: test, args: [--subscribe, "VehicleTruth,NavSolution", --publish, BathyPing, --beams, "64"]}
  - {name: p4, executable: test_participant, role: test, args: [--subscribe, "VehicleTruth,NavSolution,BathyPing"]}

# A participant whose samples turn invalid every few steps (NaN, inf, out-of-range enum, too many beams):
# consumers and the recorder must refuse and count them, and the run must go on.
name: bad_samples
seed: 3
duration_s: 5
step_s: 0.1
output: {report: false}   # reports are tested on their own
participants:
  - {name: rogue, executable: test_participant, args: [--publish, "VehicleTruth,BathyPing", --corrupt-every, "5", --beams, "8"]}
  - {name: consumer, executable: test_participant, args: [--subscribe, "VehicleTruth,BathyPing", --publish, NavSolution]}

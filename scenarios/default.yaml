# The default scenario (./terrlab run). It grows as the components land and ends as the full closed loop
# of DESIGN.md: REMUS-class vehicle on a lawnmower over synthetic rough terrain, strapdown INS with DVL,
# multibeam, PMF aiding the INS, PF and TERCOM as observers.
#
# Today it runs the backbone: the coordinator drives the lockstep clock for 15 minutes of simulated time
# and records every sample into record.mcap; participants join through `participants:` (see the README).
name: default
seed: 1
duration_s: 900
step_s: 0.1
run:
  ready_timeout_s: 30
  step_timeout_s: 1.5
participants: []

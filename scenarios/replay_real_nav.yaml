# Navigation and pings from a recording instead of simulation: the NavSolution, BathyPing and SensorInfo
# samples of record.mcap are fed into the run in lockstep, with their stamps, in place of ins_bridge and
# the sensors (as a vehicle's real navigation system and sonars would be), and only the estimators run
# live, on the DTM of the terrain section. VehicleTruth is replayed too when the recording has it, for
# the evaluation (a real mission's post-processed navigation would take its place).
# The recording named below is what `./terrlab run scenarios/monterey_dvl.yaml` (run from the repository
# root) leaves in runs/monterey_dvl-1/; point replay.recording at any recording with these topics, e.g.
#   ./terrlab run scenarios/monterey_dvl.yaml --set ins.aiding=[] --out runs/monterey_open
#   ./terrlab run scenarios/replay_real_nav.yaml --set replay.recording=../runs/monterey_open/record.mcap
# A navigation system's CSV export can be fed the same way through ins_bridge's CSV bridge (ins model
# external) instead of replaying NavSolution.
name: replay_real_nav
seed: 1
duration_s: 1200
step_s: 0.1
replay:
  recording: ../runs/monterey_dvl-1/record.mcap
  topics: [VehicleTruth, NavSolution, BathyPing, SensorInfo]
terrain:
  truth:
    source: file
    path: ../../shared/data/monterey/MontereyBay.R_*.epsg3857.tif
    spacing_m: 5
  dtm: {from: truth, spacing_m: 10, node_std_m: 1.0, interpolation: bilinear}
sensors:
  - {name: dvl, type: dvl, source: replay}
navigation:
  - {name: pmf, algorithm: pmf2d, sensors: [dvl], prior: {std_m: 50, from_nav: true},
     grid: {half_width_m: 200, cells: 201},
     decimation: {min_interval_s: 2, min_spacing_m: 10}, drift: {from_nav: true}}
  - {name: pmf_adaptive, algorithm: pmf2d_adaptive, sensors: [dvl], prior: {std_m: 50, from_nav: true},
     decimation: {min_interval_s: 2, min_spacing_m: 10}}
  - {name: pf, algorithm: pf2d, sensors: [dvl], prior: {std_m: 50, from_nav: true},
     particles: {count: 5000}, decimation: {min_interval_s: 2, min_spacing_m: 10}}

# sensor_sim started by the runner from the scenario's own terrain: and sensors: sections, over the real
# Monterey Canyon head tiles (../shared/data, read in place), with a straight-line test truth at 5 m depth.
name: sensor_sim_monterey
seed: 3
duration_s: 2
step_s: 0.1
terrain:
  truth: {source: file, path: ["../../../../shared/data/monterey/*.tif"]}
  dtm: {from: truth, spacing_m: 4, node_std_m: 0, interpolation: bilinear}
sensors:
  - {name: alt, type: altimeter, rate_hz: 5, error: {range_std_pct: 0, angle_std_pct: 0}}
  - {name: mbes, type: multibeam, rate_hz: 2, beam_count: 64, swath_deg: 90, error: {range_std_pct: 0.2, angle_std_pct: 5}}
participants:
  - name: truth
    executable: sensor_test_truth
    args: [--lat-deg, "36.80", --lon-deg, "-121.815", --depth-m, "5", --heading-deg, "45", --speed-mps, "2", --rate-hz, "50"]

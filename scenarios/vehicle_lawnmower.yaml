# The vehicle alone: a REMUS 100 flies a lawnmower survey at 20 m altitude over synthetic rough terrain,
# steering on truth (no INS in this scenario), in a light current. The runner starts vehicle_sim for the
# vehicle: section; vehicle_sim logs the cross-track statistics of the true track against the pattern
# (logs/vehicle_sim.log) and writes them to <out>/config/vehicle_sim.metrics.json.
#   ./terrlab run scenarios/vehicle_lawnmower.yaml
name: vehicle_lawnmower
seed: 1
duration_s: 960
step_s: 0.1
terrain:
  truth:
    source: synthetic
    origin: {lat_deg: 59.5, lon_deg: 10.5}
    synthetic:
      size_north_m: 2000
      size_east_m: 2000
      spacing_m: 5
      base_depth_m: 90
      fractal: {amplitude_m: 8, roughness: 0.55, wavelength_m: 400}
vehicle:
  model: remus100
  start: {north_m: -300, east_m: -300, depth_m: 60, heading_deg: 0, speed_mps: 1.5}
  guidance:
    steer_on: truth
    altitude_m: 20
    speed_mps: 1.5
    lawnmower: {north_m: -300, east_m: -300, heading_deg: 0, leg_length_m: 300, spacing_m: 60, legs: 4, turn: starboard}
    lookahead_m: 10
    integral_gain: 0.1
  current: {north_mps: 0.05, east_mps: 0.15}
  dynamics: {rate_hz: 100}

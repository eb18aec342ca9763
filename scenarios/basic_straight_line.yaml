# TerrLab's basic simulator (paper section IV): an existing DTM is the true terrain (the Monterey Canyon
# head, ../shared/data/monterey), the vehicle runs a straight line at constant depth steering on truth,
# the navigation is the truth dead-reckoned with fixed heading, surge (scale) and depth biases (ins model
# `bias`, open loop), and the filters' DTM is the truth's own nodes plus Gaussian white noise. DVL and
# multibeam are simulated by ray tracing; PMF, PF and TERCOM all observe.
name: basic_straight_line
seed: 1
duration_s: 900
step_s: 0.1
terrain:
  truth:
    source: file
    path: ../../shared/data/monterey/MontereyBay.R_*.epsg3857.tif
    spacing_m: 10
  dtm: {from: truth, spacing_m: 10, node_std_m: 0.5, interpolation: bilinear}
vehicle:
  model: remus100
  start: {north_m: -300, east_m: -700, depth_m: 8, heading_deg: 80, speed_mps: 1.5}
  guidance:
    steer_on: truth
    depth_m: 8
    speed_mps: 1.5
    waypoints: [{north_m: -60, east_m: 650}]
ins:
  model: bias
  aiding: []
  rate_hz: 10
  bias: {heading_bias_deg: 1.0, surge_scale: 0.01, depth_bias_m: 0.3, random_walk_m_per_sqrt_s: 0.01,
         heading_std_deg: 1.5, surge_scale_std: 0.015, depth_std_m: 0.5, initial_std_m: 20}
sensors:
  - {name: dvl, type: dvl, rate_hz: 2, geometry: range_b, beam_angle_deg: 25, beam_width_deg: 4, rays_per_beam: 4,
     max_range_m: 250, error: {model: generic, range_std_pct: 0.5, angle_std_pct: 5}}
  - {name: mbes, type: multibeam, rate_hz: 1, geometry: range_b, beam_count: 64, swath_deg: 120, beam_width_deg: 1.5,
     rays_per_beam: 4, max_range_m: 400, error: {model: generic, range_std_pct: 0.2, angle_std_pct: 5}}
navigation:
  - {name: pmf, algorithm: pmf2d, sensors: [dvl, mbes], prior: {std_m: 30, from_nav: true},
     grid: {half_width_m: 150, cells: 151},
     decimation: {min_interval_s: 2, min_spacing_m: 20}}
  - {name: pf, algorithm: pf2d, sensors: [dvl, mbes], prior: {std_m: 30, from_nav: true},
     particles: {count: 5000}, decimation: {min_interval_s: 2, min_spacing_m: 20}}
  # TERCOM as in default.yaml (issue 15: window on the navigation, 90 m batches, footprints 7 m apart,
  # no extra noise: the beam model); the window and batch tuned there, not here.
  - {name: tercom, algorithm: tercom, sensors: [mbes], prior: {std_m: 30, from_nav: true},
     grid: {half_width_m: 150, cells: 101}, batch_distance_m: 90, decimation: {min_spacing_m: 7}}

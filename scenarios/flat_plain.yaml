# A hard case: a flat, featureless plain (0.3 m of fractal relief on a 100 m deep seabed). Terrain
# navigation cannot fix a position here; an honest estimator keeps its covariance about as large as the
# prior and the drift make it (metrics: nees_over_999_pct near 0.1, no divergence_events), a dishonest
# one makes false fixes.
# Same vehicle, INS, sensors and estimators as the default scenario.
name: flat_plain
seed: 1
duration_s: 600
step_s: 0.1
terrain:
  truth:
    source: synthetic
    origin: {lat_deg: 59.5, lon_deg: 10.5}
    synthetic:
      size_north_m: 3000
      size_east_m: 3000
      spacing_m: 5
      base_depth_m: 100
      fractal: {amplitude_m: 0.3, roughness: 0.6, wavelength_m: 400}
  dtm: {from: truth, spacing_m: 10, node_std_m: 0.5, interpolation: bilinear}
vehicle:
  model: remus100
  start: {north_m: -500, east_m: -500, depth_m: 70, heading_deg: 0, speed_mps: 1.5}
  guidance:
    steer_on: nav
    altitude_m: 20
    speed_mps: 1.5
    lawnmower: {north_m: -500, east_m: -500, heading_deg: 0, leg_length_m: 400, spacing_m: 100, legs: 3, turn: starboard}
ins:
  model: strapdown
  aiding: [pmf]
  rate_hz: 10
  imu: {grade: tactical}
  initial: {horizontal_std_m: 50}
  dvl: {enabled: true, rate_hz: 5}
sensors:
  - {name: dvl, type: dvl, rate_hz: 2, geometry: range_b, beam_angle_deg: 25, beam_width_deg: 4, rays_per_beam: 4,
     max_range_m: 200, error: {model: generic, range_std_pct: 0.5, angle_std_pct: 5}}
  - {name: mbes, type: multibeam, rate_hz: 1, geometry: range_b, beam_count: 64, swath_deg: 120, beam_width_deg: 1.5,
     rays_per_beam: 4, max_range_m: 300, error: {model: generic, range_std_pct: 0.2, angle_std_pct: 5}}
navigation:
  # Open (issue 15 part 8): 1 m of extra noise stays here. On this featureless seabed the multibeam's
  # beams, used since decimation is per sensor, fit the DTM's node noise: with the sensor beam model alone
  # the PMF and PF had 13 % and 8 % of their epochs over 13.8 (false fixes). The cure is tempering or
  # a terrain prior that knows the DTM's noise from its relief, not this number.
  - {name: pmf, algorithm: pmf2d, sensors: [dvl, mbes], prior: {std_m: 50, from_nav: true}, measurement: {extra_std_m: 1},
     grid: {half_width_m: 200, cells: 201},
     decimation: {min_interval_s: 2, min_spacing_m: 20}, drift: {from_nav: true}}
  - {name: pf, algorithm: pf2d, sensors: [dvl, mbes], prior: {std_m: 50, from_nav: true}, measurement: {extra_std_m: 1},
     particles: {count: 5000}, decimation: {min_interval_s: 2, min_spacing_m: 20}}
  # TERCOM as in default.yaml (issue 15: window on the navigation, 90 m batches, footprints 7 m apart,
  # no extra noise: the beam model); the window and batch measured there, not here.
  - {name: tercom, algorithm: tercom, sensors: [mbes], prior: {std_m: 50, from_nav: true}, measurement: {extra_std_m: 1},
     grid: {half_width_m: 200, cells: 101}, batch_distance_m: 90, decimation: {min_spacing_m: 7}}

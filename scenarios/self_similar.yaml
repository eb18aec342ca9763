# A hard case: self-similar terrain. Parallel ridges 5 m high every 80 m cover the whole area; with
# azimuth_deg 0 the depth varies along north, so the crests run east-west. The legs run east-west, along
# the crests: the beams of a ping span a few metres north, which pins north only modulo 80 m, and nothing
# tells east. An honest estimator reports the ambiguity as a large (multimodal) covariance instead of
# picking one ridge (metrics: nees_over_999_pct, divergence_events); the PCRB, a local bound, sees the
# north slope but not the 80 m ambiguity. Same vehicle, INS, sensors and estimators as the default scenario.
name: self_similar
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
      fractal: {amplitude_m: 0.2, roughness: 0.6, wavelength_m: 400}
      parallel_ridges:
        - {region: {north_min_m: -1500, north_max_m: 1500, east_min_m: -1500, east_max_m: 1500},
           depth_m: 100, amplitude_m: 5, wavelength_m: 80, azimuth_deg: 0, taper_m: 0}
  dtm: {from: truth, spacing_m: 10, node_std_m: 0.5, interpolation: bilinear}
vehicle:
  model: remus100
  start: {north_m: -500, east_m: -500, depth_m: 70, heading_deg: 90, speed_mps: 1.5}
  guidance:
    steer_on: nav
    altitude_m: 20
    speed_mps: 1.5
    lawnmower: {north_m: -500, east_m: -500, heading_deg: 90, leg_length_m: 400, spacing_m: 100, legs: 3, turn: port}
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
  # the PMF and PF had 40 % and 42 % of their epochs over 13.8 (false fixes). The cure is tempering or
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

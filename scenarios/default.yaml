# The default scenario (./terrlab run): the full closed loop of DESIGN.md. Synthetic rough terrain, REMUS-class vehicle on a lawnmower at 20 m altitude, strapdown INS with DVL
# aiding starting with a 50 m (1 sigma) horizontal error as after a long transit, DVL and multibeam
# simulated, PMF 2D aiding the INS, PF 2D and TERCOM as observers; 15 minutes of simulated time.
name: default
seed: 1
duration_s: 900
step_s: 0.1
terrain:
  truth:
    source: synthetic
    origin: {lat_deg: 59.5, lon_deg: 10.5}
    synthetic:
      size_north_m: 3000
      size_east_m: 3000
      spacing_m: 5
      base_depth_m: 150
      fractal: {amplitude_m: 12, roughness: 0.6, wavelength_m: 400}
      seamounts: [{north_m: 300, east_m: -200, height_m: 40, radius_m: 300}]
  dtm: {from: truth, spacing_m: 10, node_std_m: 0.5, interpolation: bilinear}
vehicle:
  model: remus100
  start: {north_m: -500, east_m: -500, depth_m: 120, heading_deg: 0, speed_mps: 1.5}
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
  # The beams' measurement model (measurement.model: sensor, terrain_nav/beam_model.h) knows the cones'
  # closest-return bias, the footprint's error through the slope, the 10 m DTM's representation error,
  # the ping-common depth/attitude errors and the DTM nodes beams share: no hand-set extra noise. The INS
  # takes the aiding PMF's posterior as its position (aiding.fix: feedback, the default) and the PMF
  # follows the INS's jumps and predicts with its covariance growth (drift.from_nav): docs/CLOSED_LOOP.md.
  # Decimation is per sensor (issue 15): each of dvl and mbes keeps one ping every 2 s and footprints 20 m
  # apart within 30 s of its own. Before, one decimator served both and every update sat on a DVL ping
  # (the multibeam was never used): RMS after the 300 s burn-in over seeds 1-4 (with the older axis model
  # and 1 m of extra noise), PMF 4.33 -> 3.19 m, PF 4.68 -> 3.48 m; now about 85 DVL and 280 multibeam beams
  # a run. Multibeam overrides measured on the same seeds and model (PMF / PF RMS, PMF mean NEES): 2 s 20 m
  # (= the flat values) 3.19 / 3.48, 2.3; 1 s 20 m 3.53 / 3.76; 2 s 10 m 3.68 / 3.26, 4.8; 5 s 10 m 3.38 /
  # 3.47, 3.8; 1 s 10 m 3.50 / 3.45, 4.3; 2 s 30 m 3.74 / 4.10; 2 s 20 m with 60 s memory 3.37 / 3.31.
  - {name: pmf, algorithm: pmf2d, sensors: [dvl, mbes], prior: {std_m: 50, from_nav: true},
     grid: {half_width_m: 200, cells: 201},
     decimation: {min_interval_s: 2, min_spacing_m: 20}, drift: {from_nav: true}}
  - {name: pf, algorithm: pf2d, sensors: [dvl, mbes], prior: {std_m: 50, from_nav: true},
     particles: {count: 5000}, decimation: {min_interval_s: 2, min_spacing_m: 20}}
  # TERCOM (issue 15): its search window is centred on the navigation and gated by the navigation's
  # covariance (4 sigma, 30 m to 200 m); a batch spans 90 m of track with its multibeam footprints 7 m apart
  # (memory: the batch). Chosen with the older axis model and 1 m of extra noise over seeds 1-10 (median
  # error after the 300 s burn-in, mean over the seeds; PMF 3.56 m): 90 m / 7 m 3.85 m with no fix above
  # the 0.999 NEES quantile; 90 m / 10 m 4.39 m, 0 %; 90 m / 6 m 3.78 m, 0 %; 105 m / 7 m 3.61 m but 12.5 %
  # of one seed's fixes above it; 5 pings (the old setting, 1.7 beams a batch) 129 m RMS. Now without extra
  # noise (the beam model): docs/PERFORMANCE.md, "Measurement models".
  - {name: tercom, algorithm: tercom, sensors: [mbes], prior: {std_m: 50, from_nav: true},
     grid: {half_width_m: 200, cells: 101}, batch_distance_m: 90, decimation: {min_spacing_m: 7}}

# The Monterey Canyon head with a multibeam (issue 15): as monterey_dvl (NOAA tiles as the truth, a 10 m DTM
# resampled from them with 1 m node noise, DVL-aided strapdown INS starting 50 m off, lawnmower across the
# canyon), flown at 30 m altitude with a 64-beam, 120 deg multibeam beside the DVL; PMF 2D (aiding) and PF
# 2D use both sensors. The figure of merit beside Anonsen et al.'s 10-15 m with a 10 m DTM: the RMS after
# burn-in over 10 seeds, against the PCRB (docs/PERFORMANCE.md, "Measurement models").
name: monterey_mbes
seed: 1
duration_s: 1200
step_s: 0.1
terrain:
  truth:
    source: file
    path: ../../shared/data/monterey/MontereyBay.R_*.epsg3857.tif
    spacing_m: 5
  dtm: {from: truth, spacing_m: 10, node_std_m: 1.0, interpolation: bilinear}
vehicle:
  model: remus100
  start: {north_m: -550, east_m: -650, depth_m: 20, heading_deg: 90, speed_mps: 1.5}
  guidance:
    steer_on: nav
    altitude_m: 30
    speed_mps: 1.5
    lawnmower: {north_m: -550, east_m: -650, heading_deg: 90, leg_length_m: 1250, spacing_m: 150, legs: 3, turn: port}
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
  - {name: pmf, algorithm: pmf2d, sensors: [dvl, mbes], prior: {std_m: 50, from_nav: true},
     grid: {half_width_m: 200, cells: 201},
     decimation: {min_interval_s: 2, min_spacing_m: 10}, drift: {from_nav: true}}
  - {name: pf, algorithm: pf2d, sensors: [dvl, mbes], prior: {std_m: 50, from_nav: true},
     particles: {count: 5000}, decimation: {min_interval_s: 2, min_spacing_m: 10}}

# The benchmark's 1-hour DVL-only closed loop: the default scenario's terrain, vehicle and INS for an hour
# of lawnmower (8 legs of 600 m, 100 m apart), with the DVL as the only bathymetric sensor and one PMF 2D
# aiding the INS. `./terrlab bench closed_loop` reports its real-time factor (docs/PERFORMANCE.md).
name: dvl_1h
seed: 1
duration_s: 3600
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
    lawnmower: {north_m: -500, east_m: -500, heading_deg: 0, leg_length_m: 600, spacing_m: 100, legs: 8, turn: starboard}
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
navigation:
  - {name: pmf, algorithm: pmf2d, sensors: [dvl], prior: {std_m: 50, from_nav: true},
     grid: {half_width_m: 200, cells: 201},
     decimation: {min_interval_s: 2, min_spacing_m: 20}, drift: {from_nav: true}}
output: {report: false}

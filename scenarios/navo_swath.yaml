# A real multibeam survey as it comes (NAVOCEANO BAG, 2 m, UTM 2N, Bering Strait; see
# ../shared/data/README.md): a swath footprint with half of its raster empty. The truth's gaps are filled
# (terrain.truth.nodata: fill, GDAL's FillNodata) so the hull and the sonar have a seabed everywhere; the
# filters' DTM keeps the gaps, and beams there are skipped per hypothesis and counted. Gridded at 10 m
# (the 2 m grid has 2.3 M nodes and every process would fill it). The seabed is nearly flat (51-53 m):
# expect no fix better than the prior, the case the filters must not be overconfident in.
name: navo_swath
seed: 1
duration_s: 900
step_s: 0.1
terrain:
  truth:
    source: file
    path: ../../shared/data/navo_bag/JD211_public_Release_1-4_UTM.bag
    spacing_m: 10
    nodata: fill
  dtm: {from: truth, spacing_m: 10, node_std_m: 0.3, interpolation: bilinear}
vehicle:
  model: remus100
  start: {north_m: 650, east_m: -1200, depth_m: 30, heading_deg: 90, speed_mps: 1.5}
  guidance:
    steer_on: nav
    altitude_m: 20
    speed_mps: 1.5
    waypoints: [{north_m: 650, east_m: 1100}]
ins:
  model: strapdown
  aiding: [pmf]
  rate_hz: 10
  imu: {grade: tactical}
  initial: {horizontal_std_m: 30}
  dvl: {enabled: true, rate_hz: 5}
sensors:
  - {name: dvl, type: dvl, rate_hz: 2, geometry: range_b, beam_angle_deg: 25, beam_width_deg: 4, rays_per_beam: 4,
     max_range_m: 200, error: {model: generic, range_std_pct: 0.5, angle_std_pct: 5}}
  - {name: mbes, type: multibeam, rate_hz: 1, geometry: range_b, beam_count: 64, swath_deg: 150, beam_width_deg: 1.5,
     rays_per_beam: 4, max_range_m: 300, error: {model: generic, range_std_pct: 0.2, angle_std_pct: 5}}
navigation:
  # Open (issue 15 part 8): 1 m of extra noise stays here. On this featureless seabed the multibeam's
  # beams, used since decimation is per sensor, fit the DTM's node noise: with the sensor beam model alone
  # the PMF and PF had 100 % and 100 % of their epochs over 13.8 (false fixes). The cure is tempering or
  # a terrain prior that knows the DTM's noise from its relief, not this number.
  # Decimation is per sensor (issue 15): the flat values apply to dvl and mbes each, so the multibeam's
  # pings are no longer all dropped behind the DVL's (values measured on default.yaml).
  - {name: pmf, algorithm: pmf2d, sensors: [dvl, mbes], prior: {std_m: 30, from_nav: true}, measurement: {extra_std_m: 1},
     grid: {half_width_m: 150, cells: 151},
     decimation: {min_interval_s: 2, min_spacing_m: 20}, drift: {from_nav: true}}
  - {name: pf, algorithm: pf2d, sensors: [dvl, mbes], prior: {std_m: 30, from_nav: true}, measurement: {extra_std_m: 1},
     particles: {count: 5000}, decimation: {min_interval_s: 2, min_spacing_m: 20}}

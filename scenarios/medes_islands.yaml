# A real coastal survey with islands stored as nodata (Medes Islands, 10 m, UTM 31N; see
# ../shared/data/README.md): the islands are solid land for the hull and the sonar
# (terrain.truth.nodata: land), the filters' DTM keeps them as holes (beams there are skipped per
# hypothesis and counted), and a line past the east coast in 40-60 m of water. Without the nodata key
# the scenario is refused at load (exit 2) naming terrain.truth.nodata and how many nodes are missing.
name: medes_islands
seed: 1
duration_s: 900
step_s: 0.1
terrain:
  truth:
    source: file
    path: ../../shared/data/medes/medes_bathy_10m_utm31n.asc
    nodata: land
  dtm: {from: truth, spacing_m: 10, node_std_m: 0.3, interpolation: bilinear}
vehicle:
  model: remus100
  start: {north_m: -700, east_m: 490, depth_m: 20, heading_deg: 0, speed_mps: 1.5}
  guidance:
    steer_on: nav
    altitude_m: 15
    speed_mps: 1.5
    waypoints: [{north_m: 700, east_m: 490}]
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
  # Decimation is per sensor (issue 15): the flat values apply to dvl and mbes each, so the multibeam's
  # pings are no longer all dropped behind the DVL's (values measured on default.yaml).
  - {name: pmf, algorithm: pmf2d, sensors: [dvl, mbes], prior: {std_m: 30, from_nav: true},
     grid: {half_width_m: 150, cells: 151},
     decimation: {min_interval_s: 2, min_spacing_m: 20}, drift: {from_nav: true}}
  - {name: pf, algorithm: pf2d, sensors: [dvl, mbes], prior: {std_m: 30, from_nav: true},
     particles: {count: 5000}, decimation: {min_interval_s: 2, min_spacing_m: 20}}

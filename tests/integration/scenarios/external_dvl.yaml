# Real equipment in the loop (docs/DDS_CONTRACT.md, "Connecting real equipment"): the DVL is not simulated; a process terrlab
# does not start (here scenarios/examples/example_dvl_publisher, started by the test) joins the lockstep as
# participant dvl_driver and publishes its SensorInfo and BathyPing. Flat seabed at 150 m, vehicle at 20 m
# altitude, so the example's flat-seabed pings match the truth.
name: external_dvl
seed: 3
duration_s: 30
step_s: 0.1
output: {report: false}
run: {ready_timeout_s: 30}
terrain:
  truth:
    source: synthetic
    origin: {lat_deg: 59.5, lon_deg: 10.5}
    synthetic: {size_north_m: 1000, size_east_m: 1000, spacing_m: 5, base_depth_m: 150}
  dtm: {from: truth, spacing_m: 10, node_std_m: 0.5, interpolation: bilinear}
vehicle:
  model: remus100
  start: {north_m: -200, east_m: 0, depth_m: 130, heading_deg: 0, speed_mps: 1.5}
  guidance: {steer_on: truth, altitude_m: 20, speed_mps: 1.5, waypoints: [{north_m: 300, east_m: 0}]}
ins: {model: bias, aiding: []}
sensors:
  - {name: dvl, type: dvl, source: external, external: {participant: dvl_driver}, rate_hz: 2, beam_angle_deg: 25}
navigation:
  - {name: pmf, algorithm: pmf2d, sensors: [dvl], prior: {std_m: 20, from_nav: true}, grid: {half_width_m: 80, cells: 81}}

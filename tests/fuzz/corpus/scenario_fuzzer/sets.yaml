#set duration_s=20
#set sensors.0.rate_hz=4
#set ins.aiding=[]
name: with_sets
seed: 7
duration_s: 10
step_s: 0.1
run: {ready_timeout_s: 5, step_timeout_s: 1}
terrain:
  truth: {source: synthetic, origin: {lat_deg: 59.5, lon_deg: 10.5}, synthetic: {size_north_m: 1000, size_east_m: 1000, spacing_m: 10, base_depth_m: 80}}
  dtm: {from: truth, spacing_m: 20, node_std_m: 0.5, interpolation: bicubic}
ins: {model: bias, aiding: [pmf]}
sensors:
  - {name: dvl, type: dvl, rate_hz: 2, source: simulated}
  - {name: alt, type: altimeter, rate_hz: 1}
navigation:
  - {name: pmf, algorithm: pmf2d, sensors: [dvl], prior: {std_m: 30}}
participants:
  - {name: logger, executable: /bin/true, args: [-x], config: {a: 1}}

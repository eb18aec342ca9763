# terrain_nav node end to end: the runner starts one terrain_nav per navigation entry; nav_feeder
# (test-only) publishes SensorInfo, VehicleTruth, NavSolution and BathyPing simulated over the truth.
name: terrain_nav_node
seed: 3
duration_s: 60
step_s: 0.1
output: {report: false}
terrain:
  truth:
    source: synthetic
    synthetic: {size_north_m: 3000, size_east_m: 3000, spacing_m: 5, base_depth_m: 100,
                fractal: {amplitude_m: 20, roughness: 0.6, wavelength_m: 800}}
  dtm: {from: truth, spacing_m: 10, node_std_m: 0.3, interpolation: bilinear}
navigation:
  - {name: pmf, algorithm: pmf2d, grid: {half_width_m: 320, cells: 161}, snapshot_interval_s: 10}
  - {name: pf, algorithm: pf2d, particles: {count: 5000}}
participants:
  - name: feeder
    executable: nav_feeder
    role: test
    config:
      terrain:
        truth:
          source: synthetic
          synthetic: {size_north_m: 3000, size_east_m: 3000, spacing_m: 5, base_depth_m: 100,
                      fractal: {amplitude_m: 20, roughness: 0.6, wavelength_m: 800}}
        dtm: {from: truth, spacing_m: 10, node_std_m: 0.3, interpolation: bilinear}

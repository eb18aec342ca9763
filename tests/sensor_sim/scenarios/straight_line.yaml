# sensor_sim through the real terrlab run: a straight-line truth at 40 m depth over a flat synthetic
# seabed at 100 m, and four sensors at their own rates.
name: sensor_sim_straight_line
seed: 7
duration_s: 3
step_s: 0.1
participants:
  - name: truth
    executable: sensor_test_truth
    args: [--lat-deg, "36.8", --lon-deg, "-121.82", --depth-m, "40", --heading-deg, "30", --speed-mps, "1.5", --rate-hz, "50"]
  - name: sensors
    executable: sensor_sim
    config:
      terrain:
        truth:
          source: synthetic
          origin: {lat_deg: 36.8, lon_deg: -121.82}
          synthetic: {size_north_m: 600, size_east_m: 600, spacing_m: 5, base_depth_m: 100, fractal: {amplitude_m: 0}}
        dtm: {from: truth, spacing_m: 10, node_std_m: 0}
      sensors:
        - {name: alt, type: altimeter, rate_hz: 5, error: {range_std_pct: 0, angle_std_pct: 0}}
        - {name: dvl, type: dvl, rate_hz: 4, beam_angle_deg: 30, rays_per_beam: 1, error: {range_std_pct: 0, angle_std_pct: 0}}
        - {name: mbes, type: multibeam, rate_hz: 2, beam_count: 32, swath_deg: 120, rays_per_beam: 1, geometry: range_b,
           error: {range_std_pct: 0, angle_std_pct: 0}}
        - {name: noisy, type: multibeam, rate_hz: 3, beam_count: 16, geometry: vector_bm, rays_per_beam: 4, detection: centre_of_gravity,
           error: {model: hare1995, no_detection_prob: 0.1}}

# TerrLab's second simulator (paper section IV): the true trajectory is read from a post-processed
# trajectory (position at 1 Hz and attitude at 5 Hz in two files on a mission clock, synchronised on
# import: vehicle_sim/trajectory_file.h) instead of the vehicle dynamics; DVL and multibeam are simulated
# along it against the true terrain (the Monterey Canyon head), and the navigation the filters get is
# that trajectory moved by a pure 3D translation (ins model `translation`), which they must find.
# The shipped files are a stand-in made from a vehicle_sim run (scenarios/data/real_trajectory/
# make_trajectory.py); put your own mission's files there (same columns) to evaluate along it.
name: real_trajectory
seed: 1
duration_s: 600
step_s: 0.1
terrain:
  truth:
    source: file
    path: ../../shared/data/monterey/MontereyBay.R_*.epsg3857.tif
    spacing_m: 5
  dtm: {from: truth, spacing_m: 10, node_std_m: 1.0, interpolation: bilinear}
vehicle:
  trajectory:
    position_csv: data/real_trajectory/position.csv
    attitude_csv: data/real_trajectory/attitude.csv
ins:
  model: translation
  aiding: []
  rate_hz: 10
  translation: {north_m: 35, east_m: -25, down_m: 0.3, horizontal_std_m: 50, depth_std_m: 0.5, attitude_std_deg: 0.1}
sensors:
  - {name: dvl, type: dvl, rate_hz: 2, geometry: range_b, beam_angle_deg: 25, beam_width_deg: 4, rays_per_beam: 4,
     max_range_m: 200, error: {model: generic, range_std_pct: 0.5, angle_std_pct: 5}}
  - {name: mbes, type: multibeam, rate_hz: 1, geometry: range_b, beam_count: 64, swath_deg: 120, beam_width_deg: 1.5,
     rays_per_beam: 4, max_range_m: 300, error: {model: generic, range_std_pct: 0.2, angle_std_pct: 5}}
navigation:
  - {name: pmf, algorithm: pmf2d, sensors: [dvl, mbes], prior: {std_m: 50, from_nav: true},
     grid: {half_width_m: 200, cells: 201},
     decimation: {min_interval_s: 2, min_spacing_m: 20}}
  - {name: pf, algorithm: pf2d, sensors: [dvl, mbes], prior: {std_m: 50, from_nav: true},
     particles: {count: 5000}, decimation: {min_interval_s: 2, min_spacing_m: 20}}
  # TERCOM as in default.yaml (issue 15: window on the navigation, 90 m batches, footprints 7 m apart,
  # no extra noise: the beam model); the window and batch measured there, not here.
  - {name: tercom, algorithm: tercom, sensors: [mbes], prior: {std_m: 50, from_nav: true},
     grid: {half_width_m: 200, cells: 101}, batch_distance_m: 90, decimation: {min_spacing_m: 7}}

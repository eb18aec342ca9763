# Real terrain: the Monterey Canyon head (NOAA bathymetry, four GeoTIFF tiles from ../shared/data/monterey,
# about 8 x 10 m cells, 13-224 m deep) is the truth the sensors see; the filters carry a DTM resampled
# from it to 10 m with 1 m of node noise, as Anonsen et al. used a 10 m DTM. DVL-aided strapdown INS
# starting 50 m (1 sigma) off, lawnmower legs across the canyon at 10 m altitude; the DVL's four beams
# are the only terrain measurements. PMF 2D aids the INS, PF 2D observes. No extra measurement noise:
# on the canyon walls (slopes up to ~30 deg) the bilinear 10 m DTM's misrepresentation of the seabed is the
# beam model's representation term (from the DTM's curvature), the cones' bias on the slopes its cone term.
# To use your own survey, point terrain.truth.path (and optionally terrain.dtm.path) at your rasters.
name: monterey_dvl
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
  start: {north_m: -550, east_m: -650, depth_m: 40, heading_deg: 90, speed_mps: 1.5}
  guidance:
    steer_on: nav
    altitude_m: 10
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
navigation:
  - {name: pmf, algorithm: pmf2d, sensors: [dvl], prior: {std_m: 50, from_nav: true},
     grid: {half_width_m: 200, cells: 201},
     decimation: {min_interval_s: 2, min_spacing_m: 10}, drift: {from_nav: true}}
  - {name: pf, algorithm: pf2d, sensors: [dvl], prior: {std_m: 50, from_nav: true},
     particles: {count: 5000}, decimation: {min_interval_s: 2, min_spacing_m: 10}}

# vehicle_sim started through participants:, steering on NavSolution (default) published by a test participant
# (a constant position far from the vehicle: the belief is wrong, the vehicle still runs and publishes).
name: vehicle_with_nav
seed: 3
duration_s: 20
step_s: 0.1
participants:
  - name: vehicle
    executable: vehicle_sim
    role: vehicle_sim
    config:
      terrain:
        truth:
          source: synthetic
          origin: {lat_deg: 59.5, lon_deg: 10.5}
          synthetic: {size_north_m: 1000, size_east_m: 1000, spacing_m: 5, base_depth_m: 80,
                      fractal: {amplitude_m: 5, wavelength_m: 300}}
      vehicle:
        start: {north_m: 0, east_m: 0, depth_m: 30, heading_deg: 90}
        guidance:
          depth_m: 30
          altimeter_noise_std_m: 0.2
          waypoints: [{north_m: 0, east_m: 400}]
  - {name: ins, executable: test_participant, role: test, args: [--subscribe, VehicleTruth, --publish, NavSolution]}

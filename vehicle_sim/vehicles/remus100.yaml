# REMUS 100 (Hydroid / WHOI), the vehicle TerrLab simulates by default.
# Units SI, body frame x forward, y starboard, z down, origin at the centre of buoyancy.
name: remus100
source: >-
  Prestero, T. (2001). Verification of a six-degree of freedom simulation model for the REMUS
  autonomous underwater vehicle. MSc thesis, MIT/WHOI: mass properties, added mass and combined
  nonlinear coefficients, Xprop 3.86 N and Kprop -0.543 N m at 1500 rpm,
  fin limit 13.6 deg. Where values differ: Y_vv is printed as -1.31e3 kg/m in Prestero's table while
  Z_ww is -131 kg/m on an axisymmetric body; the printed -1310 is used (it is the source's value, and it
  gives a 12.1 m turning circle at full rudder, inside the 10-20 m order of REMUS 100 class vehicles;
  the symmetric -131 would give 8.7 m). Inertia is taken about CG (Prestero gives it at the
  origin; with zg = 1.96 cm the difference m zg^2 = 0.012 kg m^2 is below the table's precision
  for Iyy, Izz and 7 % of Ixx). The propeller is reduced to thrust = kt n|n| with kt chosen so that
  1500 rpm gives Prestero's 3.86 N (and torque likewise -0.543 N m); max_rpm 2000 is ours (2.06 m/s
  in this model). Autopilot gains are ours (pole placement on the
  linearised heading and pitch models at 1.5 m/s).
mass_kg: 30.48            # W = m g = 299 N (Prestero)
buoyancy_N: 306           # Prestero: 7 N positively buoyant
gravity_mps2: 9.81
centre_of_gravity_m: [0.0, 0.0, 0.0196]
centre_of_buoyancy_m: [0.0, 0.0, 0.0]
inertia_kgm2: [0.177, 3.45, 3.45]
added_mass:
  X_udot: -0.93
  Y_vdot: -35.5
  Y_rdot: 1.93
  Z_wdot: -35.5
  Z_qdot: -1.93
  K_pdot: -0.0141
  M_wdot: -1.93
  M_qdot: -4.88
  N_vdot: 1.93
  N_rdot: -4.88
hydrodynamics:
  X_uu: -1.62
  X_wq: -35.5
  X_qq: -1.93
  X_vr: 35.5
  X_rr: -1.93
  Y_vv: -1310.0           # as printed by Prestero (see source: the symmetric value would be -131)
  Y_rr: 0.632
  Y_uv: -28.6
  Y_wp: 35.5
  Y_ur: 5.22
  Y_pq: 1.93
  Y_uudr: 9.64
  Z_ww: -131.0
  Z_qq: -0.632
  Z_uw: -28.6
  Z_uq: -5.22
  Z_vp: -35.5
  Z_rp: 1.93
  Z_uuds: -9.64
  K_pp: -0.0013
  M_ww: 3.18
  M_qq: -188.0
  M_uw: 24.0
  M_uq: -2.0
  M_vp: -1.93
  M_rp: 4.86
  M_uuds: -6.15
  N_vv: -3.18
  N_rr: -94.0
  N_uv: -24.0
  N_ur: -2.0
  N_wp: -1.93
  N_pq: -4.86
  N_uudr: -6.15
propeller:
  thrust_per_rpm2: 1.71556e-6      # 3.86 N / 1500^2
  thrust_speed_per_rpm: 0.0
  wake_fraction: 0.0
  torque_per_rpm2: -2.41333e-7     # -0.543 N m / 1500^2
  max_rpm: 2000
fins:
  max_angle_deg: 13.6
hull:
  length_m: 1.33
  diameter_m: 0.191
autopilot:
  reference_speed_mps: 1.5
  speed_kp: 200
  speed_ki: 40
  heading_kp: 1.0
  heading_ki: 0.02
  heading_kd: 1.0
  pitch_kp: 2.0
  pitch_ki: 0.2
  pitch_kd: 1.5
  depth_kp: 0.13
  depth_ki: 0.005
  max_pitch_deg: 20

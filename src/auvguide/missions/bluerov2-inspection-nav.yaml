name: bluerov2-inspection-nav
description: >-
  BlueROV2 Heavy harbour inspection: dive to 5 m, a 10 m square at 5 m, a depth step to
  7 m and the square back at 7 m, then up to 5 m. Still water, smooth reference, the eight
  T200 thrusters with their 16 V limits and lag, constrained allocation. Guidance and control
  read the aided INS's estimate (MEMS IMU, Water Linked A50 DVL, Bar30 depth, magnetic AHRS
  heading, USBL fixes from a transceiver at the surface above the start), not the true state.
vehicle: bluerov2-heavy
initial_state:
  position_m: [0.0, 0.0, 0.0]
  attitude_deg: [0.0, 0.0, 0.0]
waypoints_m:
  - [0, 0, 5]
  - [10, 0, 5]
  - [10, 10, 5]
  - [10, 10, 7]
  - [0, 10, 7]
  - [0, 0, 7]
  - [0, 0, 5]
acceptance_radius_m: 0.1
actuators:
  model: thrusters
  allocation: constrained
reference:
  mode: smooth
  los_hold_radius_m: 1.0
  # An ROV keeps itself level: the LOS pitch toward a waypoint below is bounded at 1 deg
  # (the schema needs a positive bound), so depth changes are made by heave, not by pitching.
  max_pitch_deg: 1.0
  # Inspection speed 0.3 m/s, a third of the full-forward steady speed (0.91 m/s,
  # docs/thrusters.md), accelerating at 0.05 m/s^2.
  cruise_speed_m_s: 0.3
  max_acceleration_m_s2: 0.05
  attitude_bandwidth_rad_s: 0.5
  attitude_damping_ratio: 1.0
gains:
  # Critically damped PD, omega_n = 0.5 rad/s in position and 1.0 rad/s in attitude.
  natural_frequency_rad_s: [0.5, 0.5, 0.5, 1.0, 1.0, 1.0]
  damping_ratio: [1.0, 1.0, 1.0, 1.0, 1.0, 1.0]
simulation:
  dt_s: 0.01
  record_every: 10
  time_limit_s: 600.0
navigation:
  mode: estimate
  suite: rov-mems
  # a harbour 20 m deep: the A50 keeps bottom lock (0.05-50 m altitude) throughout
  seabed_depth_m: 20.0
  usbl_transceiver_m: [0.0, 0.0, 0.0]
  seed: 1

name: bluerov2-inspection-swell
description: >-
  BlueROV2 Heavy harbour inspection in a swell: from 3 m depth, a 10 m square at 3 m, a
  depth step to 5 m and the square back, then up to 3 m, under a long-crested swell from the
  north (JONSWAP, H_s = 0.3 m, T_p = 12 s, gamma = 6); the eight T200 thrusters with their
  limits and lag, constrained allocation. In a 0.8 m swell the model overturns in pitch
  within 4 s (docs/ocean.md, findings).
vehicle: bluerov2-heavy
initial_state:
  position_m: [0.0, 0.0, 3.0]
  attitude_deg: [0.0, 0.0, 0.0]
waypoints_m:
  - [0, 0, 3]
  - [10, 0, 3]
  - [10, 10, 3]
  - [10, 10, 5]
  - [0, 10, 5]
  - [0, 0, 5]
  - [0, 0, 3]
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
current:
  model: ocean
waves:
  spectrum: jonswap
  significant_height_m: 0.3
  peak_period_s: 12.0
  peak_enhancement: 6.0
  direction_deg: 180.0
  components: 100
  seed: 12
simulation:
  dt_s: 0.01
  record_every: 10
  time_limit_s: 600.0

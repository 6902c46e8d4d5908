name: case1-smooth
description: >-
  Chen & Lu, Case 1 (Table 2): six waypoints at 30 m depth, start at the origin.
  Smooth mode: trapezoidal-speed legs (1.5 m/s, 0.1 m/s^2) and filtered LOS attitude.
vehicle: paper
# The paper's frame: x, y as printed, z = -depth (z_NED = -z).
frame: paper
initial_state:
  position_m: [0.0, 0.0, 0.0]
  attitude_deg: [0.0, 0.0, 0.0]
waypoints_m:
  - [0, 0, 0]
  - [20, 20, -30]
  - [120, 280, -30]
  - [280, 280, -30]
  - [280, 20, -30]
  - [20, 20, -30]
acceptance_radius_m: 0.1
reference:
  mode: smooth
  los_hold_radius_m: 1.0
  max_pitch_deg: 80.0
  cruise_speed_m_s: 1.5
  max_acceleration_m_s2: 0.1
  attitude_bandwidth_rad_s: 0.5
  attitude_damping_ratio: 1.0
gains:
  # Critically damped tracking of a consistent reference: omega_n = 0.5 rad/s in
  # position, 1.0 rad/s in attitude.
  natural_frequency_rad_s: [0.5, 0.5, 0.5, 1.0, 1.0, 1.0]
  damping_ratio: [1.0, 1.0, 1.0, 1.0, 1.0, 1.0]
simulation:
  dt_s: 0.01
  # the plant and the law step at 100 Hz; the time series keeps every 10th step (10 Hz)
  record_every: 10
  time_limit_s: 1500.0

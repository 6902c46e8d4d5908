name: case1-nav
description: >-
  Chen & Lu, Case 1 (Table 2): six waypoints at 30 m depth, start at the origin.
  Paper mode: the reference steps to each waypoint. Guidance and control read the aided
  INS's estimate (tactical FOG IMU, 600 kHz DVL, pressure depth, FOG gyrocompass heading and
  USBL fixes from a ship above the start), not the true state.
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
  mode: paper
  los_hold_radius_m: 1.0
  max_pitch_deg: 80.0
gains:
  # Chosen here (the paper gives no alpha values): critically damped, omega_n = 0.15 rad/s
  # in position and 1.0 rad/s in attitude. K_p = omega_n^2, K_d = 2 zeta omega_n.
  natural_frequency_rad_s: [0.15, 0.15, 0.15, 1.0, 1.0, 1.0]
  damping_ratio: [1.0, 1.0, 1.0, 1.0, 1.0, 1.0]
simulation:
  dt_s: 0.01
  # the plant and the law step at 100 Hz; the time series keeps every 10th step (10 Hz)
  record_every: 10
  time_limit_s: 1000.0
navigation:
  mode: estimate
  suite: auv-tactical
  sensors:
    usbl: usbl
    gnss: "off"
  # 100 m of water: the 600 kHz DVL (0.5-90 m altitude) holds bottom lock at 30 m depth
  seabed_depth_m: 100.0
  usbl_transceiver_m: [0.0, 0.0, 0.0]
  seed: 1

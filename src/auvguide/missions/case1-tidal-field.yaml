name: case1-tidal-field
description: >-
  Chen & Lu, Case 1 (Table 2) through the sample tidal stream over a shear layer at 20 m
  depth, read from a NetCDF file (missions/data/tidal_stream.nc, written by
  python -m auvguide.ocean.sample), with a small Gauss-Markov fluctuation on top; the current
  is unknown to the law; PD plus integral action (PID).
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
  # PID, positions: triple closed-loop pole at -0.5 rad/s, i.e. s^3 + 1.5 s^2 + 0.75 s + 0.125:
  # K_d = 3 w = 1.5 (omega_n = sqrt(3) w = 0.866, zeta = sqrt(3)/2), K_p = 3 w^2 = 0.75,
  # K_i = w^3 = 0.125 1/s^3. Attitude: PD at 1.0 rad/s, critically damped, with a small K_i.
  # The integral of each error is bounded at 10 m s (rad s) and reset at each waypoint.
  # Without the integral term (same K_p, K_d) Case 1 under this current never gets closer
  # than 0.29 m to waypoint 2, and the smooth mode's PD at 0.5 rad/s than 0.17 m: the
  # steady current force needs integral action (or much stiffer gains).
  natural_frequency_rad_s: [0.8660254038, 0.8660254038, 0.8660254038, 1.0, 1.0, 1.0]
  damping_ratio: [0.8660254038, 0.8660254038, 0.8660254038, 1.0, 1.0, 1.0]
  integral_gain: [0.125, 0.125, 0.125, 0.1, 0.1, 0.1]
  integral_limit: [10.0, 10.0, 10.0, 10.0, 10.0, 10.0]
current:
  # the gridded field plus a Gauss-Markov fluctuation (Fossen 2021 §8.3) about zero
  model: ocean
  seed: 2026
  speed_m_s: {mean: 0.0, mu_per_s: 0.01, noise_intensity: 2.0e-5, min: 0.0, max: 0.1}
current_field:
  file: data/tidal_stream.nc
simulation:
  dt_s: 0.01
  # the plant and the law step at 100 Hz; the time series keeps every 10th step (10 Hz)
  record_every: 10
  time_limit_s: 1500.0

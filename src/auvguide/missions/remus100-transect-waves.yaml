name: remus100-transect-waves
description: >-
  The REMUS 100 on a 1 km transect at 3 m depth under sea state 4 (JONSWAP, H_s = 1.9 m,
  T_p = 8.8 s, short-crested, from the south-west), 3-D ALOS guidance and the fin
  autopilots of remus100-alos; the wave particle velocity and acceleration act on the hull
  through the relative velocity and the Froude-Krylov term (docs/ocean.md).
vehicle: remus100
controller:
  law: autopilot
frame: ned
initial_state:
  position_m: [0.0, 0.0, 3.0]
  attitude_deg: [0.0, 0.0, 90.0]
  velocity_m_s: [1.0, 0.0, 0.0]
waypoints_m:
  - [0, 0, 3]
  - [0, 200, 3]
  - [0, 1000, 3]
reference:
  mode: alos
  look_ahead_m: [20.0, 20.0]
  adaptation_gain: [0.001, 0.001]
  max_crab_deg: 20.0
  switch_radius_m: 5.0
autopilot:
  propeller_rpm: 1300.0
  observer_gain: 0.5
actuators:
  initial: [0.0, 0.0, 1000.0]
  lags: false
current:
  model: ocean
waves:
  # sea state 4 (WMO: 1.25 .. 2.5 m), its most probable peak period
  spectrum: jonswap
  significant_height_m: 1.88
  peak_period_s: 8.8
  peak_enhancement: 3.3
  direction_deg: 45.0
  spreading: 2.0
  components: 100
  seed: 4
simulation:
  dt_s: 0.05
  time_limit_s: 900.0
  record_every: 2

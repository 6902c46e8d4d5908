name: remus100-alos-nav
description: >-
  MSS SIMremus100.m, control option 4, as MSS runs it: the REMUS 100 follows seven 3-D
  waypoints with 3-D ALOS guidance (Fossen & Aguiar 2024), the heading ISMC on the rudder and
  the pitch PID on the stern planes, fins and propeller without lags, in a current that turns
  and strengthens during the run, taken into the body frame as remus100.m does. Guidance and
  control read the aided INS's estimate (MEMS IMU, magnetic heading, 600 kHz DVL, pressure
  depth, GNSS while at the surface, at the start) over a seabed 150 m deep: the DVL holds bottom
  lock on the 100 m deep legs and loses it (90 m range) on the legs at 50 m.
vehicle: remus100
controller:
  law: autopilot
frame: ned
initial_state:
  # at 1 m/s, heading toward waypoint 2: atan2(200, -20) = 95.7106 deg
  position_m: [0.0, 0.0, 0.0]
  attitude_deg: [0.0, 0.0, 95.71059313749964]
  velocity_m_s: [1.0, 0.0, 0.0]
waypoints_m:
  - [0, 0, 0]
  - [-20, 200, 10]
  - [-100, 600, 100]
  - [0, 950, 100]
  - [200, 1300, 50]
  - [200, 1800, 50]
  - [400, 2200, 50]
reference:
  mode: alos
  look_ahead_m: [20.0, 20.0]        # Delta_h, Delta_v
  adaptation_gain: [0.001, 0.001]   # gamma_h, gamma_v
  max_crab_deg: 20.0                # M_theta
  switch_radius_m: 5.0              # R_switch
autopilot:
  propeller_rpm: 1300.0             # n_d, reached from 1000 rpm at the 2 rpm/s rate limit
  observer_gain: 0.5                # K_f of the LOS observers
actuators:
  initial: [0.0, 0.0, 1000.0]       # delta_r_deg, delta_s_deg, n_rpm
  lags: false                       # remus100.m applies the commands (the propeller's rate limit stays)
current:
  # MSS: Vc = 0.5 m/s toward betaVc = 150 deg (u_c = Vc cos betaVc in NED: the direction the
  # water moves to, as direction_deg here), w_c = 0.1 m/s down; after 500 s betaVc -> 160 deg
  # at w_beta = 0.1 1/s, after 800 s Vc -> 0.65 m/s at w_V = 0.05 1/s; a random walk of
  # 0.001 rad and 0.002 m/s per 0.05 s step (q = std^2 / h). Speed and vertical angle are of
  # the 3-D vector: |(0.5, 0.1)| = 0.5099 m/s at atan(0.1/0.5) = 11.3099 deg, then
  # |(0.65, 0.1)| = 0.6576 m/s at atan(0.1/0.65) = 8.7462 deg.
  # frame yaw: remus100.m turns the horizontal current by the yaw angle only and takes w_c as
  # the body heave velocity.
  model: gauss_markov
  frame: yaw
  seed: 100
  speed_m_s:
    mean: 0.5099019513592785
    mu_per_s: 0.05
    noise_intensity: 8.0e-5
    changes: [{after_s: 800.0, mean: 0.6576473218982953}]
  direction_deg:
    mean: 150.0
    mu_per_s: 0.1
    noise_intensity: 0.06565612700023488
    changes: [{after_s: 500.0, mean: 160.0}]
  vertical_angle_deg:
    mean: 11.309932474020215
    mu_per_s: 0.05
    changes: [{after_s: 800.0, mean: 8.74616226255521}]
simulation:
  dt_s: 0.05
  time_limit_s: 1400.0
  record_every: 2
  stop_when_done: false
navigation:
  mode: estimate
  suite: auv-mems
  seabed_depth_m: 150.0
  seed: 1
  filter:
    # the current's random walk here is 0.002 m/s per 0.05 s step, 0.009 m/s/sqrt(s) (above)
    current_walk_m_s_sqrt_s: 0.01

name: case1-robustness
description: >-
  Case 1 (Chen & Lu, Table 2) under a Gauss-Markov current, 1,000 runs: the current's
  mean speed and direction drawn per run (and its own seed), the controller's model of
  the vehicle off by up to +-20 % in mass, inertia and damping (independently), and a
  small error in the initial position and attitude. The law does not know the current.
mission: case1-current
runs: 1000
seed: 20260101
current_seed: per_run          # each run's Gauss-Markov realisation from (seed, run id)
overrides:
  simulation.time_limit_s: 1500.0
parameters:
  # current: mean speed about the mission's 0.4 m/s, kept inside the process bounds [0.3, 0.5]
  current.speed_m_s.mean: {normal: {mean: 0.4, std: 0.04, min: 0.3, max: 0.5}}
  # mean direction beta_c (deg, from north toward east), within the bounds [-45, 135]
  current.direction_deg.mean: {uniform: [0.0, 90.0]}
  # model mismatch: the controller's mass, inertia and damping scaled apart from the plant's
  controller.mass_scale: {uniform: [0.8, 1.2]}
  controller.inertia_scale: {uniform: [0.8, 1.2]}
  controller.damping_scale: {uniform: [0.8, 1.2]}
  # initial state: the paper's frame (z = -depth); 0.5 m (1 sigma) horizontally, 0.2 m vertically
  initial_state.position_m: {normal: {mean: 0.0, std: [0.5, 0.5, 0.2]}, apply: offset}
  # attitude (roll, pitch, yaw) in deg about the mission's start
  initial_state.attitude_deg: {normal: {mean: 0.0, std: [1.0, 1.0, 5.0]}, apply: offset}
report:
  worst_runs: 10

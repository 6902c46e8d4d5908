name: tune-mpc-bluerov2
description: 'MPC (OSQP, thrust limits as constraints) on the bluerov2-heavy vehicle: the benchmark''s common budget
  (docs/benchmark.md §2).'
seed: 2026
seeds: 3
missions:
  bluerov2-inspection-current: {}
model_errors:
  exact: {}
  damping+20: {controller.damping_scale: 1.2}
entry:
  label: MPC
  overrides:
    controller.law: mpc
    gains: null
    mpc:
      horizon_steps: 10
      position_weight: [100.0, 100.0, 100.0, 100.0, 100.0, 100.0]
      velocity_weight: [10.0, 10.0, 10.0, 10.0, 10.0, 10.0]
      force_weight: 0.001
    simulation.control_period_s: 0.1
parameters:
  position_weight:
    paths: ['mpc.position_weight[1]', 'mpc.position_weight[2]', 'mpc.position_weight[3]']
    low: 10.0
    high: 10000.0
    log: true
  attitude_weight:
    paths: ['mpc.position_weight[4]', 'mpc.position_weight[5]', 'mpc.position_weight[6]']
    low: 10.0
    high: 10000.0
    log: true
objective: {metric: rms_cross_track_m, statistic: p95, failure_value: 2.0, effort_weight: 0.0}
constraints: []
optimiser: {sampler: tpe, seed: 0, trials: 20, startup_trials: 6}

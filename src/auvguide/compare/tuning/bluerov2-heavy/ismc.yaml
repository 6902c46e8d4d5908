name: tune-ismc-bluerov2
description: 'ISMC on the bluerov2-heavy vehicle: the benchmark''s common budget (docs/benchmark.md §2).'
seed: 2026
seeds: 3
missions:
  bluerov2-inspection-current: {}
model_errors:
  exact: {}
  damping+20: {controller.damping_scale: 1.2}
entry:
  label: ISMC
  overrides:
    controller.law: ismc
    gains: null
    sliding_mode:
      lambda_rad_s: [1.0, 1.0, 1.0, 1.0, 1.0, 1.0]
      robustness_bound: [2.0, 2.0, 2.0, 2.0, 2.0, 2.0]
      boundary_layer: [0.4, 0.4, 0.4, 0.4, 0.4, 0.4]
parameters:
  omega_position:
    paths: ['sliding_mode.lambda_rad_s[1]', 'sliding_mode.lambda_rad_s[2]', 'sliding_mode.lambda_rad_s[3]']
    low: 0.5
    high: 6.0
    log: true
  omega_attitude:
    paths: ['sliding_mode.lambda_rad_s[4]', 'sliding_mode.lambda_rad_s[5]', 'sliding_mode.lambda_rad_s[6]']
    low: 0.5
    high: 6.0
    log: true
objective: {metric: rms_cross_track_m, statistic: p95, failure_value: 2.0, effort_weight: 0.0}
constraints: [damping_margin]
optimiser: {sampler: tpe, seed: 0, trials: 20, startup_trials: 6}

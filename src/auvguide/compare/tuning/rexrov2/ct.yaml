name: tune-ct-rexrov2
description: 'computed torque (paper) on the rexrov2 vehicle: the benchmark''s common budget (docs/benchmark.md
  §2).'
seed: 2026
seeds: 3
missions:
  rexrov2-survey: {}
model_errors:
  exact: {}
  damping+20: {controller.damping_scale: 1.2}
entry:
  label: computed torque (paper)
  overrides:
    controller.law: computed_torque
    gains:
      natural_frequency_rad_s: [1.0, 1.0, 1.0, 1.0, 1.0, 1.0]
      damping_ratio: [1.0, 1.0, 1.0, 1.0, 1.0, 1.0]
parameters:
  omega_position:
    paths: ['gains.natural_frequency_rad_s[1]', 'gains.natural_frequency_rad_s[2]', 'gains.natural_frequency_rad_s[3]']
    low: 0.2
    high: 3.0
    log: true
  omega_attitude:
    paths: ['gains.natural_frequency_rad_s[4]', 'gains.natural_frequency_rad_s[5]', 'gains.natural_frequency_rad_s[6]']
    low: 0.3
    high: 4.0
    log: true
objective: {metric: rms_cross_track_m, statistic: p95, failure_value: 5.0, effort_weight: 0.0}
constraints: [damping_margin]
optimiser: {sampler: tpe, seed: 0, trials: 20, startup_trials: 6}

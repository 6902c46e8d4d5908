name: tune-ct-bluerov2
description: 'computed torque (paper) on the bluerov2-heavy vehicle: the benchmark''s common budget (docs/benchmark.md
  §2).'
seed: 2026
seeds: 3
missions:
  bluerov2-inspection-current: {}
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
    low: 0.5
    high: 6.0
    log: true
  omega_attitude:
    paths: ['gains.natural_frequency_rad_s[4]', 'gains.natural_frequency_rad_s[5]', 'gains.natural_frequency_rad_s[6]']
    low: 0.5
    high: 6.0
    log: true
objective: {metric: rms_cross_track_m, statistic: p95, failure_value: 2.0, effort_weight: 0.0}
constraints: [damping_margin]
optimiser: {sampler: tpe, seed: 0, trials: 20, startup_trials: 6}

name: tune-alos-pid-paper
description: 'ALOS + PID on the paper vehicle: the benchmark''s common budget (docs/benchmark.md §2).'
seed: 2026
seeds: 3
missions:
  case1-current: {}
model_errors:
  exact: {}
  damping+20: {controller.damping_scale: 1.2}
entry:
  label: ALOS + PID
  overrides:
    controller.law: pid
    gains:
      natural_frequency_rad_s: [1.0, 1.0, 1.0, 1.0, 1.0, 1.0]
      damping_ratio: [1.0, 1.0, 1.0, 1.0, 1.0, 1.0]
      pid_integral_ratio: 0.1
    reference:
      mode: alos
      surge_speed_m_s: 1.5
      look_ahead_m: [20.0, 20.0]
      switch_radius_m: 5.0
      adaptation_gain: [0.001, 0.001]
      max_crab_deg: 20.0
parameters:
  omega_position:
    paths: ['gains.natural_frequency_rad_s[1]', 'gains.natural_frequency_rad_s[2]', 'gains.natural_frequency_rad_s[3]']
    low: 0.1
    high: 2.0
    log: true
  omega_attitude:
    paths: ['gains.natural_frequency_rad_s[4]', 'gains.natural_frequency_rad_s[5]', 'gains.natural_frequency_rad_s[6]']
    low: 0.3
    high: 3.0
    log: true
  look_ahead:
    paths: ['reference.look_ahead_m[1]', 'reference.look_ahead_m[2]']
    low: 5.0
    high: 50.0
    log: true
  gamma:
    paths: ['reference.adaptation_gain[1]', 'reference.adaptation_gain[2]']
    low: 0.0001
    high: 0.01
    log: true
objective: {metric: rms_cross_track_m, statistic: p95, failure_value: 10.0, effort_weight: 0.0}
constraints: [damping_margin]
optimiser: {sampler: tpe, seed: 0, trials: 20, startup_trials: 6}

label: PID
tuning: 'auvguide tune compare/tuning/bluerov2-heavy/pid.yaml: trial 4 of 20, J = p95(rms_cross_track_m; failure
  2) + 0 effort = 0.00158731; 20 trials (14 complete, 6 pruned), 136 s wall on 2 shared cores'
overrides:
  gains:
    natural_frequency_rad_s: [5.5280310148380805, 5.5280310148380805, 5.5280310148380805, 1.9477480798435922, 1.9477480798435922,
      1.9477480798435922]
    damping_ratio: [1.0, 1.0, 1.0, 1.0, 1.0, 1.0]
    pid_integral_ratio: 0.4579144815039118
  controller.law: pid

label: PID
tuning: 'auvguide tune compare/tuning/paper/pid.yaml: trial 4 of 20, J = p95(rms_cross_track_m; failure 10) + 0
  effort = 0.00821437; 20 trials (16 complete, 4 pruned), 257 s wall on 2 shared cores'
overrides:
  gains:
    natural_frequency_rad_s: [1.811902512688532, 1.811902512688532, 1.811902512688532, 1.057678080113679, 1.057678080113679,
      1.057678080113679]
    damping_ratio: [1.0, 1.0, 1.0, 1.0, 1.0, 1.0]
    pid_integral_ratio: 0.4579144815039118
  controller.law: pid

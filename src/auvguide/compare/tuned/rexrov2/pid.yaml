label: PID
tuning: 'auvguide tune compare/tuning/rexrov2/pid.yaml: trial 4 of 20, J = p95(rms_cross_track_m; failure 5) + 0
  effort = 0.000445284; 20 trials (14 complete, 6 pruned), 172 s wall on 2 shared cores'
overrides:
  gains:
    natural_frequency_rad_s: [2.7437550477840795, 2.7437550477840795, 2.7437550477840795, 1.2380095924630201, 1.2380095924630201,
      1.2380095924630201]
    damping_ratio: [1.0, 1.0, 1.0, 1.0, 1.0, 1.0]
    pid_integral_ratio: 0.4579144815039118
  controller.law: pid

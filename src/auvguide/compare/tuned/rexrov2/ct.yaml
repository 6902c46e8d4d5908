label: computed torque (paper)
tuning: 'auvguide tune compare/tuning/rexrov2/ct.yaml: trial 16 of 20, J = p95(rms_cross_track_m; failure 5) + 0
  effort = 0.00533685; 20 trials (15 complete, 5 pruned), 233 s wall on 2 shared cores'
overrides:
  gains:
    natural_frequency_rad_s: [2.9132545887753234, 2.9132545887753234, 2.9132545887753234, 1.752268527808943, 1.752268527808943,
      1.752268527808943]
    damping_ratio: [1.0, 1.0, 1.0, 1.0, 1.0, 1.0]
  controller.law: computed_torque

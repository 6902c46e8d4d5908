label: computed torque (paper)
tuning: 'auvguide tune compare/tuning/paper/ct.yaml: trial 18 of 20, J = p95(rms_cross_track_m; failure 10) + 0
  effort = 0.0562426; 20 trials (9 complete, 11 pruned), 184 s wall on 2 shared cores'
overrides:
  gains:
    natural_frequency_rad_s: [1.977913003626898, 1.977913003626898, 1.977913003626898, 0.4808956349738039, 0.4808956349738039,
      0.4808956349738039]
    damping_ratio: [1.0, 1.0, 1.0, 1.0, 1.0, 1.0]
  controller.law: computed_torque

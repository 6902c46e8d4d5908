label: ISMC
tuning: 'auvguide tune compare/tuning/paper/ismc.yaml: trial 18 of 20, J = p95(rms_cross_track_m; failure 10) +
  0 effort = 0.00118333; 20 trials (16 complete, 4 pruned), 257 s wall on 2 shared cores'
overrides:
  gains: null
  sliding_mode:
    lambda_rad_s: [1.977913003626898, 1.977913003626898, 1.977913003626898, 0.4808956349738039, 0.4808956349738039,
      0.4808956349738039]
    robustness_bound: [2.0, 2.0, 2.0, 2.0, 2.0, 2.0]
    boundary_layer: [0.4, 0.4, 0.4, 0.4, 0.4, 0.4]
  controller.law: ismc

label: ISMC
tuning: 'auvguide tune compare/tuning/rexrov2/ismc.yaml: trial 18 of 20, J = p95(rms_cross_track_m; failure 5) +
  0 effort = 0.000109714; 20 trials (16 complete, 4 pruned), 271 s wall on 2 shared cores'
overrides:
  gains: null
  sliding_mode:
    lambda_rad_s: [2.9700351027798657, 2.9700351027798657, 2.9700351027798657, 0.5100990067884965, 0.5100990067884965,
      0.5100990067884965]
    robustness_bound: [2.0, 2.0, 2.0, 2.0, 2.0, 2.0]
    boundary_layer: [0.4, 0.4, 0.4, 0.4, 0.4, 0.4]
  controller.law: ismc

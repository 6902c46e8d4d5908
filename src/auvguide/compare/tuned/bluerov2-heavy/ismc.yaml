label: ISMC
tuning: 'auvguide tune compare/tuning/bluerov2-heavy/ismc.yaml: trial 18 of 20, J = p95(rms_cross_track_m; failure
  2) + 0 effort = 0.000593699; 20 trials (15 complete, 5 pruned), 258 s wall on 2 shared cores'
overrides:
  gains: null
  sliding_mode:
    lambda_rad_s: [5.944634530750403, 5.944634530750403, 5.944634530750403, 1.925685452868712, 1.925685452868712,
      1.925685452868712]
    robustness_bound: [2.0, 2.0, 2.0, 2.0, 2.0, 2.0]
    boundary_layer: [0.4, 0.4, 0.4, 0.4, 0.4, 0.4]
  controller.law: ismc

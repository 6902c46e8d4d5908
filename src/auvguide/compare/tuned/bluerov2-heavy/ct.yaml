label: computed torque (paper)
tuning: 'auvguide tune compare/tuning/bluerov2-heavy/ct.yaml: trial 16 of 20, J = p95(rms_cross_track_m; failure
  2) + 0 effort = 0.0123292; 20 trials (9 complete, 11 pruned), 48 s wall on 2 shared cores'
overrides:
  gains:
    natural_frequency_rad_s: [5.840613176251038, 5.840613176251038, 5.840613176251038, 2.7181439115327577, 2.7181439115327577,
      2.7181439115327577]
    damping_ratio: [1.0, 1.0, 1.0, 1.0, 1.0, 1.0]
  controller.law: computed_torque

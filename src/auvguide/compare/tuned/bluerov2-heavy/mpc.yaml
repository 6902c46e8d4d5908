label: MPC
tuning: 'auvguide tune compare/tuning/bluerov2-heavy/mpc.yaml: trial 18 of 20, J = p95(rms_cross_track_m; failure
  2) + 0 effort = 0.00580706; 20 trials (16 complete, 4 pruned), 1373 s wall on 2 shared cores'
overrides:
  gains: null
  mpc:
    horizon_steps: 10
    position_weight: [9747.185911123137, 9747.185911123137, 9747.185911123137, 41.18971063912098, 41.18971063912098,
      41.18971063912098]
    velocity_weight: [10.0, 10.0, 10.0, 10.0, 10.0, 10.0]
    force_weight: 0.001
  controller.law: mpc
  simulation.control_period_s: 0.1

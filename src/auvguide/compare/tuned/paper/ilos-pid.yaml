label: ILOS + PID
tuning: 'auvguide tune compare/tuning/paper/ilos-pid.yaml: trial 17 of 20, J = p95(rms_cross_track_m; failure 10)
  + 0 effort = 0.459985; 20 trials (13 complete, 7 pruned), 231 s wall on 2 shared cores'
overrides:
  gains:
    natural_frequency_rad_s: [1.5392023661235028, 1.5392023661235028, 1.5392023661235028, 0.9896949123933345, 0.9896949123933345,
      0.9896949123933345]
    damping_ratio: [1.0, 1.0, 1.0, 1.0, 1.0, 1.0]
    pid_integral_ratio: 0.1
  reference:
    mode: ilos
    surge_speed_m_s: 1.5
    look_ahead_m: [5.118800813204736, 5.118800813204736]
    switch_radius_m: 5.0
  ilos:
    integral_gain_m_s: [0.02420374205674552, 0.02420374205674552]
  controller.law: pid

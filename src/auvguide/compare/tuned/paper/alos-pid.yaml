label: ALOS + PID
tuning: 'auvguide tune compare/tuning/paper/alos-pid.yaml: trial 17 of 20, J = p95(rms_cross_track_m; failure 10)
  + 0 effort = 0.461677; 20 trials (13 complete, 7 pruned), 116 s wall on 2 shared cores'
overrides:
  gains:
    natural_frequency_rad_s: [1.5392023661235028, 1.5392023661235028, 1.5392023661235028, 0.9896949123933345, 0.9896949123933345,
      0.9896949123933345]
    damping_ratio: [1.0, 1.0, 1.0, 1.0, 1.0, 1.0]
    pid_integral_ratio: 0.1
  reference:
    mode: alos
    surge_speed_m_s: 1.5
    look_ahead_m: [5.118800813204736, 5.118800813204736]
    switch_radius_m: 5.0
    adaptation_gain: [0.00012517933679761023, 0.00012517933679761023]
    max_crab_deg: 20.0
  controller.law: pid

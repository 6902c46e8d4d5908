name: auvguide-3d
version: 1
description: >-
  3-D waypoint guidance on three vehicles under Gauss-Markov currents, with the controller's
  model exact and with its damping 20 % high: every law tuned for every vehicle by auvguide tune
  under one budget (docs/benchmark.md §4), scored on currents the tunings never saw.
seed: 7
seeds: 3
conditions:
  exact: {}
  damping+20: {controller.damping_scale: 1.2}
vehicles:
  paper:
    missions: {case1-current: {}}
    entries: [ct, pid, ismc, ilos-pid, alos-pid]
  bluerov2-heavy:
    missions: {bluerov2-inspection-current: {}}
    entries: [ct, pid, ismc, mpc]
  rexrov2:
    missions: {rexrov2-survey: {}}
    entries: [ct, pid, ismc]
scores: [rms_cross_track_m, max_cross_track_m, control_effort_N_s]

name: tuned
description: >-
  Every law tuned for every vehicle by auvguide tune under one budget (20 trials x 6 runs;
  docs/benchmark.md §4): each entry takes the tuned gains of the mission's vehicle
  (compare/tuned/<vehicle>/<entry>.yaml), on each vehicle's current mission, with the
  controller's model exact and with its damping 20 % high. The master seed differs from the
  tunings' (2026): the currents are unseen.
seed: 7
seeds: 10
missions:
  case1-current: {}
  bluerov2-inspection-current: {}
  rexrov2-survey: {}
model_errors:
  exact: {}
  damping+20: {controller.damping_scale: 1.2}
entries:
  ct: {label: computed torque (paper), tuned: true, tuning: "auvguide tune, compare/tuning/<vehicle>/ct.yaml"}
  pid: {label: PID, tuned: true, tuning: "auvguide tune, compare/tuning/<vehicle>/pid.yaml"}
  ismc: {label: ISMC, tuned: true, tuning: "auvguide tune, compare/tuning/<vehicle>/ismc.yaml"}
  ilos-pid: {label: ILOS + PID, tuned: true, tuning: "auvguide tune, compare/tuning/<vehicle>/ilos-pid.yaml"}
  alos-pid: {label: ALOS + PID, tuned: true, tuning: "auvguide tune, compare/tuning/<vehicle>/alos-pid.yaml"}
  mpc: {label: MPC (OSQP), tuned: true, tuning: "auvguide tune, compare/tuning/<vehicle>/mpc.yaml"}

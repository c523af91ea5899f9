# Tuned pid gains (telecosim tune; docs/tuning.md), produced by:
#   build/default/master/telecosim tune --tuning examples/tuning/shipped.yaml examples/step_response.yaml examples/disturbance.yaml examples/variable_setpoint.yaml --output-dir results/tune --gains-out examples/gains/tuned.yaml --algorithm pid
# objective (training, 6 trials): 411.773 -> 16.7204 in 1780 evaluations
# then re-tuned on top of them by:
#   build/default/master/telecosim tune --tuning examples/tuning/long_hold.yaml examples/step_response.yaml examples/disturbance.yaml examples/variable_setpoint.yaml --output-dir results/tune/long_hold --gains-out examples/gains/tuned.yaml --set ctrl.gains_file=examples/gains/tuned.yaml --algorithm pid
# objective (training, 6 trials): 27.0161 -> 14.2286 in 168 evaluations
# then re-tuned on top of them by:
#   build/default/master/telecosim tune --tuning examples/tuning/flow_sharing.yaml examples/step_response.yaml examples/disturbance.yaml examples/variable_setpoint.yaml --output-dir results/tune/flow_sharing --gains-out examples/gains/tuned.yaml --set ctrl.gains_file=examples/gains/tuned.yaml --algorithm pid
# objective (training, 6 trials): 47.1929 -> 43.1495 in 516 evaluations
# then the basket given an integrator dead zone of 3 mrad by scripts/tune-shipped.sh
pid:
  slew: {kp: 2.9160507755424496, ki: 0.10017563593965112, kd: 0.0014476707112602149}
  luff: {kp: 10.307248638761175, ki: 0.3031593656335938, kd: 0.021426687583278623}
  extension: {kp: 19.41415787670647, ki: 99.99158837633684, kd: 0.14776744186216467}
  fork: {kp: 1.2573970093549263, ki: 0.1, kd: 0.33014271336445267}
  basket: {kp: 0.214287138113451, ki: 0.1898387182440182, kd: 0.41625640898777566, integral_dead_band: 0.003}
  crane: {kp: 1, ki: 3, kd: 0.0737}
  winch: {kp: 1.3650733402219695, ki: 2.2145967636037103, kd: 0.004501232888567124}
flow_sharing:
  budget_m3_s: 0.004
  axes:
    slew: {priority: 2}
    luff: {priority: 5}
    extension: {priority: 3}
    fork: {priority: 4}
# Tuned fopid_p gains (telecosim tune; docs/tuning.md), starting as the pid gains, produced by:
#   build/default/master/telecosim tune --tuning examples/tuning/fopid_from_pid.yaml examples/step_response.yaml examples/disturbance.yaml examples/variable_setpoint.yaml --output-dir results/tune/fopid_p --gains-out examples/gains/tuned.yaml --set ctrl.gains_file=examples/gains/tuned.yaml --algorithm fopid_p
# objective (training, 6 trials): 43.1934 -> 41.5402 in 351 evaluations
fopid_p:
  slew: {kp: 2.8082145132714436, ki: 0.1411726241785888, kd: 0.0014402991049811554, lambda: 1.0013157052308101, mu: 0.9995236427500845, kpred: 0.010758576735292768}
  luff: {kp: 10.407787641912407, ki: 0.3081357961548273, kd: 0.021651063879089896, lambda: 0.9960786630239075, mu: 0.996885662825119, kpred: 0}
  extension: {kp: 18.852412389288386, ki: 68.56531418180212, kd: 0.14430338824855662, lambda: 1.0010978092875806, mu: 1.0022390558716578, kpred: 0}
  fork: {kp: 1.3049651114934568, ki: 0.10000475815866226, kd: 0.3367631343741343, lambda: 1.003622725300641, mu: 0.9591923701264058, kpred: 0.0005164218772810898}
  basket: {kp: 0.2112273798376717, ki: 0.19389192215485196, kd: 0.41831874490357396, lambda: 0.9974573283266739, mu: 0.9999232035179979, kpred: 0.0007354230150450004, integral_dead_band: 0.003}
  crane: {kp: 1, ki: 3, kd: 0.0737, lambda: 1, mu: 1, kpred: 0}
  winch: {kp: 1.4034001603025834, ki: 2.223121514335053, kd: 0.004481452239784938, lambda: 1.0009443454810234, mu: 1.0031002306156975, kpred: 0.00011277159620514498}

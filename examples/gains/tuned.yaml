# Tuned pid gains (telecosim tune; docs/tuning.md), produced by:
#   build/default/master/telecosim tune examples/step_response.yaml examples/disturbance.yaml examples/variable_setpoint.yaml --output-dir results/tune --gains-out examples/gains/tuned.yaml --trials 6 --population 16 --generations 50 --local-evaluations 150 --algorithm pid
# objective (training, 6 trials): 320.88 -> 17.0749 in 966 evaluations
pid:
  slew: {kp: 3.00172, ki: 0.0279421, kd: 0.010775}
  luff: {kp: 8.4242, ki: 0.0286671, kd: 0.00635096}
  extension: {kp: 7.32141, ki: 0.0101871, kd: 0.0032135}
  fork: {kp: 2.15044, ki: 0.0619088, kd: 0.00571305}
  basket: {kp: 0.281761, ki: 0.0887371, kd: 2.08082}
  crane: {kp: 1, ki: 3, kd: 0.0737}
  winch: {kp: 2.13257, ki: 2.48278, kd: 0.00676408}
# Tuned fopid_p gains (telecosim tune; docs/tuning.md), produced by:
#   build/default/master/telecosim tune examples/step_response.yaml examples/disturbance.yaml examples/variable_setpoint.yaml --output-dir results/tune --gains-out examples/gains/tuned.yaml --trials 6 --population 16 --generations 50 --local-evaluations 150 --algorithm fopid_p
# objective (training, 6 trials): 114.338 -> 14.1884 in 966 evaluations
fopid_p:
  slew: {kp: 2.46904, ki: 0.385355, kd: 0.00157946, lambda: 0.51117, mu: 1.29828, kpred: 0.867783}
  luff: {kp: 2.65377, ki: 13.4002, kd: 0.00463486, lambda: 0.5, mu: 0.567266, kpred: 0.709072}
  extension: {kp: 10.7735, ki: 58.562, kd: 0.0158527, lambda: 0.994012, mu: 0.551207, kpred: 0.996485}
  fork: {kp: 2.33437, ki: 0.118357, kd: 0.0163035, lambda: 0.7627, mu: 0.639886, kpred: 0.13765}
  basket: {kp: 0.366477, ki: 0.143781, kd: 0.281511, lambda: 1.30092, mu: 1.42173, kpred: 0.34116}
  crane: {kp: 5.98, ki: 4.38, kd: 0.088, lambda: 1.03, mu: 1.47, kpred: 0.5}
  winch: {kp: 1.06172, ki: 0.0241908, kd: 0.0199956, lambda: 0.680333, mu: 1.12502, kpred: 0.864733}

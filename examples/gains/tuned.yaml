# Tuned pid gains (telecosim tune; docs/tuning.md), produced by:
#   build/default/master/telecosim tune examples/step_response.yaml examples/disturbance.yaml examples/variable_setpoint.yaml --output-dir results/tune --gains-out examples/gains/tuned.yaml --trials 6 --population 16 --generations 100 --local-evaluations 200 --algorithm pid
# objective (training, 6 trials): 620.274 -> 19.2778 in 1789 evaluations
pid:
  slew: {kp: 2.93788, ki: 0.331437, kd: 0.246874}
  luff: {kp: 9.95324, ki: 0.285235, kd: 0.00134349}
  extension: {kp: 9.85892, ki: 41.4539, kd: 0.109117}
  fork: {kp: 1.33504, ki: 0.31382, kd: 0.00208949}
  basket: {kp: 15.0977, ki: 0.22349, kd: 1.08538}
  crane: {kp: 1, ki: 3, kd: 0.0737}
  winch: {kp: 1.47805, ki: 0.708808, kd: 0.026549}
# Tuned fopid_p gains (telecosim tune; docs/tuning.md), produced by:
#   build/default/master/telecosim tune examples/step_response.yaml examples/disturbance.yaml examples/variable_setpoint.yaml --output-dir results/tune --gains-out examples/gains/tuned.yaml --trials 6 --population 16 --generations 100 --local-evaluations 200 --algorithm fopid_p
# objective (training, 6 trials): 220.333 -> 19.5363 in 1816 evaluations
fopid_p:
  slew: {kp: 3.52541, ki: 0.224993, kd: 0.000292768, lambda: 1.18594, mu: 1.03655, kpred: 0.904288}
  luff: {kp: 15.8628, ki: 33.609, kd: 0.205587, lambda: 0.738863, mu: 1.1401, kpred: 0.437629}
  extension: {kp: 16.1782, ki: 61.6925, kd: 0.0063762, lambda: 1.00398, mu: 1.44985, kpred: 1.88692}
  fork: {kp: 53.1343, ki: 0.237569, kd: 5.55938, lambda: 0.551303, mu: 1.5, kpred: 0.603304}
  basket: {kp: 36.9337, ki: 0.154982, kd: 1.53458, lambda: 0.855696, mu: 1.34717, kpred: 0.754301}
  crane: {kp: 5.98, ki: 4.38, kd: 0.088, lambda: 1.03, mu: 1.47, kpred: 0.5}
  winch: {kp: 1.36541, ki: 1.23097, kd: 0.0188017, lambda: 0.655491, mu: 1.30457, kpred: 0.147801}

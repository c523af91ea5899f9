# Tuned pid gains (telecosim tune; docs/tuning.md), produced by:
#   build/default/master/telecosim tune examples/step_response.yaml examples/disturbance.yaml examples/variable_setpoint.yaml --output-dir results/tune --gains-out examples/gains/tuned.yaml --trials 6 --population 16 --generations 100 --local-evaluations 200 --algorithm pid
# objective (training, 6 trials): 408.258 -> 14.951 in 1770 evaluations
pid:
  slew: {kp: 0.906207, ki: 0.140202, kd: 0.00125846}
  luff: {kp: 7.33635, ki: 0.147117, kd: 0.00833726}
  extension: {kp: 11.4314, ki: 7.49422, kd: 0.0382796}
  fork: {kp: 2.21054, ki: 0.100085, kd: 0.0492528}
  basket: {kp: 0.652844, ki: 0.375847, kd: 0.0680945}
  crane: {kp: 1, ki: 3, kd: 0.0737}
  winch: {kp: 1.61258, ki: 1.41269, kd: 0.0322724}
# Tuned fopid_p gains (telecosim tune; docs/tuning.md), produced by:
#   build/default/master/telecosim tune examples/step_response.yaml examples/disturbance.yaml examples/variable_setpoint.yaml --output-dir results/tune --gains-out examples/gains/tuned.yaml --trials 6 --population 16 --generations 100 --local-evaluations 200 --algorithm fopid_p
# objective (training, 6 trials): 173.845 -> 12.6476 in 1816 evaluations
fopid_p:
  slew: {kp: 0.933973, ki: 0.186415, kd: 0.00018003, lambda: 0.802134, mu: 1.35246, kpred: 0.510034}
  luff: {kp: 9.00387, ki: 0.200933, kd: 0.0558511, lambda: 0.698208, mu: 1.18627, kpred: 0.378577}
  extension: {kp: 7.65331, ki: 43.131, kd: 0.0612113, lambda: 0.97672, mu: 1.34616, kpred: 1.40645}
  fork: {kp: 1.70934, ki: 3.44532, kd: 0.109484, lambda: 0.547357, mu: 1.42828, kpred: 0.148157}
  basket: {kp: 0.264413, ki: 0.161458, kd: 0.0077662, lambda: 0.68028, mu: 0.936194, kpred: 0.387495}
  crane: {kp: 5.98, ki: 4.38, kd: 0.088, lambda: 1.03, mu: 1.47, kpred: 0.5}
  winch: {kp: 0.929895, ki: 1.09781, kd: 0.0062128, lambda: 0.755234, mu: 1.39268, kpred: 1.35968}

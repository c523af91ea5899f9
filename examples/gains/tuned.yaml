# Tuned pid gains (telecosim tune; docs/tuning.md), produced by:
#   build/default/master/telecosim tune --tuning examples/tuning/shipped.yaml examples/step_response.yaml examples/disturbance.yaml examples/variable_setpoint.yaml --output-dir results/tune --gains-out examples/gains/tuned.yaml --algorithm pid
# objective (training, 6 trials): 411.773 -> 16.7204 in 1780 evaluations
# then re-tuned on top of them by:
#   build/default/master/telecosim tune --tuning examples/tuning/long_hold.yaml examples/step_response.yaml examples/disturbance.yaml examples/variable_setpoint.yaml --set ctrl.gains_file=examples/gains/tuned.yaml --output-dir results/tune/long_hold --gains-out examples/gains/tuned.yaml --algorithm pid
# objective (training, 6 trials): 27.0161 -> 14.2286 in 168 evaluations
pid:
  slew: {kp: 4.673781024623109, ki: 0.1, kd: 0.0009033791032100268}
  luff: {kp: 10.944733238911411, ki: 0.30788072286502444, kd: 0.010347507431634541}
  extension: {kp: 8.62299805216777, ki: 19.312704505580445, kd: 0.3319446173160145}
  fork: {kp: 1.2573970093549263, ki: 0.1, kd: 0.33014271336445267}
  basket: {kp: 0.2767446539956914, ki: 0.10144557530926424, kd: 0.20746411443871307}
  crane: {kp: 1, ki: 3, kd: 0.0737}
  winch: {kp: 1.3650733402219695, ki: 2.2145967636037103, kd: 0.004501232888567124}
# Tuned fopid_p gains (telecosim tune; docs/tuning.md), produced by:
#   build/default/master/telecosim tune --tuning examples/tuning/shipped.yaml examples/step_response.yaml examples/disturbance.yaml examples/variable_setpoint.yaml --output-dir results/tune --gains-out examples/gains/tuned.yaml --algorithm fopid_p
# objective (training, 6 trials): 176.569 -> 16.1183 in 1816 evaluations
# then re-tuned on top of them by:
#   build/default/master/telecosim tune --tuning examples/tuning/long_hold.yaml examples/step_response.yaml examples/disturbance.yaml examples/variable_setpoint.yaml --set ctrl.gains_file=examples/gains/tuned.yaml --output-dir results/tune/long_hold --gains-out examples/gains/tuned.yaml --algorithm fopid_p
# objective (training, 6 trials): 14.1658 -> 12.4669 in 168 evaluations
fopid_p:
  slew: {kp: 5.3517338147284805, ki: 0.8963926771430508, kd: 1e-04, lambda: 0.6264615066177983, mu: 1.419081387223692, kpred: 3}
  luff: {kp: 11.32896962899708, ki: 13.744266441316235, kd: 1.3044694016817344, lambda: 0.6248924145864247, mu: 1.299050618437981, kpred: 0.1360485284185045}
  extension: {kp: 17.790490108617057, ki: 76.73321728340453, kd: 0.08292566009313189, lambda: 0.9667328257973703, mu: 1.1935891901898383, kpred: 0.6877628766258783}
  fork: {kp: 2.4986057164512694, ki: 0.9021340671130655, kd: 0.20498741766114417, lambda: 0.5045229529632329, mu: 1.2347063618935212, kpred: 1.4264568810502385}
  basket: {kp: 0.14496827740294424, ki: 0.1, kd: 0.0001929423269243125, lambda: 0.5425508719976698, mu: 0.6885944863669506, kpred: 2.1257161358428065}
  crane: {kp: 5.98, ki: 4.38, kd: 0.088, lambda: 1.03, mu: 1.47, kpred: 0.5}
  winch: {kp: 1.1069817507906847, ki: 2.1295031421116177, kd: 0.11440799854219454, lambda: 0.8408531427007071, mu: 0.6735863845036286, kpred: 1.0352643821182457}
